// Known answers of the closed-form noise statistics (sim/noise_theory.hpp).
#include "sim/noise_theory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dsp/math/earth.hpp"
#include "dsp/math/units.hpp"
#include "dsp/northfinding/drift_noise.hpp"

namespace nf::sim {
namespace {

TEST(NoiseTheory, WhiteAndRandomWalkAllanVariances) {
  GyroSpec w;
  w.arw_dprh = 0.01;
  const double n = dsp::arw_dprh_to_radprs(0.01);
  for (double tau : {0.01, 1.0, 100.0}) EXPECT_NEAR(gyro_allan_variance(w, tau) / (n * n / tau), 1.0, 1e-12);

  GyroSpec r;
  r.rrw_dphprh = 0.3;
  const double k = rrw_dphprh_to_radps_per_rts(0.3);
  EXPECT_NEAR(k, dsp::dph_to_radps(0.3) / 60.0, 1e-20);
  for (double tau : {1.0, 100.0, 1e4}) EXPECT_NEAR(gyro_allan_variance(r, tau) / (k * k * tau / 3.0), 1.0, 1e-12);
  // A gap between the windows adds k^2 * gap; white noise does not care.
  EXPECT_NEAR(mean_difference_variance(r, 60.0, 10.0) / (k * k * (70.0 - 20.0)), 1.0, 1e-12);
  EXPECT_NEAR(mean_difference_variance(w, 60.0, 10.0) / (2.0 * n * n / 60.0), 1.0, 1e-12);
}

TEST(NoiseTheory, GaussMarkovLimits) {
  const double s = 2.0, t = 50.0;
  // Short tau: like a rate random walk with k^2 = 2 s^2 / T. Long tau: like white noise with
  // N^2 = 2 s^2 T. Maximum 0.6165 s (relative) near tau = 1.89 T.
  EXPECT_NEAR(gauss_markov_allan_variance(s, t, 0.01) / (2.0 * s * s / t * 0.01 / 3.0), 1.0, 1e-3);
  EXPECT_NEAR(gauss_markov_allan_variance(s, t, 1e6) / (2.0 * s * s * t / 1e6), 1.0, 1e-3);
  double best = 0.0, at = 0.0;
  for (double tau = 10.0; tau < 500.0; tau += 0.05) {
    const double v = std::sqrt(gauss_markov_allan_variance(s, t, tau));
    if (v > best) best = v, at = tau;
  }
  EXPECT_NEAR(at / t, 1.89, 0.01);
  EXPECT_NEAR(best / s, 0.6165, 0.001);
}

TEST(NoiseTheory, TwoPositionPredictionFromTheMeanDifference) {
  GyroSpec g;
  g.arw_dprh = 0.001;
  g.scale_factor_ppm = 50.0;
  const double lat = dsp::deg_to_rad(39.1);
  const double wn = dsp::kEarthRateRadps * std::cos(lat);
  const HeadingErrorPrediction p = predict_two_position_error(g, lat, 120.0, 5.0, dsp::deg_to_rad(45.0));
  const double n = dsp::arw_dprh_to_radprs(0.001);
  EXPECT_NEAR(p.sigma_rad, std::sqrt(2.0 * n * n / 120.0) / (2.0 * wn * std::sin(dsp::deg_to_rad(45.0))), 1e-15);
  EXPECT_NEAR(p.bias_rad, -50e-6, 1e-15);  // -s cot(45 deg)
  EXPECT_NEAR(p.rms_rad, std::hypot(p.sigma_rad, p.bias_rad), 1e-18);
}

// The solver's drift model (ideal 1/f flicker and rate random walk from the Allan figures,
// dsp/northfinding/drift_noise.hpp) against what the simulated gyro does (flicker as a sum of
// Gauss-Markov terms): the variance of the difference of two means agrees within the sum's
// documented Allan ripple (-5.5 %..+1.2 %) at the paper's dwells and beyond.
TEST(NoiseTheory, TheSolversDriftModelMatchesTheSimulatedGyro) {
  GyroSpec g = *gyro_preset("f120h-m");
  g.arw_dprh = 0.0;  // the drift alone
  const dsp::DriftNoise drift{dsp::dph_to_radps(g.bias_instability_dph),
                              dsp::rrw_dphprh_to_radps_per_rts(g.rrw_dphprh)};
  for (double dwell : {60.0, 120.0, 480.0, 1800.0})
    for (double gap : {0.0, 7.0, 600.0}) {
      const double c = dwell + gap;
      const double solver = drift.mean_covariance(0, dwell, 0, dwell) +
                            drift.mean_covariance(c, c + dwell, c, c + dwell) -
                            2.0 * drift.mean_covariance(0, dwell, c, c + dwell);
      EXPECT_NEAR(solver / mean_difference_variance(g, dwell, gap), 1.0, 0.06) << dwell << " s, gap " << gap << " s";
    }
}

}  // namespace
}  // namespace nf::sim
