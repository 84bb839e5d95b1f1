// The drift's covariance of interval means (dsp/northfinding/drift_noise.hpp) against the
// textbook Allan variances, and the solver's 1-sigma with it (the sandwich of docs/solver.md).
#include "dsp/northfinding/drift_noise.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "dsp/math/earth.hpp"
#include "dsp/northfinding/general_solver.hpp"
#include "tests/dsp/northfinding/solver_fixtures.hpp"

namespace nf::dsp {
namespace {

using test::Truth;

// Variance of mean(c, d) - mean(a, b).
double difference_variance(const DriftNoise& n, double a, double b, double c, double d) {
  return n.mean_covariance(a, b, a, b) + n.mean_covariance(c, d, c, d) - 2.0 * n.mean_covariance(a, b, c, d);
}

const DriftNoise kFlicker{dph_to_radps(0.001), 0.0};
const DriftNoise kRrw{0.0, rrw_dphprh_to_radps_per_rts(0.0005)};
const DriftNoise kBoth{dph_to_radps(0.001), rrw_dphprh_to_radps_per_rts(0.0005)};

TEST(DriftNoise, AdjacentMeansGiveTheTextbookAllanVariance) {
  for (const DriftNoise& n : {kFlicker, kRrw, kBoth})
    for (double tau : {0.5, 60.0, 480.0, 3600.0}) {
      const double allan = 0.5 * difference_variance(n, 0.0, tau, tau, 2.0 * tau);
      EXPECT_NEAR(allan / allan_variance(0.0, n, tau), 1.0, 1e-9) << tau;
    }
  // The flicker floor is flat at 0.664 B (IEEE Std 952), the random walk rises as q^2 tau / 3.
  EXPECT_NEAR(std::sqrt(allan_variance(0.0, kFlicker, 100.0)) / kFlicker.bias_instability_radps, 0.6643, 1e-4);
  const double q = kRrw.rrw_radps_per_rts;
  EXPECT_NEAR(allan_variance(0.0, kRrw, 300.0), q * q * 100.0, 1e-12 * q * q * 100.0);
  const double arw = arw_dprh_to_radprs(0.00035);
  EXPECT_NEAR(allan_variance(arw, DriftNoise{}, 120.0), arw * arw / 120.0, 1e-30);
}

TEST(DriftNoise, ContrastsDoNotDependOnTheTimeOrigin) {
  for (const DriftNoise& n : {kFlicker, kRrw})
    for (double shift : {100.0, 5000.0}) {
      const double v = difference_variance(n, 0.0, 120.0, 300.0, 420.0);
      EXPECT_NEAR(difference_variance(n, shift, shift + 120.0, shift + 300.0, shift + 420.0) / v, 1.0, 1e-7);
    }
  // Means further apart differ more (the drift has longer to wander); both are positive.
  for (const DriftNoise& n : {kFlicker, kRrw}) {
    const double near = difference_variance(n, 0.0, 120.0, 125.0, 245.0);
    const double far = difference_variance(n, 0.0, 120.0, 1000.0, 1120.0);
    EXPECT_GT(near, 0.0);
    EXPECT_GT(far, near);
  }
}

TEST(GeneralSolver, DriftNoiseAddsTheVarianceOfTheDifferenceOfTheTwoMeans) {
  // Two positions (a = K - eta1): K comes from w1 - w2 = 2 wN cos(a), so
  // sigma_K^2 = (2 sigma^2 + var_drift(w1 - w2)) / (2 wN sin a)^2. The fixture's means span
  // [0, 120] s and [125, 245] s.
  const double k = deg_to_rad(50.0), lat = test::kLatitude39, sigma = 1e-8;
  const double wn = kEarthRateRadps * std::cos(lat);
  SolverOptions o = test::known_latitude(lat);
  o.coarse_heading_rad = k;
  const std::vector<PositionMeasurement> pos =
      test::make_positions(Truth{k, 0, 0, lat}, {0.0, kPi}, {GyroAxis::Y}, sigma);
  const Expected<Solution> white = solve_heading(pos, o);
  ASSERT_TRUE(white) << white.error().message;
  o.drift_noise = kBoth;
  const Expected<Solution> drift = solve_heading(pos, o);
  ASSERT_TRUE(drift) << drift.error().message;
  const double v = difference_variance(kBoth, 0.0, 120.0, 125.0, 245.0);
  EXPECT_NEAR(drift->sigma_heading_rad, std::sqrt(2.0 * sigma * sigma + v) / (2.0 * wn * std::sin(k)), 1e-12);
  EXPECT_NEAR(drift->sigma_heading_white_rad, white->sigma_heading_rad, 1e-15);
  EXPECT_EQ(drift->heading_rad, white->heading_rad);  // the estimate keeps the white-noise weights
  EXPECT_GT(drift->sigma_heading_rad, 1.05 * white->sigma_heading_rad);
  // No drift: the same sigma as without the option.
  o.drift_noise = DriftNoise{};
  EXPECT_NEAR(solve_heading(pos, o)->sigma_heading_rad, white->sigma_heading_rad, 1e-15);
}

TEST(GeneralSolver, FourPositionsCountTheDriftBetweenNonAdjacentMeans) {
  // Four level positions 90 deg apart: K = atan2 of the differences (w1 - w3) and (w2 - w4), each
  // spanning two dwells and a gap; the sandwich with equal weights has exactly that variance.
  const double k = deg_to_rad(20.0), lat = test::kLatitude39, sigma = 1e-8, t = 120.0, step = 125.0;
  const double wn = kEarthRateRadps * std::cos(lat);
  SolverOptions o = test::known_latitude(lat);
  o.drift_noise = kBoth;
  const Expected<Solution> s =
      solve_heading(test::make_positions(Truth{k, 0, 0, lat}, test::equally_spaced_dials(4), {GyroAxis::Y}, sigma), o);
  ASSERT_TRUE(s) << s.error().message;
  // g_y at dial eta reads wN cos(K - eta): d1 = w1 - w3 = 2 wN cos K, d2 = w2 - w4 = 2 wN sin K, and
  // K = atan2(d2, d1): dK = (cos K dd2 - sin K dd1) / (2 wN).
  const auto mean = [&](int i) { return std::pair{i * step, i * step + t}; };
  const auto cov = [&](int i, int j) {
    return kBoth.mean_covariance(mean(i).first, mean(i).second, mean(j).first, mean(j).second);
  };
  const double c = std::cos(k), sn = std::sin(k);
  // dK = (c (e2 - e4) - sn (e1 - e3)) / (2 wN): weights on e1..e4 (0-based 0..3).
  const double wts[4] = {-sn, c, sn, -c};
  double var = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) var += wts[i] * wts[j] * (cov(i, j) + (i == j ? sigma * sigma : 0.0));
  EXPECT_NEAR(s->sigma_heading_rad / (std::sqrt(var) / (2.0 * wn)), 1.0, 1e-9);
}

TEST(GeneralSolver, RefusesBadDriftNoiseAndMeansWithoutATimeSpan) {
  SolverOptions o = test::known_latitude(test::kLatitude39);
  std::vector<PositionMeasurement> pos =
      test::make_positions(Truth{1.0, 0, 0}, test::equally_spaced_dials(4), {GyroAxis::Y}, 1e-8);
  o.drift_noise = DriftNoise{-1.0, 0.0};
  EXPECT_EQ(solve_heading(pos, o).error().field, "drift_noise");
  o.drift_noise = DriftNoise{0.0, std::nan("")};
  EXPECT_EQ(solve_heading(pos, o).error().field, "drift_noise");
  o.drift_noise = kBoth;
  pos[2].duration_s = 0.0;
  EXPECT_EQ(solve_heading(pos, o).error().field, "positions[2].duration_s");
}

// A bias drifting linearly in time: the forward-backward order with the drift estimated gives the
// heading exactly and the drift's rate; the plain order with a constant bias does not.
TEST(GeneralSolver, EstimatesALinearBiasDriftBesideTheHeading) {
  const double k = deg_to_rad(60.0), lat = test::kLatitude39, rate = 2e-10;  // 0.00004 deg/h per s
  SolverOptions o = test::known_latitude(lat);
  o.coarse_heading_rad = k;
  const auto drifting = [&](std::vector<double> dials) {
    std::vector<PositionMeasurement> pos =
        test::make_positions(Truth{k, deg_to_rad(4.0), deg_to_rad(-3.0), lat}, dials, {GyroAxis::Y}, 1e-8);
    for (PositionMeasurement& p : pos) *p.rate_radps[1] += 3e-7 + rate * p.mid_time_s;
    return pos;
  };
  o.estimate_drift = true;
  const Expected<Solution> s = solve_heading(drifting({0.0, kPi, kPi, 0.0}), o);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_NEAR(wrap_pi(s->heading_rad - k), 0.0, 1e-9);
  EXPECT_NEAR(*s->drift_radps_per_s[1], rate, 1e-15);
  EXPECT_GT(*s->sigma_drift_radps_per_s[1], 0.0);
  EXPECT_EQ(s->parameter_names.back(), "drift_y");
  // Without the drift, the plain two-position order reads the drift between its dwells as heading.
  o.estimate_drift = false;
  const Expected<Solution> plain = solve_heading(drifting({0.0, kPi}), o);
  ASSERT_TRUE(plain) << plain.error().message;
  // rate x 125 s between the dwells / (2 wN sin 60 deg) = 2.6e-4 rad (53").
  EXPECT_GT(std::abs(wrap_pi(plain->heading_rad - k)), 2e-4);
  // Two means cannot hold a heading, a bias and a drift.
  o.estimate_drift = true;
  EXPECT_EQ(solve_heading(drifting({0.0, kPi}), o).error().field, "positions");
}

}  // namespace
}  // namespace nf::dsp
