#include "sim/noise_theory.hpp"

#include <cassert>
#include <cmath>

#include "dsp/math/earth.hpp"
#include "dsp/math/units.hpp"
#include "sim/flicker.hpp"

namespace nf::sim {
namespace {

// Variance of the mean of a Gauss-Markov term over a window of length t.
double gm_mean_variance(const GaussMarkovTerm& g, double t) {
  const double x = t / g.tau_s;
  return 2.0 * g.sigma * g.sigma / (x * x) * (x + std::expm1(-x));
}

// Covariance of the means of a Gauss-Markov term over two windows of length t whose starts are
// d >= t apart.
double gm_mean_covariance(const GaussMarkovTerm& g, double t, double d) {
  const double x = t / g.tau_s;
  const double one_minus = -std::expm1(-x);
  return g.sigma * g.sigma / (x * x) * std::exp(-(d - t) / g.tau_s) * one_minus * one_minus;
}

}  // namespace

double gauss_markov_allan_variance(double sigma, double tau_c_s, double tau_s) {
  const GaussMarkovTerm g{tau_c_s, sigma};
  return gm_mean_variance(g, tau_s) - gm_mean_covariance(g, tau_s, tau_s);
}

double mean_difference_variance(const GyroSpec& spec, double dwell_s, double gap_s) {
  assert(dwell_s > 0.0 && gap_s >= 0.0);
  const double t = dwell_s;
  const double d = dwell_s + gap_s;  // start-to-start distance
  const double n = dsp::arw_dprh_to_radprs(spec.arw_dprh);
  double v = 2.0 * n * n / t;  // white: two independent means
  for (const GaussMarkovTerm& g : flicker_terms(dsp::dph_to_radps(spec.bias_instability_dph)))
    v += 2.0 * (gm_mean_variance(g, t) - gm_mean_covariance(g, t, d));
  // Rate random walk b(t) with E[b(s) b(u)] = k^2 min(s, u): var(m1) = k^2 t/3,
  // var(m2) = k^2 (d + t/3), cov = k^2 t/2, so var(m2 - m1) = k^2 (d - t/3).
  const double k = rrw_dphprh_to_radps_per_rts(spec.rrw_dphprh);
  v += k * k * (d - t / 3.0);
  return v;
}

double gyro_allan_variance(const GyroSpec& spec, double tau_s) {
  return 0.5 * mean_difference_variance(spec, tau_s, 0.0);
}

HeadingErrorPrediction predict_two_position_error(const GyroSpec& spec, double latitude_rad, double dwell_s,
                                                  double gap_s, double heading_minus_dial_rad) {
  const double w_n = dsp::kEarthRateRadps * std::cos(latitude_rad);
  const double s = std::sin(heading_minus_dial_rad);
  assert(s != 0.0);
  HeadingErrorPrediction p;
  p.sigma_rad = std::sqrt(mean_difference_variance(spec, dwell_s, gap_s)) / (2.0 * w_n * std::abs(s));
  p.bias_rad = -spec.scale_factor_ppm * 1e-6 * std::cos(heading_minus_dial_rad) / s;
  p.rms_rad = std::hypot(p.sigma_rad, p.bias_rad);
  return p;
}

}  // namespace nf::sim
