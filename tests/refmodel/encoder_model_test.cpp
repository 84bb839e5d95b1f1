// The encoder refmodel's steps against independent statements of what they must do: correction
// against real arithmetic, period counting against the unwrapped angle of a trajectory, the edge
// cases of the step bound, index and sticky flags, the statistics, and the cycle model against
// the one-sample-per-call model.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "refmodel/encoder/encoder_interp.hpp"

namespace nf::ref::encoder {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(EncoderCorrect, NeutralConfigurationPassesEverySampleUnchanged) {
  const Config cfg;  // offsets 0, gains 1.0, quad 0
  for (int v = -32768; v <= 32767; ++v) {
    const Sample s{static_cast<std::int16_t>(v), static_cast<std::int16_t>(-1 - v), false};
    const Corrected c = correct(s, cfg);
    ASSERT_EQ(c.sin_g, v);
    ASSERT_EQ(c.cos_g, -1 - v);
    ASSERT_EQ(c.sin, v);
    ASSERT_EQ(c.cos, -1 - v);
  }
}

TEST(EncoderCorrect, MatchesRealArithmeticWithinOneRounding) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> i16(-32768, 32767);
  std::uniform_int_distribution<int> u16(0, 65535);
  for (int n = 0; n < 200000; ++n) {
    Config cfg;
    cfg.sin_offset = static_cast<std::int16_t>(i16(rng));
    cfg.cos_offset = static_cast<std::int16_t>(i16(rng));
    cfg.sin_gain = static_cast<std::uint16_t>(u16(rng));
    cfg.cos_gain = static_cast<std::uint16_t>(u16(rng));
    cfg.quad = static_cast<std::int16_t>(i16(rng));
    const Sample s{static_cast<std::int16_t>(i16(rng)), static_cast<std::int16_t>(i16(rng)), false};
    const Corrected c = correct(s, cfg);
    const double sg = (s.sin - cfg.sin_offset) * (cfg.sin_gain / 16384.0);
    const double cg = (s.cos - cfg.cos_offset) * (cfg.cos_gain / 16384.0);
    const double sg_sat = std::clamp(sg, -65536.0, 65535.0);
    const double cg_sat = std::clamp(cg, -65536.0, 65535.0);
    ASSERT_LE(std::fabs(c.sin_g - sg_sat), 0.5) << n;
    ASSERT_LE(std::fabs(c.cos_g - cg_sat), 0.5) << n;
    ASSERT_EQ(c.sin, c.sin_g);
    const double cc = std::clamp(c.cos_g - cfg.quad / 32768.0 * c.sin_g, -65536.0, 65535.0);
    ASSERT_LE(std::fabs(c.cos - cc), 0.5) << n;
  }
}

// A 3 deg quadrature error and its correction: quad = -tan(phi) and the cos gain 1/cos(phi) make
// the corrected pair a circle again, and the phase follows the true angle.
TEST(EncoderCorrect, QuadratureCorrectionRemovesAPhaseError) {
  const double phi = 3.0 * kPi / 180;
  Config cfg;
  cfg.quad = static_cast<std::int16_t>(std::lround(-std::tan(phi) * 32768));
  cfg.cos_gain = static_cast<std::uint16_t>(std::lround(16384 / std::cos(phi)));
  double worst_raw = 0, worst_corrected = 0;
  for (int k = 0; k < 4096; ++k) {
    const double a = 2 * kPi * k / 4096;
    const Sample s{static_cast<std::int16_t>(std::lround(25000 * std::sin(a))),
                   static_cast<std::int16_t>(std::lround(25000 * std::cos(a + phi))), false};
    const double truth = a / (2 * kPi) * 65536;
    const Corrected raw = correct(s, Config{});
    const Corrected cor = correct(s, cfg);
    worst_raw = std::max(worst_raw, std::fabs(std::remainder(cordic_vector(raw.sin, raw.cos).phase - truth, 65536.0)));
    worst_corrected =
        std::max(worst_corrected, std::fabs(std::remainder(cordic_vector(cor.sin, cor.cos).phase - truth, 65536.0)));
  }
  EXPECT_GT(worst_raw, 250);      // about phi / 2 of the period: 273 LSB
  EXPECT_LT(worst_corrected, 4);  // what the input quantization leaves
}

Output run(Tracker& t, std::uint16_t phase, bool index = false, bool clear = false, std::uint16_t mag = 20000,
           std::uint16_t amp_min = 1000, std::uint16_t amp_max = 40000) {
  return t.update(true, phase, mag, index, amp_min, amp_max, clear);
}

TEST(EncoderTracker, FirstSampleSetsThePositionToThePhase) {
  Tracker t;
  EXPECT_EQ(run(t, 54321).position, 54321);
  EXPECT_EQ(run(t, 54321 + 100).position, 54421);
  EXPECT_FALSE(t.output().fault_overspeed);
}

