// The trapezoidal motion profile: known durations (trapezoid and triangle), the limits, continuity,
// the end state, and starts with a velocity (toward, too fast, away), on directed and random cases.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "dsp/control/motion_profile.hpp"

namespace nf::dsp {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
const MotionLimits kLimits{120 * kDeg, 360 * kDeg};

// Samples the profile on a fine grid: position and rate continuous, within the limits.
void check_shape(const MotionProfile& p, double start, double v0, double target, const MotionLimits& lim) {
  const double dt = 1e-4;
  MotionState prev = p.at(0.0);
  EXPECT_DOUBLE_EQ(prev.position_rad, start);
  EXPECT_DOUBLE_EQ(prev.rate_radps, v0);
  const double vmax = std::max(lim.max_rate_radps, std::abs(v0)) * (1 + 1e-12);
  for (double t = dt; t < p.duration_s() + 2 * dt; t += dt) {
    const MotionState s = p.at(t);
    ASSERT_LE(std::abs(s.rate_radps), vmax) << t;
    ASSERT_LE(std::abs(s.accel_radps2), lim.accel_radps2 * (1 + 1e-12)) << t;
    ASSERT_LE(std::abs(s.rate_radps - prev.rate_radps), lim.accel_radps2 * dt * (1 + 1e-9) + 1e-12) << t;
    ASSERT_NEAR(s.position_rad - prev.position_rad, 0.5 * (s.rate_radps + prev.rate_radps) * dt,
                0.5 * lim.accel_radps2 * dt * dt + 1e-12)
        << t;
    prev = s;
  }
  const MotionState end = p.at(p.duration_s());
  EXPECT_DOUBLE_EQ(end.position_rad, target);
  EXPECT_EQ(end.rate_radps, 0.0);
  // The pieces themselves end at the target (not only the clamp after the end).
  const MotionState before = p.at(p.duration_s() * (1 - 1e-12));
  EXPECT_NEAR(before.position_rad, target, 1e-9);
  EXPECT_NEAR(before.rate_radps, 0.0, 1e-9);
}

TEST(MotionProfile, TrapezoidDurationAndShape) {
  // 180 deg: 1/3 s ramps (20 deg each), 140 deg cruise at 120 deg/s.
  const MotionProfile p(0.0, 0.0, 180 * kDeg, kLimits);
  EXPECT_NEAR(p.duration_s(), 2.0 / 3.0 + 140.0 / 120.0, 1e-12);
  EXPECT_NEAR(p.peak_rate_radps(), 120 * kDeg, 1e-12);
  EXPECT_NEAR(p.at(1.0).rate_radps, 120 * kDeg, 1e-12);
  EXPECT_NEAR(p.at(1.0 / 3.0).position_rad, 20 * kDeg, 1e-12);
  check_shape(p, 0.0, 0.0, 180 * kDeg, kLimits);
  // The other way.
  const MotionProfile q(1.0, 0.0, 1.0 - 90 * kDeg, kLimits);
  EXPECT_NEAR(q.duration_s(), 2.0 / 3.0 + 50.0 / 120.0, 1e-12);
  check_shape(q, 1.0, 0.0, 1.0 - 90 * kDeg, kLimits);
}

TEST(MotionProfile, TriangleWhenTooShortForTheRate) {
  // 10 deg: 2 sqrt(d / a) = 2 sqrt(10 / 360) s, peak sqrt(a d).
  const MotionProfile p(0.0, 0.0, 10 * kDeg, kLimits);
  EXPECT_NEAR(p.duration_s(), 2.0 * std::sqrt(10.0 / 360.0), 1e-12);
  EXPECT_NEAR(p.peak_rate_radps(), std::sqrt(360 * 10) * kDeg, 1e-12);
  check_shape(p, 0.0, 0.0, 10 * kDeg, kLimits);
  // Exactly the boundary: 40 deg reaches 120 deg/s for an instant.
  const MotionProfile b(0.0, 0.0, 40 * kDeg, kLimits);
  EXPECT_NEAR(b.duration_s(), 2.0 / 3.0, 1e-12);
}

TEST(MotionProfile, NoMotionAndDefault) {
  const MotionProfile p(0.3, 0.0, 0.3, kLimits);
  EXPECT_EQ(p.duration_s(), 0.0);
  EXPECT_EQ(p.at(0.0).position_rad, 0.3);
  EXPECT_EQ(p.at(5.0).rate_radps, 0.0);
  const MotionProfile d;
  EXPECT_EQ(d.at(1.0).position_rad, 0.0);
}

TEST(MotionProfile, StartingWithAVelocity) {
  // Toward the target below the limit: the rate is carried on, it arrives sooner than from rest.
  const MotionProfile a(0.0, 60 * kDeg, 180 * kDeg, kLimits);
  check_shape(a, 0.0, 60 * kDeg, 180 * kDeg, kLimits);
  EXPECT_LT(a.duration_s(), MotionProfile(0.0, 0.0, 180 * kDeg, kLimits).duration_s());
  // Above the limit: braked down to it.
  const MotionProfile b(0.0, 200 * kDeg, 180 * kDeg, kLimits);
  check_shape(b, 0.0, 200 * kDeg, 180 * kDeg, kLimits);
  EXPECT_NEAR(b.at(80.0 / 360.0 + 0.01).rate_radps, 120 * kDeg, 1e-9);
  // Too fast to stop before the target: it goes past, stops, comes back.
  const MotionProfile c(0.0, 120 * kDeg, 5 * kDeg, kLimits);
  check_shape(c, 0.0, 120 * kDeg, 5 * kDeg, kLimits);
  EXPECT_NEAR(c.at(1.0 / 3.0).position_rad, 20 * kDeg, 1e-9);  // stopped 15 deg past
  EXPECT_NEAR(c.at(1.0 / 3.0).rate_radps, 0.0, 1e-9);
  // Away from the target: braked to rest first.
  const MotionProfile d(0.0, -60 * kDeg, 90 * kDeg, kLimits);
  check_shape(d, 0.0, -60 * kDeg, 90 * kDeg, kLimits);
  EXPECT_NEAR(d.at(1.0 / 6.0).position_rad, -5 * kDeg, 1e-9);
  // Moving, target where it is: stop and come back.
  const MotionProfile e(1.0, 30 * kDeg, 1.0, kLimits);
  check_shape(e, 1.0, 30 * kDeg, 1.0, kLimits);
}

TEST(MotionProfile, RandomStartsAndTargets) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> pos(-7.0, 7.0), rate(-3.0, 3.0), lim(0.2, 5.0);
  for (int n = 0; n < 300; ++n) {
    const MotionLimits l{lim(rng), lim(rng) * 2};
    const double s = pos(rng), v0 = n % 3 == 0 ? 0.0 : rate(rng), t = n % 7 == 0 ? s : pos(rng);
    const MotionProfile p(s, v0, t, l);
    check_shape(p, s, v0, t, l);
    if (HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace nf::dsp
