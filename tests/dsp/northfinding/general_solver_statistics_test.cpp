// General solver under white Gaussian noise on the position means (fixed seeds): the estimator is
// efficient (sample RMS heading error at the Cramer-Rao bound), unbiased, its reported 1-sigma is
// the bound, and its chi-square has the mean of a chi-square with `dof` degrees of freedom.
//
// Bounds. With n trials of an efficient, unbiased, Gaussian estimate, n (RMS / CRB)^2 is
// chi-square with n degrees of freedom; the test allows its central interval at z = 5 sigma
// (Wilson-Hilferty), about [0.92, 1.08] on the ratio for n = 2000: a correct implementation fails
// with probability below 1e-6, a heading sigma wrong by 10 % fails. The mean chi2 over n trials has
// standard deviation sqrt(2 dof / n); the mean error sqrt(1 / n) CRB; both allowed 5 of those.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dsp/northfinding/general_solver.hpp"
#include "tests/dsp/northfinding/solver_fixtures.hpp"

namespace nf::dsp {
namespace {

using test::heading_error;
using test::kLatitude39;
using test::Truth;

constexpr double kZ = 5.0;

// Central interval of sqrt(chi2_n / n) at +-z sigma, by the Wilson-Hilferty cube-root normal.
std::pair<double, double> rms_ratio_interval(int n) {
  const double v = 2.0 / (9.0 * n);
  const auto ratio = [&](double z) { return std::sqrt(std::pow(1.0 - v + z * std::sqrt(v), 3.0)); };
  return {ratio(-kZ), ratio(kZ)};
}

struct Scenario {
  std::string name;
  double heading_deg;
  double pitch_deg;
  double roll_deg;
  std::vector<double> dials_rad;
  std::vector<GyroAxis> axes;
  bool estimate_latitude = false;
  int trials = 2000;
  std::uint64_t seed = 1;
};

struct Outcome {
  int trials = 0;
  double rms_error_rad = 0.0;
  double mean_error_rad = 0.0;
  double crb_rad = 0.0;
  double worst_sigma_to_crb = 0.0;  // max over trials of |sigma_heading / CRB - 1|
  double chi2_mean = 0.0;
  int dof = 0;
};

// 60 s dwells of a 0.003 deg/sqrt(h) gyro: sigma of each mean 1.13e-7 rad/s (0.023 deg/h).
const double kSigma = test::mean_sigma(0.003, 60.0);

Outcome run(const Scenario& sc) {
  const Truth truth{
      deg_to_rad(sc.heading_deg), deg_to_rad(sc.pitch_deg), deg_to_rad(sc.roll_deg), kLatitude39, {1e-6, -4e-6, 2e-6}};
  const std::vector<PositionMeasurement> clean = test::make_positions(truth, sc.dials_rad, sc.axes, kSigma, 60.0);
  SolverOptions o;
  o.latitude_rad = kLatitude39;
  o.estimate_latitude = sc.estimate_latitude;
  o.coarse_heading_rad = truth.heading_rad + deg_to_rad(1.5);

  Outcome out;
  const Expected<double> crb = cramer_rao_heading_sigma(clean, truth.heading_rad, truth.latitude_rad, o);
  EXPECT_TRUE(crb) << crb.error().message;
  if (!crb) return out;
  out.crb_rad = *crb;

  test::Gaussian gauss(sc.seed);
  double sum = 0.0, sum2 = 0.0, chi2 = 0.0;
  for (int i = 0; i < sc.trials; ++i) {
    std::vector<PositionMeasurement> pos = clean;
    test::add_noise(pos, gauss);
    const Expected<Solution> s = solve_heading(pos, o);
    EXPECT_TRUE(s) << sc.name << " trial " << i << ": " << s.error().message;
    if (!s) return out;
    const double e = heading_error(s->heading_rad, truth.heading_rad);
    sum += e;
    sum2 += e * e;
    chi2 += s->chi2;
    out.dof = s->dof;
    out.worst_sigma_to_crb = std::max(out.worst_sigma_to_crb, std::abs(s->sigma_heading_rad / *crb - 1.0));
    ++out.trials;
  }
  out.mean_error_rad = sum / out.trials;
  out.rms_error_rad = std::sqrt(sum2 / out.trials);
  out.chi2_mean = chi2 / out.trials;
  return out;
}

void check(const Scenario& sc) {
  const Outcome r = run(sc);
  ASSERT_EQ(r.trials, sc.trials) << sc.name;
  const auto [lo, hi] = rms_ratio_interval(r.trials);
  const double ratio = r.rms_error_rad / r.crb_rad;
  std::printf(
      "[ stats    ] %-28s n=%d CRB %.2f arcsec, RMS/CRB %.4f (allowed %.3f..%.3f), mean error %.2f arcsec, "
      "max |sigma/CRB - 1| %.2e, chi2 mean %.3f (dof %d)\n",
      sc.name.c_str(), r.trials, rad_to_arcsec(r.crb_rad), ratio, lo, hi, rad_to_arcsec(r.mean_error_rad),
      r.worst_sigma_to_crb, r.chi2_mean, r.dof);
  EXPECT_GT(ratio, lo) << sc.name;
  EXPECT_LT(ratio, hi) << sc.name;
  EXPECT_GT(lo, 0.9);
  EXPECT_LT(hi, 1.1);
  EXPECT_LT(std::abs(r.mean_error_rad), kZ * r.crb_rad / std::sqrt(r.trials)) << sc.name;
  EXPECT_LT(r.worst_sigma_to_crb, 0.01) << sc.name;
  EXPECT_GT(r.dof, 0) << sc.name;
  EXPECT_NEAR(r.chi2_mean, r.dof, kZ * std::sqrt(2.0 * r.dof / r.trials)) << sc.name;
}

const std::vector<GyroAxis> kY{GyroAxis::Y};
const std::vector<GyroAxis> kXyz{GyroAxis::X, GyroAxis::Y, GyroAxis::Z};

TEST(GeneralSolverStatistics, FourPositionsLevel) {
  check({"4pos y level", 123.4, 0.0, 0.0, test::equally_spaced_dials(4), kY, false, 2000, 11});
}

TEST(GeneralSolverStatistics, FourPositionsTilted) {
  check(
      {"4pos y pitch 4 roll -3", 12.0, 4.0, -3.0, test::equally_spaced_dials(4, deg_to_rad(0.7)), kY, false, 2000, 12});
}

TEST(GeneralSolverStatistics, EightPositionsTilted) {
  check({"8pos y pitch -9 roll 6", 251.0, -9.0, 6.0, test::equally_spaced_dials(8), kY, false, 2000, 13});
}

TEST(GeneralSolverStatistics, FourPositionsThreeAxesTilted) {
  check({"4pos xyz pitch 4 roll -3", 300.0, 4.0, -3.0, test::equally_spaced_dials(4), kXyz, false, 2000, 14});
}

TEST(GeneralSolverStatistics, EightPositionsEstimatedLatitude) {
  // Latitude estimated (the given one only starts the search and picks the hemisphere): the heading
  // bound grows with the tilt's coupling of heading and latitude; the estimator still reaches it.
  check({"8pos y lat estimated", 77.0, 6.0, -2.0, test::equally_spaced_dials(8), kY, true, 2000, 15});
}

TEST(GeneralSolverStatistics, ConvergesInAFewIterationsAtTheRoundingFloor) {
  // Near the minimum chi2 cannot rank steps of 1e-9 sigma; the iteration must stop there rather than
  // cycle its damping (it once did, on about 1 % of noisy estimated-latitude sets, until max_iterations).
  const Truth truth{deg_to_rad(77.0), deg_to_rad(6.0), deg_to_rad(-2.0), kLatitude39, {1e-6, -4e-6, 2e-6}};
  const auto clean = test::make_positions(truth, test::equally_spaced_dials(8), kY, kSigma, 60.0);
  SolverOptions o;
  o.latitude_rad = kLatitude39;
  o.estimate_latitude = true;
  o.coarse_heading_rad = truth.heading_rad;
  test::Gaussian gauss(15);
  int worst = 0;
  for (int i = 0; i < 300; ++i) {
    auto pos = clean;
    test::add_noise(pos, gauss);
    const Expected<Solution> s = solve_heading(pos, o);
    ASSERT_TRUE(s) << "trial " << i << ": " << s.error().message;
    EXPECT_TRUE(s->converged);
    worst = std::max(worst, s->iterations);
  }
  EXPECT_LE(worst, 8);
}

}  // namespace
}  // namespace nf::dsp
