// The paper's closed forms: hand-computed answers, agreement with model_rate, and the tilt contrast.
#include "dsp/northfinding/paper_formulas.hpp"

#include <gtest/gtest.h>

#include "dsp/math/earth.hpp"
#include "dsp/northfinding/plan.hpp"
#include "tests/dsp/northfinding/solver_fixtures.hpp"

namespace nf::dsp::paper {
namespace {

using test::heading_error;
using test::kLatitude39;
using test::Truth;

constexpr double kNoiseFreeTolRad = 1e-9;  // 0.0002 arcsec

// Latitude 60 deg: wN = we / 2 = 3.6460575e-5 rad/s, wU = we * sqrt(3) / 2.
constexpr double kLat60 = kPi / 3.0;
constexpr double kHalfWN60 = 1.82302875e-5;  // wN / 2 at 60 deg

TEST(PaperEq2, HandComputedSixtyDegrees) {
  // w1 - w2 = 2 wN cos(a) with cos(a) = 1/2: a = 60 deg; the common 1e-6 bias cancels.
  const double w1 = kHalfWN60 + 1e-6, w2 = -kHalfWN60 + 1e-6;
  EXPECT_NEAR(two_position_eq2(w1, w2, kLat60, 0.0, deg_to_rad(55.0)), deg_to_rad(60.0), 1e-12);
  // The coarse heading on the other side picks the other root, K = -60 deg = 300 deg.
  EXPECT_NEAR(two_position_eq2(w1, w2, kLat60, 0.0, deg_to_rad(-50.0)), deg_to_rad(300.0), 1e-12);
  // Dial 1 at 45 deg: K = 45 + 60.
  EXPECT_NEAR(two_position_eq2(w1, w2, kLat60, deg_to_rad(45.0), deg_to_rad(100.0)), deg_to_rad(105.0), 1e-12);
}

TEST(PaperEq2, ClampsArgumentBeyondOne) {
  // |w1 - w2| a little above 2 wN (noise, axis near north): arccos(1) = 0, not NaN.
  EXPECT_NEAR(two_position_eq2(2.0 * kHalfWN60 * 1.001, -2.0 * kHalfWN60 * 1.001, kLat60, 0.3, 0.3), 0.3, 1e-12);
  EXPECT_NEAR(two_position_eq2(-2.0 * kHalfWN60 * 1.001, 2.0 * kHalfWN60 * 1.001, kLat60, 0.0, 3.0), kPi, 1e-12);
}

TEST(PaperEq2, MatchesModelRateOnALevelBaseOverAllHeadings) {
  for (double k_deg = 0.0; k_deg < 360.0; k_deg += 5.0) {
    const double k = deg_to_rad(k_deg);
    const double dial1 = first_dial_angle(FirstPositionRule::Paper, k);
    const double w1 = model_rate(GyroAxis::Y, k, kLatitude39, dial1, 0.0, 0.0) + 3e-7;
    const double w2 = model_rate(GyroAxis::Y, k, kLatitude39, dial1 + kPi, 0.0, 0.0) + 3e-7;
    const double coarse = k + deg_to_rad(3.0);
    EXPECT_NEAR(heading_error(two_position_eq2(w1, w2, kLatitude39, dial1, coarse), k), 0.0, kNoiseFreeTolRad)
        << k_deg;
  }
}

TEST(PaperEq15, HandComputedThirtyDegreePitch) {
  // Latitude 30: wN = we sqrt(3)/2, wU = we/2. Axis raised 30 deg, a = 90 deg:
  // w1 = wN cos30 cos90 + wU sin30 = we/4, w2 = -we/4; eq. (15) gives cos(a) = 0.
  const double lat = kPi / 6.0, pitch = kPi / 6.0;
  const double w1 = kEarthRateRadps / 4.0, w2 = -kEarthRateRadps / 4.0;
  EXPECT_NEAR(two_position_tilted_eq15(w1, w2, lat, pitch, 0.0, deg_to_rad(80.0)), deg_to_rad(90.0), 1e-12);
  // Eq. (2) on the same readings takes the Up-rate term for heading: cos(a) = (we/2) / (sqrt(3) we).
  EXPECT_NEAR(two_position_eq2(w1, w2, lat, 0.0, deg_to_rad(80.0)), std::acos(0.5 / std::sqrt(3.0)), 1e-12);
}

TEST(PaperEq15, IsExactAtDialZeroForAnyRoll) {
  // At dial 0, g_y = b_y: its elevation is the pitch and its azimuth the heading whatever the roll.
  for (double k_deg : {20.0, 45.0, 100.0, 160.0, 200.0, 300.0})
    for (double roll_deg : {-15.0, -3.0, 0.0, 7.0}) {
      const double k = deg_to_rad(k_deg), pitch = deg_to_rad(4.0), roll = deg_to_rad(roll_deg);
      const double w1 = model_rate(GyroAxis::Y, k, kLatitude39, 0.0, pitch, roll);
      const double w2 = model_rate(GyroAxis::Y, k, kLatitude39, kPi, pitch, roll);
      EXPECT_NEAR(sensitive_axis_elevation(0.0, pitch, roll), pitch, 1e-15);
      const double got = two_position_tilted_eq15(w1, w2, kLatitude39, pitch, 0.0, k + deg_to_rad(2.0));
      EXPECT_NEAR(heading_error(got, k), 0.0, kNoiseFreeTolRad) << k_deg << " " << roll_deg;
    }
}

TEST(PaperEq15, SensitiveAxisElevationAtQuarterTurnIsTheRollTerm) {
  // Dial 90: g_y = -b_x, whose Up component is sin(roll) cos(pitch).
  const double pitch = deg_to_rad(4.0), roll = deg_to_rad(-3.0);
  EXPECT_NEAR(sensitive_axis_elevation(kPi / 2.0, pitch, roll), std::asin(std::sin(roll) * std::cos(pitch)), 1e-15);
}

// The contrast the paper's section 3 describes: 4 deg of pitch along the axis at 39.1 N.
TEST(PaperEq15, TiltCompensationRemovesTheLargePitchErrorOfEq2) {
  const double pitch = deg_to_rad(4.0), roll = deg_to_rad(-3.0);
  for (double k_deg : {30.0, 45.0, 60.0, 120.0, 135.0, 240.0, 300.0}) {
    const double k = deg_to_rad(k_deg);
    std::vector<PositionMeasurement> pos =
        test::make_positions(Truth{k, pitch, roll}, {0.0, kPi}, {GyroAxis::Y}, 1e-8);
    const double coarse = k + deg_to_rad(2.0);
    const double eq2 = *paper_heading(pos, kLatitude39, coarse, false);
    const double eq15 = *paper_heading(pos, kLatitude39, coarse, true);
    // Eq. (2) error: cos(a') = cos(4) cos(a) + tan(39.1) sin(4): degrees, not arcseconds.
    EXPECT_GT(std::abs(heading_error(eq2, k)), deg_to_rad(2.0)) << k_deg;
    EXPECT_NEAR(heading_error(eq15, k), 0.0, kNoiseFreeTolRad) << k_deg;
  }
}

TEST(PaperEq15, CrossTiltAwayFromDialZeroLeavesASecondOrderError) {
  // Dial 45 deg: both tilts reach the axis; eq. (15) uses its elevation but ignores the small shift
  // of its horizontal azimuth (order pitch * roll), as the paper does.
  const double k = deg_to_rad(100.0), pitch = deg_to_rad(4.0), roll = deg_to_rad(-3.0);
  std::vector<PositionMeasurement> pos =
      test::make_positions(Truth{k, pitch, roll}, test::degrees_to_rad({45.0, 225.0}), {GyroAxis::Y}, 1e-8);
  const double eq15 = *paper_heading(pos, kLatitude39, k, true);
  const double err = std::abs(heading_error(eq15, k));
  EXPECT_LT(err, deg_to_rad(4.0) * deg_to_rad(3.0));  // below pitch * roll (37 arcsec)
  const double eq2 = *paper_heading(pos, kLatitude39, k, false);
  EXPECT_GT(std::abs(heading_error(eq2, k)), 5.0 * err);
}

TEST(PaperEq8, HandComputedThirtyDegrees) {
  // a = 30 deg: w = X {cos30, sin30, -cos30, -sin30} + bias with X = 1e-5; dial 1 at 10 deg.
  const double b = 2e-7;
  const double w1 = 8.660254037844386e-6 + b, w2 = 5e-6 + b, w3 = -8.660254037844386e-6 + b, w4 = -5e-6 + b;
  EXPECT_NEAR(four_position_eq8(w1, w2, w3, w4, deg_to_rad(10.0)), deg_to_rad(40.0), 1e-12);
  // All four quadrants (atan2, not the paper's atan).
  EXPECT_NEAR(four_position_eq8(-w1 + 2 * b, w2, -w3 + 2 * b, w4, 0.0), deg_to_rad(150.0), 1e-12);
  EXPECT_NEAR(four_position_eq8(-w1 + 2 * b, -w2 + 2 * b, -w3 + 2 * b, -w4 + 2 * b, 0.0), deg_to_rad(210.0), 1e-12);
}

TEST(PaperEq8, MatchesModelRateOnALevelBaseWithoutLatitude) {
  for (double lat_deg : {-60.0, 10.0, 39.1, 75.0})
    for (double k_deg = 0.0; k_deg < 360.0; k_deg += 5.0) {
      const double k = deg_to_rad(k_deg), lat = deg_to_rad(lat_deg), dial1 = deg_to_rad(7.0);
      std::array<double, 4> w{};
      for (int i = 0; i < 4; ++i) w[static_cast<std::size_t>(i)] = model_rate(GyroAxis::Y, k, lat, dial1 + i * kPi / 2.0, 0.0, 0.0);
      EXPECT_NEAR(heading_error(four_position_eq8(w[0], w[1], w[2], w[3], dial1), k), 0.0, kNoiseFreeTolRad);
    }
}

TEST(PaperHeading, UsesTheFirstPositionsDial) {
  const double k = deg_to_rad(200.0);
  const auto pos = test::make_positions(Truth{k}, test::equally_spaced_dials(4, deg_to_rad(33.0)), {GyroAxis::Y}, 1e-8);
  EXPECT_NEAR(heading_error(*paper_heading(pos, kLatitude39, std::nullopt, false), k), 0.0, kNoiseFreeTolRad);
}

TEST(PaperHeading, Refusals) {
  const auto two = test::make_positions(Truth{1.0}, {0.0, kPi}, {GyroAxis::Y}, 1e-8);
  const auto three = test::make_positions(Truth{1.0}, test::equally_spaced_dials(3), {GyroAxis::Y}, 1e-8);
  EXPECT_EQ(paper_heading(three, kLatitude39, 1.0, false).error().field, "positions");
  EXPECT_EQ(paper_heading(two, kLatitude39, std::nullopt, false).error().field, "coarse_heading_rad");
  EXPECT_EQ(paper_heading(two, deg_to_rad(90.0), 1.0, false).error().field, "latitude_rad");
  EXPECT_EQ(paper_heading(two, std::nan(""), 1.0, false).error().field, "latitude_rad");
  auto no_y = two;
  no_y[1].rate_radps[axis_index(GyroAxis::Y)].reset();
  EXPECT_EQ(paper_heading(no_y, kLatitude39, 1.0, false).error().field, "positions[1].rate.y");
  auto nan_rate = two;
  nan_rate[0].rate_radps[axis_index(GyroAxis::Y)] = std::nan("");
  EXPECT_EQ(paper_heading(nan_rate, kLatitude39, 1.0, false).error().field, "positions[0].rate.y");
  auto nan_pitch = two;
  nan_pitch[0].pitch_rad = std::nan("");
  EXPECT_EQ(paper_heading(nan_pitch, kLatitude39, 1.0, true).error().field, "positions[0].pitch");
}

}  // namespace
}  // namespace nf::dsp::paper
