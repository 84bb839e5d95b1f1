// Dial plans: the paper's coarse step (section 2.2), the dials of each mode, and drift-cancelling
// orders (checked through the solver: a linear bias drift leaves the heading untouched).
#include "dsp/northfinding/plan.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "dsp/northfinding/general_solver.hpp"
#include "tests/dsp/northfinding/solver_fixtures.hpp"

namespace nf::dsp {
namespace {

using test::kLatitude39;

constexpr double kAngleTol = 1e-12;

void expect_dials_deg(const Expected<std::vector<double>>& got, const std::vector<double>& want_deg) {
  ASSERT_TRUE(got) << got.error().field << ": " << got.error().message;
  ASSERT_EQ(got->size(), want_deg.size());
  for (std::size_t i = 0; i < want_deg.size(); ++i)
    EXPECT_NEAR(wrap_pi((*got)[i] - deg_to_rad(want_deg[i])), 0.0, kAngleTol) << "dial " << i;
}

TEST(Plan, PaperRuleTurnsFirstWithinTenDegreesOfNorthOrSouth) {
  // Section 2.2: coarse heading within +-10 deg or 180 +-10 deg -> turn 45 deg, that is the first position.
  for (double deg : {0.0, 3.0, 10.0, -10.0, 350.0, 355.5, 170.0, 180.0, 185.0, 190.0, 370.0, -185.0, 720.0})
    EXPECT_TRUE(paper_needs_first_turn(deg_to_rad(deg))) << deg;
  for (double deg : {10.01, 11.0, 45.0, 90.0, 169.99, 190.01, 270.0, 349.99, -11.0, 371.0})
    EXPECT_FALSE(paper_needs_first_turn(deg_to_rad(deg))) << deg;
}

TEST(Plan, PaperRuleFirstDialIs45DegreesInTheWindowAndZeroOutside) {
  for (double deg : {0.0, 9.0, -10.0, 172.0, 190.0})
    EXPECT_NEAR(first_dial_angle(FirstPositionRule::Paper, deg_to_rad(deg)), deg_to_rad(45.0), kAngleTol) << deg;
  for (double deg : {11.0, 60.0, 100.0, 200.0, 300.0})
    EXPECT_EQ(first_dial_angle(FirstPositionRule::Paper, deg_to_rad(deg)), 0.0) << deg;
}

TEST(Plan, PaperRuleKeepsTheSensitiveAxisAtLeastTenDegreesFromNorthSouth) {
  // Eq. (2) loses the heading as the axis nears north-south (d(w1 - w2)/da = -2 wN sin a): the rule
  // keeps a = K - eta_1 at least 10 deg away, and in the window moves it to 35..55 deg.
  for (double deg = 0.0; deg < 360.0; deg += 0.25) {
    const double k = deg_to_rad(deg);
    const double a = k - first_dial_angle(FirstPositionRule::Paper, k);
    EXPECT_GE(std::abs(std::sin(a)), std::sin(deg_to_rad(10.0)) - 1e-12) << deg;
    if (paper_needs_first_turn(k)) {
      EXPECT_GE(std::abs(std::sin(a)), std::sin(deg_to_rad(35.0)) - 1e-12) << deg;
    }
  }
}

TEST(Plan, OptimalRulePointsTheAxisEast) {
  for (double deg : {0.0, 37.0, 90.0, 181.0, 359.0}) {
    const double k = deg_to_rad(deg);
    const double dial = first_dial_angle(FirstPositionRule::Optimal, k);
    EXPECT_GE(dial, 0.0);
    EXPECT_LT(dial, kTwoPi);
    EXPECT_NEAR(wrap_pi(k - dial - kPi / 2), 0.0, kAngleTol) << deg;  // axis azimuth K - eta = +90 deg
  }
}

TEST(Plan, TwoPositionDials) {
  PlanOptions o;  // two-position, paper rule
  expect_dials_deg(plan_dial_angles(o, deg_to_rad(4.0)), {45.0, 225.0});
  expect_dials_deg(plan_dial_angles(o, deg_to_rad(184.0)), {45.0, 225.0});
  expect_dials_deg(plan_dial_angles(o, deg_to_rad(100.0)), {0.0, 180.0});
  o.first_position = FirstPositionRule::Optimal;
  expect_dials_deg(plan_dial_angles(o, deg_to_rad(100.0)), {10.0, 190.0});
  expect_dials_deg(plan_dial_angles(o, deg_to_rad(30.0)), {300.0, 120.0});
  EXPECT_EQ(plan_dial_angles(o, std::nullopt).error().field, "coarse_heading_rad");
  EXPECT_EQ(plan_dial_angles(o, std::nan("")).error().field, "coarse_heading_rad");
}

TEST(Plan, FourAndNPositionDials) {
  PlanOptions o;
  o.mode = Mode::FourPosition;
  expect_dials_deg(plan_dial_angles(o, std::nullopt), {0.0, 90.0, 180.0, 270.0});
  expect_dials_deg(plan_dial_angles(o, deg_to_rad(5.0)), {0.0, 90.0, 180.0, 270.0});  // no coarse step
  o.mode = Mode::NPosition;
  o.positions = 6;
  expect_dials_deg(plan_dial_angles(o, std::nullopt), {0.0, 60.0, 120.0, 180.0, 240.0, 300.0});
  o.positions = 3;
  expect_dials_deg(plan_dial_angles(o, std::nullopt), {0.0, 120.0, 240.0});
  o.positions = 360;
  const auto many = plan_dial_angles(o, std::nullopt);
  ASSERT_TRUE(many);
  EXPECT_EQ(many->size(), 360U);
  for (int bad : {1, 0, -4, 361}) {
    o.positions = bad;
    const auto e = plan_dial_angles(o, std::nullopt);
    ASSERT_FALSE(e.has_value()) << bad;
    EXPECT_EQ(e.error().field, "positions");
  }
}

TEST(Plan, DriftCancellingVisitsForwardThenBackward) {
  PlanOptions o;
  o.drift_cancelling = true;
  expect_dials_deg(plan_dial_angles(o, deg_to_rad(2.0)), {45.0, 225.0, 225.0, 45.0});
  o.mode = Mode::FourPosition;
  expect_dials_deg(plan_dial_angles(o, std::nullopt), {0.0, 90.0, 180.0, 270.0, 270.0, 180.0, 90.0, 0.0});
}

// Positions along a plan with equal dwells; the g_y bias drifts linearly in time.
std::vector<PositionMeasurement> drifting(const std::vector<double>& dials, double k, double drift_radps_per_s) {
  const test::Truth truth{k, deg_to_rad(3.0), deg_to_rad(-2.0), kLatitude39, {0.0, 1e-6, 0.0}};
  auto pos = test::make_positions(truth, dials, {GyroAxis::Y}, 1e-8, 60.0);
  for (PositionMeasurement& p : pos) *p.rate_radps[axis_index(GyroAxis::Y)] += drift_radps_per_s * p.mid_time_s;
  return pos;
}

TEST(Plan, DriftCancellingOrderMakesALinearBiasDriftHarmless) {
  // Every dial's time centroid is the middle of the run, so the drift adds the same to every dial
  // and the constant bias absorbs it; visited once each, the dials see different bias.
  const double drift = dph_to_radps(0.05) / 600.0;  // 0.05 deg/h per 10 minutes
  for (Mode mode : {Mode::TwoPosition, Mode::FourPosition})
    for (double k_deg : {30.0, 123.0, 250.0}) {
      const double k = deg_to_rad(k_deg);
      SolverOptions so = test::known_latitude(kLatitude39);
      so.coarse_heading_rad = k;
      PlanOptions po;
      po.mode = mode;
      po.drift_cancelling = true;
      const auto cancelling = solve_heading(drifting(*plan_dial_angles(po, k), k, drift), so);
      po.drift_cancelling = false;
      const auto plain = solve_heading(drifting(*plan_dial_angles(po, k), k, drift), so);
      ASSERT_TRUE(cancelling && plain);
      EXPECT_LT(std::abs(wrap_pi(cancelling->heading_rad - k)), arcsec_to_rad(0.1)) << k_deg;
      EXPECT_GT(std::abs(wrap_pi(plain->heading_rad - k)), arcsec_to_rad(10.0)) << k_deg;
    }
}

}  // namespace
}  // namespace nf::dsp
