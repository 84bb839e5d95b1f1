// The frame engine model (refmodel/serial/frame_engine.hpp): its port counts and inputs refused
// with a message, and its contract stated independently of its code: port j is a FrameAsm ticked
// only in its slot (a second FrameAsm per port, ticked by this test), with one stream out and the
// counters shown one edge after the slot.

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "refmodel/serial/frame_engine.hpp"
#include "refmodel/serial/frame_profile.hpp"
#include "sim/sensor_frames.hpp"

namespace nf::ref::serial {
namespace {

TEST(FrameEngine, RefusesPortCountsItsPipelineCannotServe) {
  for (const unsigned n : {0u, 1u, 2u, 3u, 9u}) {
    try {
      FrameEngine e(n);
      ADD_FAILURE() << n << " ports accepted";
    } catch (const std::invalid_argument& x) {
      EXPECT_NE(std::string(x.what()).find("expected 4 to 8"), std::string::npos) << x.what();
    }
  }
  for (const unsigned n : {4u, 6u, 8u}) EXPECT_EQ(FrameEngine(n).ports(), n);
}

TEST(FrameEngine, RefusesAnInputOrProfileListOfAnotherLength) {
  FrameEngine e(6);
  const std::vector<FrameAsmConfig> cfg(6, FrameAsmConfig::from(kFogProfile));
  EXPECT_THROW(e.tick(std::vector<FrameAsmInput>(5), cfg), std::invalid_argument);
  EXPECT_THROW(e.tick(std::vector<FrameAsmInput>(6), std::vector<FrameAsmConfig>(7)), std::invalid_argument);
  EXPECT_EQ(e.slot(), 0u);  // nothing ticked
}

// Six ports with FOG frames offered at random: every output of the engine against six FrameAsm
// ticked in turn by the test.
TEST(FrameEngine, IsOneFrameAsmPerPortTickedInItsSlot) {
  constexpr unsigned kPorts = 6;
  FrameEngine e(kPorts);
  std::vector<FrameAsm> ref(kPorts);
  std::vector<FrameEngineCounters> shown(kPorts);
  const std::vector<FrameAsmConfig> cfg(kPorts, FrameAsmConfig::from(kFogProfile));
  std::mt19937 rng(7);
  std::vector<std::vector<std::uint8_t>> line(kPorts);
  std::vector<std::size_t> next(kPorts, 0);
  for (auto& l : line) {
    for (int f = 0; f < 40; ++f) {
      std::vector<std::uint8_t> fr(kFogProfile.frame_len);
      for (auto& b : fr) b = static_cast<std::uint8_t>(rng());
      nf::sim::seal_frame(fr.data(), kFogProfile);
      if (rng() % 4 == 0) fr[rng() % fr.size()] ^= 0x04;  // a checksum error now and then
      l.insert(l.end(), fr.begin(), fr.end());
    }
  }
  unsigned frames = 0, last_port = 0;
  bool ticked = false;
  std::uint8_t data = 0;
  for (std::uint64_t t = 0; t < 200000; ++t) {
    std::vector<FrameAsmInput> in(kPorts);
    for (unsigned j = 0; j < kPorts; ++j) {
      if (next[j] < line[j].size() && rng() % 3 == 0)
        in[j] = FrameAsmInput{true, line[j][next[j]], static_cast<std::uint32_t>(t), false, false};
    }
    const unsigned j = static_cast<unsigned>(t % kPorts);
    const bool ready = ref[j].output().ready;
    ASSERT_EQ(e.output().ready[j], ready) << "clock " << t;
    if (ticked)
      shown[last_port] = {ref[last_port].output().good, ref[last_port].output().checksum_errors,
                          ref[last_port].output().skipped, ref[last_port].output().overruns,
                          ref[last_port].output().line_errors};
    const FrameAsmOutput& r = ref[j].tick(in[j], cfg[j]);
    if (in[j].valid && ready) ++next[j];
    const FrameEngineOutput& o = e.tick(in, cfg);
    ticked = true;
    last_port = j;
    ASSERT_EQ(o.port, j);
    ASSERT_EQ(o.valid, r.valid) << "clock " << t;
    if (r.valid) data = r.data;
    ASSERT_EQ(o.data, data) << "clock " << t;
    frames += (r.valid && r.last) ? 1 : 0;
    for (unsigned p = 0; p < kPorts; ++p) {
      ASSERT_EQ(o.counters[p].good, shown[p].good) << "port " << p << " clock " << t;
      ASSERT_EQ(o.counters[p].checksum_errors, shown[p].checksum_errors) << "port " << p << " clock " << t;
      ASSERT_EQ(o.counters[p].skipped, shown[p].skipped) << "port " << p << " clock " << t;
      ASSERT_EQ(o.ready[p], p == (j + 1) % kPorts && ref[p].output().ready) << "port " << p << " clock " << t;
    }
  }
  EXPECT_GT(frames, 6u * 20u);  // most of the 240 frames are good and all were offered
}

}  // namespace
}  // namespace nf::ref::serial
