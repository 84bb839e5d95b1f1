#pragma once
// Closed-form statistics of the GyroModel's noise (white + sum-of-Gauss-Markov flicker + rate
// random walk), for the tests, the documentation and error predictions. Rates in rad/s.
// Quantization (with remainder carry its Allan variance is 3 (q dt)^2 / tau^2, far below the
// white noise at every tau here) and the constant biases (they cancel in differences) are left out.

#include "dsp/math/units.hpp"
#include "sim/gyro_model.hpp"

namespace nf::sim {

// Rate random walk: deg/h/sqrt(h) -> rad/s/sqrt(s).
using dsp::rrw_dphprh_to_radps_per_rts;

// Allan variance, rad^2/s^2, of one first-order Gauss-Markov term (stationary 1-sigma `sigma`,
// correlation time `tau_c_s`) at averaging time `tau_s`.
double gauss_markov_allan_variance(double sigma, double tau_c_s, double tau_s);

// Variance, rad^2/s^2, of m2 - m1, where m1 and m2 are the means of the gyro's noise over two
// windows of `dwell_s` each and m2 starts `gap_s` after m1 ends (the time of the turn between them).
double mean_difference_variance(const GyroSpec& spec, double dwell_s, double gap_s);

// Allan variance, rad^2/s^2, of the model at averaging time `tau_s`
// (= mean_difference_variance(spec, tau_s, 0) / 2).
double gyro_allan_variance(const GyroSpec& spec, double tau_s);

// Heading error of a level two-position run with one gyro axis (g_y): dwells of `dwell_s`, the
// second 180 deg from the first and starting `gap_s` after the first ends; `heading_minus_dial_rad`
// is K - eta1. From w1 - w2 = 2 wN cos(K - eta1): the noise gives the 1-sigma
// sqrt(var(w1 - w2)) / (2 wN |sin(K - eta1)|) and the scale-factor error s the offset
// -s cot(K - eta1) (the solver cannot tell s from a change of cos(K - eta1)).
struct HeadingErrorPrediction {
  double sigma_rad = 0.0;
  double bias_rad = 0.0;
  double rms_rad = 0.0;  // sqrt(sigma^2 + bias^2)
};
HeadingErrorPrediction predict_two_position_error(const GyroSpec& spec, double latitude_rad, double dwell_s,
                                                  double gap_s, double heading_minus_dial_rad);

}  // namespace nf::sim
