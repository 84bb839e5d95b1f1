// The paper's closed forms: hand-computed answers, agreement with model_rate, and the tilt contrast.
#include "dsp/northfinding/paper_formulas.hpp"

#include <gtest/gtest.h>

#include "dsp/math/earth.hpp"
#include "dsp/math/frames.hpp"
#include "dsp/northfinding/general_solver.hpp"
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
    EXPECT_NEAR(heading_error(two_position_eq2(w1, w2, kLatitude39, dial1, coarse), k), 0.0, kNoiseFreeTolRad) << k_deg;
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
    std::vector<PositionMeasurement> pos = test::make_positions(Truth{k, pitch, roll}, {0.0, kPi}, {GyroAxis::Y}, 1e-8);
    const double coarse = k + deg_to_rad(2.0);
    const double eq2 = *paper_heading(pos, kLatitude39, coarse, false);
    const double eq15 = *paper_heading(pos, kLatitude39, coarse, true);
    // Eq. (2) error: cos(a') = cos(4) cos(a) + tan(39.1) sin(4): degrees, not arcseconds.
    EXPECT_GT(std::abs(heading_error(eq2, k)), deg_to_rad(2.0)) << k_deg;
    EXPECT_NEAR(heading_error(eq15, k), 0.0, kNoiseFreeTolRad) << k_deg;
  }
}

// Azimuth of the horizontal projection of g_y at dial eta, minus the level relation K - eta: the
// heading error of eq. (15) at that dial, computed here from C_n^b (eq. 9) alone.
double axis_azimuth_shift(double k, double dial, double pitch, double roll) {
  const Eigen::Vector3d axis_nav = dcm_nav_to_body(k, pitch, roll).transpose() * gyro_axis_in_body(GyroAxis::Y, dial);
  return wrap_pi(std::atan2(axis_nav.x(), axis_nav.y()) - (k - dial));
}

TEST(PaperEq15, AwayFromTheAxisPlaneItIsOffByTheAzimuthShiftOfTheTiltedAxis) {
  // Eq. (15) assumes the tilt lies in the vertical plane of the sensitive axis (the paper sets
  // roll = 0 with the axis along b_y), so the axis' horizontal azimuth is K - eta_1. Turned to
  // dial 45 on a base with pitch and roll, the axis (turning in the tilted plane) points
  // delta = atan2(-sin(eta) cos(roll), cos(eta) cos(pitch) - sin(eta) sin(roll) sin(pitch)) + eta
  //       ~ -sin(2 eta) (pitch^2 - roll^2) / 4 - sin(eta)^2 pitch roll
  // away from K - eta; eq. (15) recovers that azimuth exactly (it uses the axis' true elevation) and
  // returns K + delta. The error is independent of heading, latitude and noise: geometry, not a bug.
  const double pitch = deg_to_rad(4.0), roll = deg_to_rad(-3.0);
  const auto dials = test::degrees_to_rad({45.0, 225.0});
  const double delta = axis_azimuth_shift(0.0, dials[0], pitch, roll);
  const double second_order =
      -std::sin(2 * dials[0]) * (pitch * pitch - roll * roll) / 4.0 - std::pow(std::sin(dials[0]), 2) * pitch * roll;
  EXPECT_NEAR(delta, second_order, arcsec_to_rad(1.0));
  // The figure northfinder simulate reports for its default 2-position run (pitch 4, roll -3).
  EXPECT_NEAR(rad_to_arcsec(delta), 266.65, 0.05);
  for (double lat_deg : {-45.0, 39.1, 60.0})
    for (double k_deg : {0.0, 5.0, 100.0, 175.0, 183.0, 300.0, 352.0}) {
      const double k = deg_to_rad(k_deg), lat = deg_to_rad(lat_deg);
      EXPECT_NEAR(axis_azimuth_shift(k, dials[0], pitch, roll), delta, 1e-12);
      const auto pos = test::make_positions(Truth{k, pitch, roll, lat, {0.0, 3e-6, 0.0}}, dials, {GyroAxis::Y}, 1e-8);
      const double eq15 = *paper_heading(pos, lat, k, true);
      EXPECT_NEAR(heading_error(eq15, k), delta, kNoiseFreeTolRad) << k_deg << " " << lat_deg;
      // The general solver models the dial turning in the tilted plane: exact.
      SolverOptions o = test::known_latitude(lat);
      o.coarse_heading_rad = k;
      const Expected<Solution> s = solve_heading(pos, o);
      ASSERT_TRUE(s) << s.error().message;
      EXPECT_NEAR(heading_error(s->heading_rad, k), 0.0, kNoiseFreeTolRad) << k_deg << " " << lat_deg;
    }
  // Uncompensated, eq. (2) is worse by far (the Up-rate term through the elevation of the axis).
  const auto pos = test::make_positions(Truth{deg_to_rad(100.0), pitch, roll}, dials, {GyroAxis::Y}, 1e-8);
  EXPECT_GT(std::abs(heading_error(*paper_heading(pos, kLatitude39, deg_to_rad(100.0), false), deg_to_rad(100.0))),
            5.0 * std::abs(delta));
}

