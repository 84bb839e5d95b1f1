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
  e.ccw_scatter_counts = 19;  // the approach at 2 deg/s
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
      EXPECT_NEAR(a.dial_unwrapped_rad(plus(ccw, a.counts_per_rev() / 4)), deg_to_rad(offset_deg + 90.0), a.count_rad());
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
        const CrossingCheck c = check_crossing(e, plus(edge, std::int64_t{periods} * kPeriod), deg_to_rad(rate_deg), spec, a);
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
