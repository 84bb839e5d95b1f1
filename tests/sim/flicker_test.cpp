// Bias instability as a sum of Gauss-Markov terms: the design's Allan deviation is flat at
// 0.664 B (closed form), the decimated simulation reproduces the closed form, and a simulated
// flicker-only gyro is flat within its estimator's scatter.
#include "sim/flicker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dsp/math/units.hpp"
#include "sim/gyro_model.hpp"
#include "sim/noise_theory.hpp"
#include "tests/sim/allan_estimate.hpp"

namespace nf::sim {
namespace {

const double kFloor = std::sqrt(2.0 * std::log(2.0) / dsp::kPi);  // 0.664: Allan floor / B

double design_adev_over_floor(double tau) {
  double v = 0.0;
  for (const GaussMarkovTerm& g : flicker_terms(1.0)) v += gauss_markov_allan_variance(g.sigma, g.tau_s, tau);
  return std::sqrt(v) / kFloor;
}

// `seconds` of output (deg/h) of a flicker-only gyro with B = 1 deg/h.
std::vector<double> flicker_only_output_dph(double rate_hz, double seconds, std::uint64_t seed) {
  GyroSpec s;
  s.bias_instability_dph = 1.0;
  GyroModel g(s, rate_hz, seed);
  const std::size_t n = static_cast<std::size_t>(rate_hz * seconds);
  std::vector<double> y(n);
  for (double& v : y) v = dsp::radps_to_dph(g.sample(0.0, 0.0));
  return y;
}

double theory_adev_dph(double tau) {
  GyroSpec s;
  s.bias_instability_dph = 1.0;
  return dsp::radps_to_dph(std::sqrt(gyro_allan_variance(s, tau)));
}

TEST(Flicker, TermsAreOneADecadeWithTheVarianceOfTheOneOverFIntegral) {
  const auto terms = flicker_terms(2.0);
  for (std::size_t k = 0; k < terms.size(); ++k) {
    EXPECT_NEAR(terms[k].tau_s, 0.3 * std::pow(10.0, double(k)), 1e-9 * terms[k].tau_s);
    EXPECT_DOUBLE_EQ(terms[k].sigma, 2.0 * std::sqrt(std::log(10.0) / dsp::kPi));
  }
}

TEST(Flicker, DesignAllanDeviationIsFlatAtTheFloor) {
  // Closed form, so the bands are the design's own ripple (docs/simulation.md prints the table).
  for (double tau = 3.0; tau <= 3000.0; tau *= 1.1) {
    SCOPED_TRACE(tau);
    EXPECT_NEAR(design_adev_over_floor(tau), 1.0, 0.025);
  }
  for (double tau = 1.0; tau <= 1.6e4; tau *= 1.1) {
    SCOPED_TRACE(tau);
    EXPECT_GT(design_adev_over_floor(tau), 0.945);
    EXPECT_LT(design_adev_over_floor(tau), 1.012);
  }
  for (double tau : {0.3, 1.0, 3.0, 10.0, 100.0, 1e3, 1e4, 3e4})
    std::printf("flicker design: tau %7g s  adev / (0.664 B) = %.4f\n", tau, design_adev_over_floor(tau));
}

TEST(Flicker, DecimatedSimulationAtOneKilohertzMatchesTheClosedForm) {
  // At 1 kHz the fastest term has nodes every 9 ms (T/33). The straight lines between nodes drop
  // a little of the variance at tau near the node spacing only. Scatter of the estimate: about
  // +-1 % at tau <= 3 s for 3000 s of data (six seeds tried).
  const std::vector<double> y = flicker_only_output_dph(1000.0, 3000.0, 11);
  const test::OverlappingAllan allan(y);
  const struct {
    double tau, lo, hi;
  } rows[] = {{0.03, 0.93, 0.98}, {0.1, 0.96, 1.01}, {0.3, 0.97, 1.02}, {1.0, 0.97, 1.03}, {3.0, 0.96, 1.04}};
  for (const auto& r : rows) {
    SCOPED_TRACE(r.tau);
    const double ratio = allan.deviation(std::size_t(std::lround(r.tau * 1000.0))) / theory_adev_dph(r.tau);
    EXPECT_GT(ratio, r.lo);
    EXPECT_LT(ratio, r.hi);
  }
}

TEST(Flicker, SimulatedFlickerOnlyGyroIsFlatNearPoint664B) {
  // 2e5 s at 100 Hz. The estimator's scatter grows with tau (about +-1 % at 10 s, +-3 % at
  // 300 s over six seeds); the bands hold that scatter plus the design's ripple.
  const std::vector<double> y = flicker_only_output_dph(100.0, 2e5, 5);
  const test::OverlappingAllan allan(y);
  for (double tau : {3.0, 10.0, 30.0, 100.0, 300.0}) {
    SCOPED_TRACE(tau);
    const double adev = allan.deviation(std::size_t(std::lround(tau * 100.0)));
    EXPECT_NEAR(adev / kFloor, 1.0, 0.06);
    EXPECT_NEAR(adev / theory_adev_dph(tau), 1.0, 0.06);
  }
  EXPECT_NEAR(allan.deviation(100) / kFloor, 0.945, 0.03);  // tau = 1 s: the band's lower edge
}

}  // namespace
}  // namespace nf::sim
