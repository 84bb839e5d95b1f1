// Encoder counts to dial angle: known answers, direction, the reference, the 32-bit wrap, and
// position_of() as the inverse of dial_rad().

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "dsp/control/encoder_angle.hpp"

namespace nf::dsp {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(EncoderAngle, KnownAnswers) {
  EncoderAngle e;  // 2048 lines: 2^27 counts per revolution
  EXPECT_EQ(e.counts_per_rev(), std::int64_t{1} << 27);
  EXPECT_DOUBLE_EQ(e.dial_rad(0), 0.0);
  EXPECT_DOUBLE_EQ(e.dial_rad(1 << 25), kPi / 2);
  EXPECT_DOUBLE_EQ(e.dial_rad(1 << 26), kPi);
  EXPECT_DOUBLE_EQ(e.dial_rad(-(1 << 25)), 3 * kPi / 2);
  EXPECT_DOUBLE_EQ(e.dial_rad(3 * (1 << 27) + (1 << 25)), kPi / 2);  // whole turns drop out
  EXPECT_DOUBLE_EQ(e.dial_unwrapped_rad(3 * (1 << 27) + (1 << 25)), 6 * kPi + kPi / 2);
  EXPECT_NEAR(e.count_rad() * 180 / kPi * 3600, 0.009656, 1e-6);  // 0.0097 arcsec per count
  // Periods and phase: 512 periods = a quarter turn.
  EXPECT_DOUBLE_EQ(e.dial_rad(512, 0), kPi / 2);
  EXPECT_DOUBLE_EQ(e.dial_rad(-1, 0x8000), e.dial_rad(-32768));
}

TEST(EncoderAngle, ReferenceDirectionAndZero) {
  EncoderAngleSpec spec;
  spec.direction = -1;
  spec.zero_rad = 0.25;
  EncoderAngle e(spec);
  e.set_reference(123456);
  EXPECT_DOUBLE_EQ(e.dial_rad(123456), 0.25);
  EXPECT_NEAR(e.dial_rad(123456 - (1 << 25)), 0.25 + kPi / 2, 1e-12);  // counting down is counter-clockwise
  EXPECT_NEAR(e.dial_unwrapped_rad(123456 + (1 << 25)), -kPi / 2, 1e-12);
  EncoderAngleSpec s1000;
  s1000.lines_per_rev = 1000;
  EXPECT_DOUBLE_EQ(EncoderAngle(s1000).dial_rad(16384000), kPi / 2);
}

TEST(EncoderAngle, TheCounterWrapIsInvisible) {
  EncoderAngle e;
  e.set_reference(2147483000);  // near the top of the 32-bit range
  const std::int32_t later = static_cast<std::int32_t>(static_cast<std::uint32_t>(2147483000) + 5000u);  // wrapped
  EXPECT_LT(later, 0);
  EXPECT_NEAR(e.dial_unwrapped_rad(later), 5000 * e.count_rad(), 1e-15);
  EXPECT_NEAR(e.dial_rad(later), 5000 * e.count_rad(), 1e-15);
}

TEST(EncoderAngle, PositionOfIsTheInverse) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(0, 2 * kPi);
  std::uniform_int_distribution<std::int32_t> ref(INT32_MIN, INT32_MAX);
  for (int n = 0; n < 10000; ++n) {
    EncoderAngleSpec spec;
    spec.direction = (n % 2) ? 1 : -1;
    spec.zero_rad = angle(rng);
    EncoderAngle e(spec);
    e.set_reference(ref(rng));
    const double a = angle(rng);
    const std::int32_t p = e.position_of(a);
    const double back = e.dial_rad(p);
    ASSERT_LE(std::fabs(std::remainder(back - a, 2 * kPi)), 0.5 * e.count_rad() + 1e-12) << n;
  }
}

}  // namespace
}  // namespace nf::dsp
