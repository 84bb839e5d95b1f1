// The frame assembler model against an independent statement of what it must find: a left-to-right
// scan over the whole byte sequence (refmodel/serial/frame_scan.hpp), which knows nothing of
// clocks, the ring buffer or back-pressure; the scan itself against frames built by sim/. Every profile shape (1 to 4
// sync bytes, every checksum kind, frames up to 64 bytes), false headers, corrupted frames, bytes with line errors and
// overrun gaps.

#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "refmodel/serial/checksum.hpp"
#include "refmodel/serial/frame_asm.hpp"
#include "refmodel/serial/frame_profile.hpp"
#include "refmodel/serial/frame_scan.hpp"
#include "sim/sensor_frames.hpp"

namespace nf::ref::serial {
namespace {

struct Byte {
  std::uint8_t data = 0;
  bool err = false, gap = false;
  std::uint32_t time = 0;
};

struct Result {
  std::vector<std::size_t> frames;  // index of each good frame's first byte
  std::uint32_t good = 0, checksum_errors = 0, skipped = 0;
  std::size_t held = 0;  // bytes from the last candidate start on
};

// The yardstick: refmodel/serial/frame_scan.hpp.
Result oracle(const std::vector<Byte>& in, const FrameProfile& p) {
  const ScanResult s = scan_frames(in, p);
  return Result{s.frames, static_cast<std::uint32_t>(s.frames.size()), s.checksum_errors, s.skipped, s.held};
}

struct ModelRun {
  Result result;
  std::uint32_t overruns = 0, line_errors = 0;
  std::vector<std::vector<std::uint8_t>> frames;
  std::vector<std::uint32_t> times;
  std::uint64_t stalls = 0;  // clocks with a byte offered and not taken
};

// Feeds the bytes to the cycle model with random spacing (`busy` = probability a byte is offered
// each clock), then lets it finish.
ModelRun run_model(const std::vector<Byte>& in, const FrameProfile& p, double busy, std::mt19937_64& rng) {
  FrameAsm fa;
  const FrameAsmConfig cfg = FrameAsmConfig::from(p);
  ModelRun run;
  std::vector<std::uint8_t> cur;
  bool in_frame = false;
  std::size_t next = 0;
  std::uniform_real_distribution<double> u(0, 1);
  std::uint64_t quiet = 0;
  while (quiet < 200) {
    FrameAsmInput x;
    if (next < in.size() && u(rng) < busy) {
      x.valid = true;
      x.data = in[next].data;
      x.err = in[next].err;
      x.gap = in[next].gap;
      x.time = in[next].time;
    }
    const bool ready = fa.output().ready;
    if (x.valid && ready) ++next;
    if (x.valid && !ready) ++run.stalls;
    const auto& o = fa.tick(x, cfg);
    if (o.valid) {
      if (o.first) {
        EXPECT_FALSE(in_frame);
        in_frame = true;
        cur.clear();
        run.times.push_back(o.time);
      }
      EXPECT_TRUE(in_frame);
      EXPECT_EQ(o.time, run.times.back());
      cur.push_back(o.data);
      if (o.last) {
        in_frame = false;
        run.frames.push_back(cur);
      }
    }
    // Conservation: every byte taken is in a good frame, skipped, or still held.
    EXPECT_EQ(next, static_cast<std::size_t>(o.good) * p.frame_len + o.skipped + fa.held());
    quiet = next >= in.size() ? quiet + 1 : 0;
  }
  const auto& o = fa.output();
  run.result.good = o.good;
  run.result.checksum_errors = o.checksum_errors;
  run.result.skipped = o.skipped;
  run.result.held = fa.held();
  run.overruns = o.overruns;
  run.line_errors = o.line_errors;
  return run;
}

// Test profiles beside the project's two: every checksum kind and header length, the longest frame.
constexpr FrameProfile kCrc16Profile{"crc16", {0xA5, 0x5A, 0xC3, 0}, 3, 24, ChecksumKind::Crc16Ccitt, 3, 921600};
constexpr FrameProfile kCrc32Profile{"crc32", {0x7E, 0x81, 0x7E, 0x42}, 4, 64, ChecksumKind::Crc32Mpeg2, 0, 921600};
constexpr FrameProfile kSum256Profile{"sum256", {0x24, 0, 0, 0}, 1, 8, ChecksumKind::Sum256, 1, 921600};
constexpr FrameProfile kRepeatProfile{"repeat", {0xAA, 0xAA, 0xAB, 0}, 3, 10, ChecksumKind::Xor8, 0, 921600};
constexpr FrameProfile kProfiles[] = {kFogProfile,   kInclinometerProfile, kCrc16Profile,
                                      kCrc32Profile, kSum256Profile,       kRepeatProfile};

std::vector<std::uint8_t> good_frame(const FrameProfile& p, std::mt19937_64& rng) {
  std::vector<std::uint8_t> f(p.frame_len);
  for (auto& b : f) b = static_cast<std::uint8_t>(rng());
  sim::seal_frame(f.data(), p);
  return f;
}

// A stream of good frames, corrupted frames, false headers, junk, error bytes and gaps.
std::vector<Byte> random_stream(const FrameProfile& p, std::size_t frames, std::mt19937_64& rng) {
  std::vector<Byte> s;
  auto push = [&](std::uint8_t d) { s.push_back(Byte{d, false, false, static_cast<std::uint32_t>(s.size() * 7 + 3)}); };
  for (std::size_t f = 0; f < frames; ++f) {
    const int what = static_cast<int>(rng() % 10);
    auto frame = good_frame(p, rng);
    if (what == 0) {  // a corrupted frame
      frame[rng() % frame.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    } else if (what == 1) {  // a false header, then a frame that starts inside its extent
      for (std::size_t k = 0; k < p.sync_len; ++k) push(p.sync[k]);
      for (std::uint64_t k = rng() % p.frame_len; k > 0; --k) push(static_cast<std::uint8_t>(rng()));
    } else if (what == 2) {  // junk
      for (std::uint64_t k = rng() % 20; k > 0; --k) push(static_cast<std::uint8_t>(rng()));
    }
    const std::size_t at = s.size();
    for (auto b : frame) push(b);
    if (what == 3) s[at + rng() % frame.size()].err = true;  // a byte with a framing/parity error
    if (what == 4) s[at + rng() % frame.size()].gap = true;  // an overrun dropped bytes before it
  }
  return s;
}

void expect_same(const ModelRun& run, const Result& want, const std::vector<Byte>& in, const FrameProfile& p) {
  ASSERT_EQ(run.frames.size(), want.frames.size()) << p.name;
  for (std::size_t i = 0; i < want.frames.size(); ++i) {
    std::vector<std::uint8_t> d;
    for (std::size_t m = 0; m < p.frame_len; ++m) d.push_back(in[want.frames[i] + m].data);
    ASSERT_EQ(run.frames[i], d) << p.name << " frame " << i;
    ASSERT_EQ(run.times[i], in[want.frames[i]].time) << p.name << " frame " << i;
  }
  EXPECT_EQ(run.result.good, want.good) << p.name;
  EXPECT_EQ(run.result.checksum_errors, want.checksum_errors) << p.name;
  EXPECT_EQ(run.result.skipped, want.skipped) << p.name;
  EXPECT_EQ(run.result.held, want.held) << p.name;
}

TEST(FrameAsm, MatchesTheOracleOnEveryProfile) {
  std::mt19937_64 rng(2026);
  for (const auto& p : kProfiles) {
    ASSERT_TRUE(profile_is_valid(p)) << p.name;
    const auto in = random_stream(p, 3000, rng);
    const Result want = oracle(in, p);
    for (double busy : {1.0, 0.3, 0.02}) {
      const ModelRun run = run_model(in, p, busy, rng);
      expect_same(run, want, in, p);
      std::uint32_t gaps = 0, errs = 0;
      for (const auto& b : in) {
        gaps += b.gap ? 1 : 0;
        errs += b.err ? 1 : 0;
      }
      EXPECT_EQ(run.overruns, gaps);
      EXPECT_EQ(run.line_errors, errs);
      if (busy == 1.0) {
        EXPECT_GT(run.stalls, 0u) << p.name;  // re-scans at full input rate fill the ring
      }
    }
    EXPECT_GT(want.good, 2000u) << p.name;
    EXPECT_GT(want.checksum_errors, 50u) << p.name;
  }
}

TEST(FrameAsm, AGoodFrameInsideAFalseOneIsFound) {
  const FrameProfile& p = kFogProfile;
  std::mt19937_64 rng(5);
  const auto frame = good_frame(p, rng);
  std::vector<Byte> in;
  in.push_back(Byte{0xEB});
  in.push_back(Byte{0x90});
  for (int i = 0; i < 5; ++i) in.push_back(Byte{0x01});
  for (auto b : frame) in.push_back(Byte{b, false, false, 77});
  const ModelRun run = run_model(in, p, 1.0, rng);
  ASSERT_EQ(run.frames.size(), 1u);
  EXPECT_EQ(run.frames[0], frame);
  EXPECT_EQ(run.times[0], 77u);
  EXPECT_EQ(run.result.checksum_errors, 1u);
  EXPECT_EQ(run.result.skipped, 7u);
}

TEST(FrameAsm, OverlappingHeaderBytes) {
  // AA AA AA AB ...: the header AA AA AB starts at the second byte.
  const FrameProfile& p = kRepeatProfile;
  std::mt19937_64 rng(9);
  const auto frame = good_frame(p, rng);
  std::vector<Byte> in{Byte{0xAA}};
  for (auto b : frame) in.push_back(Byte{b});
  const ModelRun run = run_model(in, p, 1.0, rng);
  ASSERT_EQ(run.frames.size(), 1u);
  EXPECT_EQ(run.frames[0], frame);
  EXPECT_EQ(run.result.skipped, 1u);
}

TEST(FrameAsm, TheOracleItselfFindsKnownFrames) {
  // The oracle is the yardstick: check it on frames built by sim/, back to back with junk between.
  std::mt19937_64 rng(3);
  for (const auto& p : kProfiles) {
    std::vector<Byte> in;
    std::vector<std::size_t> starts;
    for (int f = 0; f < 50; ++f) {
      for (int j = 0; j < f % 3; ++j) in.push_back(Byte{0x00});
      starts.push_back(in.size());
      for (auto b : good_frame(p, rng)) in.push_back(Byte{b});
    }
    const Result r = oracle(in, p);
    EXPECT_EQ(r.frames, starts) << p.name;
    EXPECT_EQ(r.held, 0u);
  }
}

}  // namespace
}  // namespace nf::ref::serial
