// The index mark's reference and the crossing check (dsp/control/homing.hpp): the homed frame puts
// the calibrated offset at the mark's ccw edge; a later latch passes at either edge plus whole turns
// within the scatter of the crossing's speed, and fails by whole signal periods (counts lost).

#include "dsp/control/homing.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include "dsp/math/units.hpp"

namespace nf::dsp {
namespace {

constexpr std::int32_t kPeriod = 65536;

std::int32_t plus(std::int32_t a, std::int64_t d) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) + static_cast<std::uint32_t>(d));
}

IndexEdges edges(std::int32_t ccw) {
  IndexEdges e;
  e.ccw = ccw;
  e.ccw_scatter_counts = 38;  // the approach at 2 deg/s
  e.cw = plus(ccw, kPeriod / 2);
  e.cw_scatter_counts = 1119;  // the back-off at 60 deg/s
  return e;
}

TEST(HomedEncoder, TheOffsetIsTheDialAngleOfTheCcwEdge) {
  const EncoderAngleSpec spec;
  for (double offset_deg : {0.0, 41.7, 180.0, 359.99}) {
    for (std::int32_t ccw : {0, 123456789, -2000000000, 2147000000}) {
      const EncoderAngle a = homed_encoder(spec, ccw, deg_to_rad(offset_deg));
      EXPECT_NEAR(a.dial_unwrapped_rad(ccw), deg_to_rad(offset_deg), a.count_rad()) << offset_deg << " " << ccw;
      // A quarter turn counter-clockwise of the mark.
      EXPECT_NEAR(a.dial_unwrapped_rad(plus(ccw, a.counts_per_rev() / 4)), deg_to_rad(offset_deg + 90.0),
                  a.count_rad());
    }
  }
}

TEST(CrossingCheck, EitherEdgePlusWholeTurnsPasses) {
  const EncoderAngle a;
  const HomingSpec spec;
  const IndexEdges e = edges(-1234567);
  const double fast = deg_to_rad(120.0);  // 2237 counts per sample
  for (int turns : {-3, -1, 0, 1, 2, 15}) {
    const std::int64_t t = static_cast<std::int64_t>(turns) * a.counts_per_rev();
    EXPECT_TRUE(check_crossing(e, plus(e.ccw, t + 2000), fast, spec, a).ok) << turns;   // ccw, up to a sample late
    EXPECT_TRUE(check_crossing(e, plus(*e.cw, t - 2000), -fast, spec, a).ok) << turns;  // cw, turning clockwise
  }
}

TEST(CrossingCheck, WholePeriodsLostFail) {
  const EncoderAngle a;
  const HomingSpec spec;
  const IndexEdges e = edges(777);
  for (double rate_deg : {2.0, 60.0, 240.0}) {
    for (int periods : {-3, -2, -1, 1, 2, 5}) {
      for (std::int32_t edge : {e.ccw, *e.cw}) {
        const CrossingCheck c =
            check_crossing(e, plus(edge, std::int64_t{periods} * kPeriod), deg_to_rad(rate_deg), spec, a);
        EXPECT_FALSE(c.ok) << rate_deg << " deg/s, " << periods << " periods";
        EXPECT_GT(std::abs(c.off_counts), c.tolerance_counts);
      }
    }
  }
}

TEST(CrossingCheck, TheToleranceGrowsWithTheCrossingsSpeedOnly) {
  const EncoderAngle a;
  const HomingSpec spec;
  IndexEdges e = edges(0);
  e.cw.reset();
  const double slow = check_crossing(e, 0, deg_to_rad(2.0), spec, a).tolerance_counts;
  const double fast = check_crossing(e, 0, deg_to_rad(240.0), spec, a).tolerance_counts;
  EXPECT_NEAR(fast - slow, deg_to_rad(238.0) * spec.sample_period_s / a.count_rad(), 1.0);
  EXPECT_LT(fast, kPeriod / 4);  // still far from a lost period at the fastest turn
  // Beyond the tolerance by one count fails; within by one passes.
  EXPECT_TRUE(check_crossing(e, static_cast<std::int32_t>(slow - 1), deg_to_rad(2.0), spec, a).ok);
  EXPECT_FALSE(check_crossing(e, static_cast<std::int32_t>(slow + 1), deg_to_rad(2.0), spec, a).ok);
}

}  // namespace
}  // namespace nf::dsp

// ---- the home's moves, on an ideal dial that follows the loop's reference exactly --------------

namespace nf::dsp {
namespace {

struct IdealDial {
  explicit IdealDial(double start_rad, double mark_rad, bool mark_present = true)
      : dial(start_rad),
        mark(mark_rad),
        present(mark_present),
        loop(PositionLoopSpec{}, encoder),
        homing(spec(), encoder) {}
  static HomingSpec spec() { return HomingSpec{}; }