// The position of a trajectory through many periods, both ways, with a reversal, follows the
// unwrapped angle (sampled signals at 80 % of full scale: the phase error is a few LSB).
TEST(EncoderTracker, PositionFollowsTheUnwrappedAngleThroughTurnsAndReversals) {
  EncoderInterp enc;
  double angle = 0.3;  // periods
  double speed = 0.0;
  double worst = 0;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jerk(-0.002, 0.002);
  for (int n = 0; n < 200000; ++n) {
    speed = std::clamp(speed + jerk(rng), -0.2, 0.2);  // below a quarter period per sample
    if (n == 100000) speed = -speed;                   // reversal
    angle += speed;
    Input in;
    in.valid = true;
    in.sample.sin = static_cast<std::int16_t>(std::lround(26000 * std::sin(2 * kPi * angle)));
    in.sample.cos = static_cast<std::int16_t>(std::lround(26000 * std::cos(2 * kPi * angle)));
    const Result r = enc.step(in);
    const double expected = angle * 65536.0;
    worst = std::max(worst, std::fabs(r.out.position - expected));
    ASSERT_FALSE(r.out.fault_overspeed) << n;
  }
  EXPECT_LT(worst, 3.0);
  EXPECT_GT(std::fabs(angle), 2.0);  // the trajectory really went through periods
}

TEST(EncoderTracker, StepsOfAQuarterPeriodAreFineAndOneMoreIsOverspeed) {
  for (const int step : {16384, -16384}) {
    Tracker t;
    run(t, 1000);
    EXPECT_EQ(run(t, static_cast<std::uint16_t>(1000 + step)).position, 1000 + step);
    EXPECT_FALSE(t.output().fault_overspeed) << step;
  }
  for (const int step : {16385, -16385, 32767, -32768}) {
    Tracker t;
    run(t, 1000);
    EXPECT_EQ(run(t, static_cast<std::uint16_t>(1000 + step)).position, 1000 + step);
    EXPECT_TRUE(t.output().fault_overspeed) << step;
  }
}

TEST(EncoderTracker, FaultsAreStickyUntilClearAndAnEventInTheClearingClockWins) {
  Tracker t;
  run(t, 0);
  run(t, 20000);  // overspeed
  EXPECT_TRUE(t.output().fault_overspeed);
  run(t, 20001);
  EXPECT_TRUE(t.output().fault_overspeed);  // sticky
  run(t, 20002, false, true);
  EXPECT_FALSE(t.output().fault_overspeed);  // cleared
  run(t, 40000, false, true);
  EXPECT_TRUE(t.output().fault_overspeed);  // event and clear together: set

  Tracker a;
  run(a, 0, false, false, 999);  // below amp_min = 1000
  EXPECT_TRUE(a.output().fault_amplitude);
  run(a, 0, false, true, 1000);  // inclusive window, cleared
  EXPECT_FALSE(a.output().fault_amplitude);
  run(a, 0, false, false, 40000);
  EXPECT_FALSE(a.output().fault_amplitude);
  run(a, 0, false, false, 40001);  // above amp_max
  EXPECT_TRUE(a.output().fault_amplitude);
  a.update(false, 0, 0, false, 1000, 40000, true);  // clear without a sample
  EXPECT_FALSE(a.output().fault_amplitude);
}

TEST(EncoderTracker, IndexLatchesThePositionAtEachRisingEdge) {
  Tracker t;
  run(t, 100);
  EXPECT_FALSE(t.output().index_seen);
  run(t, 200, true);
  EXPECT_TRUE(t.output().index_seen);
  EXPECT_EQ(t.output().index_position, 200);
  run(t, 300, true);  // still high: no new edge
  EXPECT_EQ(t.output().index_position, 200);
  run(t, 400, false, true);  // clear
  EXPECT_FALSE(t.output().index_seen);
  run(t, 500, true);
  EXPECT_TRUE(t.output().index_seen);
  EXPECT_EQ(t.output().index_position, 500);
  t.update(false, 0, 0, true, 0, 0, false);  // a cycle without a sample does not end the pulse
  run(t, 600, true);
  EXPECT_EQ(t.output().index_position, 500);
}