TEST(PaperEq15, TheAzimuthShiftVanishesOnlyWhereTheTiltIsInTheAxisPlaneOrLevel) {
  // Dial 0 (axis = b_y): zero for any roll. Dial 90 with pitch only (axis = -b_x, horizontal) or roll
  // only (tilt in the axis plane): zero. Dial 90 with both: -pitch * roll to second order (754 arcsec
  // at 4 and -3 deg). Dial 45 with pitch only: pitch^2 / 4.
  const double p = deg_to_rad(4.0), r = deg_to_rad(-3.0);
  EXPECT_NEAR(axis_azimuth_shift(1.0, 0.0, p, r), 0.0, 1e-15);
  EXPECT_NEAR(axis_azimuth_shift(1.0, kPi, p, r), 0.0, 1e-15);
  EXPECT_NEAR(axis_azimuth_shift(1.0, kPi / 2, p, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(axis_azimuth_shift(1.0, kPi / 2, 0.0, r), 0.0, 1e-15);
  EXPECT_NEAR(axis_azimuth_shift(1.0, kPi / 2, p, r), -p * r, arcsec_to_rad(1.0));
  EXPECT_NEAR(axis_azimuth_shift(1.0, kPi / 4, p, 0.0), -p * p / 4, arcsec_to_rad(1.0));
  EXPECT_NEAR(axis_azimuth_shift(1.0, kPi / 4, 0.0, 0.0), 0.0, 1e-15);
}

// Agreement with the general solver where the paper's assumptions hold. With two means and two
// parameters (heading, bias) the solver fits them exactly, as the closed forms do, so the two agree
// on noisy means too, not only noise-free.
TEST(PaperVsSolver, Eq2AgreesOnALevelBaseWithNoise) {
  test::Gaussian gauss(21);
  for (double k_deg = 0.0; k_deg < 360.0; k_deg += 7.5) {
    const double k = deg_to_rad(k_deg), coarse = k + deg_to_rad(2.0);
    const double dial1 = first_dial_angle(FirstPositionRule::Paper, coarse);
    auto pos = test::make_positions(Truth{k, 0.0, 0.0, kLatitude39, {0.0, 2e-6, 0.0}}, {dial1, dial1 + kPi},
                                    {GyroAxis::Y}, 5e-8);
    test::add_noise(pos, gauss);
    SolverOptions o = test::known_latitude(kLatitude39);
    o.coarse_heading_rad = coarse;
    const Expected<Solution> s = solve_heading(pos, o);
    ASSERT_TRUE(s) << k_deg << ": " << s.error().message;
    EXPECT_NEAR(heading_error(*paper_heading(pos, kLatitude39, coarse, false), s->heading_rad), 0.0, 1e-9) << k_deg;
  }
}

TEST(PaperVsSolver, Eq15AgreesWhenTheTiltIsInTheAxisPlane) {
  // Dial 0/180 with any pitch and roll (axis = +-b_y), and dial 90/270 with roll only.
  test::Gaussian gauss(22);
  struct Geometry {
    double dial1_deg, pitch_deg, roll_deg;
  };
  for (const Geometry& g : {Geometry{0.0, 4.0, -3.0}, Geometry{0.0, -15.0, 15.0}, Geometry{0.0, 9.0, 0.0},
                            Geometry{90.0, 0.0, -3.0}, Geometry{90.0, 0.0, 12.0}})
    for (double k_deg : {20.0, 60.0, 135.0, 160.0, 200.0, 250.0, 300.0, 340.0}) {
      const double k = deg_to_rad(k_deg), dial1 = deg_to_rad(g.dial1_deg);
      if (std::abs(std::sin(k - dial1)) < 0.3) continue;  // axis near north-south: no two-position heading
      auto pos =
          test::make_positions(Truth{k, deg_to_rad(g.pitch_deg), deg_to_rad(g.roll_deg), kLatitude39, {0.0, 2e-6, 0.0}},
                               {dial1, dial1 + kPi}, {GyroAxis::Y}, 5e-8);
      test::add_noise(pos, gauss);
      SolverOptions o = test::known_latitude(kLatitude39);
      o.coarse_heading_rad = k + deg_to_rad(1.0);
      const Expected<Solution> s = solve_heading(pos, o);
      ASSERT_TRUE(s) << s.error().message;
      const double eq15 = *paper_heading(pos, kLatitude39, *o.coarse_heading_rad, true);
      EXPECT_NEAR(heading_error(eq15, s->heading_rad), 0.0, 1e-9) << g.dial1_deg << " " << k_deg;
    }
}

TEST(PaperVsSolver, Eq8AgreesOnALevelBaseWithNoise) {
  // Four dials 90 deg apart make the normal matrix isotropic: least squares projects the free fit
  // ((w1 - w3) / 2, (w2 - w4) / 2) radially onto the Earth-rate circle, the angle eq. (8) takes.
  test::Gaussian gauss(23);
  for (double k_deg = 0.0; k_deg < 360.0; k_deg += 7.5)
    for (bool estimate_latitude : {false, true}) {
      const double k = deg_to_rad(k_deg);
      auto pos = test::make_positions(Truth{k, 0.0, 0.0, kLatitude39, {0.0, -3e-6, 0.0}},
                                      test::equally_spaced_dials(4, deg_to_rad(12.0)), {GyroAxis::Y}, 5e-8);
      test::add_noise(pos, gauss);
      SolverOptions o = test::known_latitude(kLatitude39);
      o.estimate_latitude = estimate_latitude;
      const Expected<Solution> s = solve_heading(pos, o);
      ASSERT_TRUE(s) << s.error().message;
      EXPECT_NEAR(heading_error(*paper_heading(pos, kLatitude39, std::nullopt, false), s->heading_rad), 0.0, 1e-9)
          << k_deg << " " << estimate_latitude;
    }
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
      for (int i = 0; i < 4; ++i)
        w[static_cast<std::size_t>(i)] = model_rate(GyroAxis::Y, k, lat, dial1 + i * kPi / 2.0, 0.0, 0.0);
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