  std::int32_t count() const { return static_cast<std::int32_t>(std::llround(dial / encoder.count_rad())); }
  // One PWM period: the loop's update, the dial at the reference, the index sampled.
  void step() {
    LoopInput in;
    in.encoder_position = count();
    in.pwm_fault = fault_from >= 0 && loop.status().updates >= static_cast<std::uint64_t>(fault_from);
    loop.update(in);
    if (loop.status().state == LoopState::kMoving || loop.status().state == LoopState::kSettling)
      dial = loop.status().reference_rad;
    const double past = std::fmod(dial - mark, 2 * kPi);
    const bool in_mark = present && (past < 0 ? past + 2 * kPi : past) < 0.5 * 2 * kPi / 2048;
    if (in_mark && !was_in) {
      latch.position = count();
      latch.seen = true;
    }
    was_in = in_mark;
  }
  HomingStatus run(double max_s) {
    homing.start(loop, latch, encoder.dial_unwrapped_rad(count()));
    for (int i = 0; i < static_cast<int>(max_s * 20000) && homing.running(); ++i) {
      step();
      homing.update(loop, latch);
    }
    return homing.status();
  }

  double dial;
  double mark;
  bool present;
  EncoderAngle encoder;
  PositionLoop loop;
  Homing homing;
  IndexLatch latch;
  bool was_in = false;
  long fault_from = -1;
};

TEST(Homing, FindsBothEdgesOfTheMarkFromEitherSide) {
  for (double start : {0.5, 1.99, 2.0 + 1e-5, 3.0, 8.0}) {
    IdealDial d(start, 2.0);
    ASSERT_EQ(d.run(20.0), HomingStatus::kDone) << start;
    const IndexEdges& e = d.homing.edges();
    const double ccw_true = 2.0 / d.encoder.count_rad();
    // The ccw edge within the approach's scatter past the true edge (modulo whole turns).
    const double off =
        std::remainder(static_cast<double>(e.ccw) - ccw_true, static_cast<double>(d.encoder.counts_per_rev()));
    EXPECT_GE(off, -1.0) << start;
    EXPECT_LE(off, e.ccw_scatter_counts) << start;
    ASSERT_TRUE(e.cw) << start;
    EXPECT_NEAR(static_cast<double>(*e.cw - e.ccw), 32768.0, e.cw_scatter_counts + e.ccw_scatter_counts) << start;
    d.step();  // the release the home commanded, taken at the next update
    EXPECT_EQ(d.loop.status().state, LoopState::kReleased);
  }
}

TEST(Homing, NoMarkWithinTheSearchIsNoIndex) {
  IdealDial d(0.3, 2.0, false);
  EXPECT_EQ(d.run(20.0), HomingStatus::kNoIndex);
  // It gave up after the search's 1.2 turns, no further.
  EXPECT_NEAR(d.dial - 0.3, 1.2 * 2 * kPi, 1e-3);
}

TEST(Homing, AMarkSeenOnceButNotOnTheApproachIsNoIndex) {
  IdealDial d(1.9, 2.0);
  d.homing.start(d.loop, d.latch, d.encoder.dial_unwrapped_rad(d.count()));
  bool lost = false;
  for (int i = 0; i < 20 * 20000 && d.homing.running(); ++i) {
    d.step();
    if (d.latch.seen && !lost) {
      lost = true;
      d.present = false;  // the track fails after the search met it
    }
    d.homing.update(d.loop, d.latch);
  }
  EXPECT_EQ(d.homing.status(), HomingStatus::kNoIndex);
}

TEST(Homing, ALoopFaultEndsTheHome) {
  IdealDial d(0.3, 2.0);
  d.fault_from = 500;  // the PWM's over-current latch 25 ms into the search
  EXPECT_EQ(d.run(20.0), HomingStatus::kLoopFault);
  EXPECT_EQ(d.loop.status().fault, MotorFault::kOverCurrent);
}

TEST(CrossingCheck, AWideMarkNeedsTheCrossingsDirection) {
  // A mark a whole period wide: a ccw crossing that lost a period lands on the cw edge. Taken
  // with its direction it fails; only a dial barely moving may match either edge.
  const EncoderAngle a;
  const HomingSpec spec;
  IndexEdges e;
  e.ccw = 1000;
  e.ccw_scatter_counts = 40;
  e.cw = 1000 + 65536;
  e.cw_scatter_counts = 1200;
  const std::int32_t slipped = 1000 + 65536;  // ccw, one period off
  EXPECT_FALSE(check_crossing(e, slipped, deg_to_rad(60.0), spec, a).ok);
  EXPECT_TRUE(check_crossing(e, slipped, deg_to_rad(-60.0), spec, a).ok);  // a cw crossing: its own edge
  EXPECT_TRUE(check_crossing(e, 1000, deg_to_rad(60.0), spec, a).ok);
  EXPECT_FALSE(check_crossing(e, 1000, deg_to_rad(-60.0), spec, a).ok);
  EXPECT_TRUE(check_crossing(e, slipped, 0.0, spec, a).ok);  // at rest: either
}

}  // namespace
}  // namespace nf::dsp
