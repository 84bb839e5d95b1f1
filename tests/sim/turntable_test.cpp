// TurnProfile: the trapezoid, the overshoot and the ring-down of sim/turntable.hpp.
#include "sim/turntable.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dsp/math/units.hpp"

namespace nf::sim {
namespace {

using dsp::deg_to_rad;

// Rate by a central difference.
double rate(const TurnProfile& p, double t, double h = 1e-7) { return (p.angle(t + h) - p.angle(t - h)) / (2.0 * h); }

TEST(TurnProfile, TrapezoidReachesTheMaximumRateAndTakesItsTime) {
  const TurntableSpec spec;  // 60 deg/s, 120 deg/s^2, overshoot 0.01 deg, tau 0.3 s, 5 Hz
  const TurnProfile p(0.0, deg_to_rad(180.0), spec);
  ASSERT_TRUE(p.moves());
  // 180.01 deg: 0.5 s up to 60 deg/s (15 deg), (180.01 - 30) / 60 s cruise, 0.5 s down.
  EXPECT_NEAR(p.move_s(), 1.0 + (180.01 - 30.0) / 60.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.peak_rate_radps(), spec.max_rate_radps);
  EXPECT_NEAR(rate(p, 1.5), spec.max_rate_radps, 1e-6);
  EXPECT_NEAR(rate(p, 0.25), 0.25 * spec.accel_radps2, 1e-6);
  // The stop is the overshoot past the target; position and rate are continuous there.
  EXPECT_NEAR(p.angle(p.move_s()), deg_to_rad(180.01), 1e-12);
  EXPECT_NEAR(p.angle(p.move_s() - 1e-9), p.angle(p.move_s() + 1e-9), 1e-12);
  EXPECT_NEAR(rate(p, p.move_s(), 1e-6), 0.0, 1e-5);
  // Ring-down: below kSettledRad from settle_s() on, then exactly the target.
  EXPECT_GT(p.settle_s(), 1.0);
  EXPECT_LT(p.settle_s(), 10.0);
  for (double u = p.settle_s(); u < p.settle_s() + 0.5; u += 0.001)
    EXPECT_LE(std::abs(p.angle(p.move_s() + u) - p.target_rad()), kSettledRad);
  EXPECT_EQ(p.angle(p.total_s()), p.target_rad());
  EXPECT_EQ(p.angle(p.total_s() + 100.0), p.target_rad());
  EXPECT_EQ(p.angle(0.0), 0.0);
  EXPECT_EQ(p.angle(-1.0), 0.0);
  // It does ring: the dial swings back below the target within the first period.
  double lowest = 1e9;
  for (double u = 0.0; u < 0.2; u += 0.001) lowest = std::min(lowest, p.angle(p.move_s() + u) - p.target_rad());
  EXPECT_LT(lowest, -0.5 * spec.settle_amplitude_rad);
}

TEST(TurnProfile, ShortTurnIsATriangleAndNegativeTurnsMirror) {
  const TurntableSpec spec;
  const TurnProfile up(1.0, 1.0 + deg_to_rad(10.0), spec), down(1.0, 1.0 - deg_to_rad(10.0), spec);
  const double d = deg_to_rad(10.01);
  EXPECT_NEAR(up.move_s(), 2.0 * std::sqrt(d / spec.accel_radps2), 1e-12);
  EXPECT_NEAR(up.peak_rate_radps(), std::sqrt(d * spec.accel_radps2), 1e-12);
  EXPECT_LT(up.peak_rate_radps(), spec.max_rate_radps);
  for (double t = 0.0; t < up.total_s() + 1.0; t += 0.0137)
    EXPECT_NEAR(up.angle(t) - 1.0, 1.0 - down.angle(t), 1e-14) << t;
}

TEST(TurnProfile, NoOvershootAndNoMotion) {
  TurntableSpec spec;
  spec.settle_amplitude_rad = 0.0;
  const TurnProfile p(0.0, deg_to_rad(90.0), spec);
  EXPECT_EQ(p.settle_s(), 0.0);
  EXPECT_EQ(p.angle(p.total_s()), deg_to_rad(90.0));
  EXPECT_NEAR(p.angle(p.total_s() - 1e-6), deg_to_rad(90.0), 1e-11);

  const TurnProfile rest(0.7, 0.7, TurntableSpec{});
  EXPECT_FALSE(rest.moves());
  EXPECT_EQ(rest.total_s(), 0.0);
  EXPECT_EQ(rest.angle(5.0), 0.7);
}

TEST(TurnProfile, CriticallyDampedRingDownWithoutOscillation) {
  TurntableSpec spec;
  spec.settle_frequency_hz = 0.0;
  const TurnProfile p(0.0, deg_to_rad(45.0), spec);
  // (1 + u/tau) exp(-u/tau): no sign change, monotone approach from above.
  double last = p.angle(p.move_s());
  for (double u = 0.001; u < p.settle_s(); u += 0.001) {
    const double a = p.angle(p.move_s() + u);
    EXPECT_GE(a, p.target_rad());
    EXPECT_LE(a, last);
    last = a;
  }
  EXPECT_LE(std::abs(p.angle(p.move_s() + p.settle_s() * 0.999) - p.target_rad()), kSettledRad);
}

}  // namespace
}  // namespace nf::sim