TEST(EncoderStats, ExtremesSinceTheLastClear) {
  StatsTracker st;
  EXPECT_EQ(st.stats().sin.min, 65535);
  EXPECT_EQ(st.stats().sin.max, -65536);
  EXPECT_EQ(st.stats().sum.min, 131071);
  EXPECT_EQ(st.stats().diff.max, -131072);
  st.update(true, 100, -50, false);
  st.update(true, -300, 70, false);
  st.update(false, 9999, 9999, false);  // not valid: ignored
  EXPECT_EQ(st.stats().sin.min, -300);
  EXPECT_EQ(st.stats().sin.max, 100);
  EXPECT_EQ(st.stats().cos.min, -50);
  EXPECT_EQ(st.stats().cos.max, 70);
  EXPECT_EQ(st.stats().sum.min, -230);
  EXPECT_EQ(st.stats().sum.max, 50);
  EXPECT_EQ(st.stats().diff.min, -370);
  EXPECT_EQ(st.stats().diff.max, 150);
  st.update(true, 5, 6, true);  // a sample in the clearing clock starts the new range
  EXPECT_EQ(st.stats().sin.min, 5);
  EXPECT_EQ(st.stats().sin.max, 5);
  EXPECT_EQ(st.stats().diff.min, -1);
}

// With a constant configuration and no clears, the cycle model is the per-sample model delayed by
// kLatency - 1 edges (outputs) and kStatsLatency - 1 edges (statistics), gaps included, when
// samples come no faster than the block takes them (Result::ready).
TEST(EncoderCycleModel, IsThePerSampleModelDelayedByThePipeline) {
  EncoderInterp txn;
  EncoderInterpCycle cyc;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> i16(-32768, 32767);
  std::vector<Result> expected;
  std::vector<Stats> expected_stats;
  Config cfg;
  cfg.amp_min = 5000;
  bool ready = true;
  for (int n = 0; n < 50000; ++n) {
    Input in;
    in.cfg = cfg;
    in.valid = ready && (rng() % 4) != 0;
    in.sample =
        Sample{static_cast<std::int16_t>(i16(rng) / 8), static_cast<std::int16_t>(i16(rng) / 8), (rng() % 16) == 0};
    const Result c = cyc.tick(in);
    const Result t = txn.step(in);
    ASSERT_FALSE(c.dropped) << n;
    ready = c.ready;
    expected.push_back(t);
    expected_stats.push_back(t.stats);
    if (n >= Traits::kLatency - 1) {
      const Output& e = expected[static_cast<std::size_t>(n - (Traits::kLatency - 1))].out;
      ASSERT_EQ(c.out.valid, e.valid) << n;
      ASSERT_EQ(c.out.phase, e.phase) << n;
      ASSERT_EQ(c.out.position, e.position) << n;
      ASSERT_EQ(c.out.magnitude, e.magnitude) << n;
      ASSERT_EQ(c.out.index_position, e.index_position) << n;
      ASSERT_EQ(c.out.index_seen, e.index_seen) << n;
      ASSERT_EQ(c.out.fault_amplitude, e.fault_amplitude) << n;
    } else {
      ASSERT_FALSE(c.out.valid) << n;
    }
    if (n >= Traits::kStatsLatency - 1) {
      const Stats& e = expected_stats[static_cast<std::size_t>(n - (Traits::kStatsLatency - 1))];
      ASSERT_EQ(c.stats.sum.min, e.sum.min) << n;
      ASSERT_EQ(c.stats.diff.max, e.diff.max) << n;
    }
  }
}

// The block takes a sample only kMinInterval clocks after the last one it took: samples presented
// in between are dropped (Result::dropped after that edge) and leave no trace; the ones taken
// come out as the per-sample model gives them.
TEST(EncoderCycleModel, DropsSamplesPresentedWhileBusy) {
  EncoderInterp txn;
  EncoderInterpCycle cyc;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> i16(-32768, 32767);
  std::vector<Output> expected;  // per taken sample
  std::size_t outputs = 0;
  int since_taken = Traits::kMinInterval;
  for (int n = 0; n < 20000; ++n) {
    Input in;
    in.valid = (rng() % 3) != 0;  // faster than the block takes them
    in.sample = Sample{static_cast<std::int16_t>(i16(rng)), static_cast<std::int16_t>(i16(rng)), (rng() % 8) == 0};
    const bool should_take = in.valid && since_taken >= Traits::kMinInterval;
    const Result c = cyc.tick(in);
    ASSERT_EQ(c.dropped, in.valid && !should_take) << n;
    ++since_taken;
    if (should_take) {
      expected.push_back(txn.step(in).out);
      since_taken = 1;
    }
    ASSERT_EQ(c.ready, since_taken >= Traits::kMinInterval) << n;
    if (c.out.valid) {
      ASSERT_LT(outputs, expected.size()) << n;
      const Output& e = expected[outputs++];
      ASSERT_EQ(c.out.phase, e.phase) << n;
      ASSERT_EQ(c.out.position, e.position) << n;
      ASSERT_EQ(c.out.magnitude, e.magnitude) << n;
      ASSERT_EQ(c.out.index_position, e.index_position) << n;
      ASSERT_EQ(c.out.fault_overspeed, e.fault_overspeed) << n;
    }
  }
  EXPECT_GT(outputs, 1000U);
  EXPECT_GE(expected.size(), outputs);
}

}  // namespace
}  // namespace nf::ref::encoder
