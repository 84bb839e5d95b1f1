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

TEST(FrameEngine, RefusesPortCountsItCannotServe) {
  for (const unsigned n : {0u, 9u}) {
    try {
      FrameEngine e(n);
      ADD_FAILURE() << n << " ports accepted";
    } catch (const std::invalid_argument& x) {
      EXPECT_NE(std::string(x.what()).find("expected 1 to 8"), std::string::npos) << x.what();
    }
  }
  // Four slots at the least (the RTL's pipeline): fewer ports leave slots empty.
  for (const unsigned n : {1u, 2u, 3u, 4u, 6u, 8u}) {
    EXPECT_EQ(FrameEngine(n).ports(), n);
    EXPECT_EQ(FrameEngine(n).slots(), n < 4 ? 4u : n);
  }
}

TEST(FrameEngine, RefusesAnInputOrProfileListOfAnotherLength) {
  FrameEngine e(6);
  const std::vector<FrameAsmConfig> cfg(6, FrameAsmConfig::from(kFogProfile));
  EXPECT_THROW(e.tick(std::vector<FrameAsmInput>(5), cfg), std::invalid_argument);
  EXPECT_THROW(e.tick(std::vector<FrameAsmInput>(6), std::vector<FrameAsmConfig>(7)), std::invalid_argument);
  EXPECT_EQ(e.slot(), 0u);  // nothing ticked
}

// FOG frames offered at random on every port: every output of the engine against one FrameAsm per
// port ticked by the test in its slot (slot t mod max(ports, 4); a slot past the last port is
// empty: no port ticked, nothing sent, no port ready).
void expect_one_frame_asm_per_port_ticked_in_its_slot(unsigned ports) {
  const unsigned slots = ports < 4 ? 4 : ports;
  FrameEngine e(ports);
  std::vector<FrameAsm> ref(ports);
  std::vector<FrameEngineCounters> shown(ports);
  const std::vector<FrameAsmConfig> cfg(ports, FrameAsmConfig::from(kFogProfile));
  std::mt19937 rng(7);
  std::vector<std::vector<std::uint8_t>> line(ports);
  std::vector<std::size_t> next(ports, 0);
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
    std::vector<FrameAsmInput> in(ports);
    for (unsigned j = 0; j < ports; ++j) {
      if (next[j] < line[j].size() && rng() % 3 == 0)
        in[j] = FrameAsmInput{true, line[j][next[j]], static_cast<std::uint32_t>(t), false, false};
    }
    const unsigned j = static_cast<unsigned>(t % slots);
    const bool port_slot = j < ports;
    const bool ready = port_slot && ref[j].output().ready;
    if (port_slot) {
      ASSERT_EQ(e.output().ready[j], ready) << "clock " << t;
    }
    if (ticked)
      shown[last_port] = {ref[last_port].output().good, ref[last_port].output().checksum_errors,
                          ref[last_port].output().skipped, ref[last_port].output().overruns,
                          ref[last_port].output().line_errors};
    FrameAsmOutput r;
    if (port_slot) {
      r = ref[j].tick(in[j], cfg[j]);
      if (in[j].valid && ready) ++next[j];
    }
    const FrameEngineOutput& o = e.tick(in, cfg);
    ticked = port_slot;
    if (port_slot) last_port = j;
    ASSERT_EQ(o.port, j);
    ASSERT_EQ(o.valid, port_slot && r.valid) << "clock " << t;
    if (port_slot && r.valid) data = r.data;
    ASSERT_EQ(o.data, data) << "clock " << t;
    frames += (port_slot && r.valid && r.last) ? 1 : 0;
    for (unsigned p = 0; p < ports; ++p) {
      ASSERT_EQ(o.counters[p].good, shown[p].good) << "port " << p << " clock " << t;
      ASSERT_EQ(o.counters[p].checksum_errors, shown[p].checksum_errors) << "port " << p << " clock " << t;
      ASSERT_EQ(o.counters[p].skipped, shown[p].skipped) << "port " << p << " clock " << t;
      ASSERT_EQ(o.ready[p], p == (j + 1) % slots && ref[p].output().ready) << "port " << p << " clock " << t;
    }
  }
  EXPECT_GT(frames, ports * 20u);  // most of the 40 frames a port are good and all were offered
}

TEST(FrameEngine, IsOneFrameAsmPerPortTickedInItsSlot) { expect_one_frame_asm_per_port_ticked_in_its_slot(6); }

TEST(FrameEngine, WithFewerThanFourPortsLeavesTheOtherSlotsEmpty) {
  for (const unsigned ports : {1u, 3u}) {
    SCOPED_TRACE(std::to_string(ports) + " ports");
    expect_one_frame_asm_per_port_ticked_in_its_slot(ports);
  }
}

}  // namespace
}  // namespace nf::ref::serial
