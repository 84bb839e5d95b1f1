#pragma once
// The instrument's north-finding solver: weighted least squares (Gauss-Newton) over N positions at
// the dial angles the encoder measured, each with its own measured pitch and roll, using the full
// tilt model of paper eqs. (9)-(12) on any subset of gyro axes, with an unknown constant bias per
// axis, and the latitude known or (where observable) estimated.
//
// Measurement model, position i, gyro axis a (DESIGN.md frames):
//   m_ia = u_a(eta_i)^T * C_n^b(K, theta_i, psi_i) * [0, we cos(lat), we sin(lat)]^T + b_a + noise
// where u_a(eta) is row a of C_b^g(eta). Parameters: K, [lat], b_a for every axis used.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dsp/common/expected.hpp"
#include "dsp/math/units.hpp"
#include "dsp/northfinding/drift_noise.hpp"
#include "dsp/northfinding/measurement.hpp"

namespace nf::dsp {

struct SolverOptions {
  // Known latitude. When absent the latitude is estimated, which needs a geometry that observes
  // it (three or more distinct dial angles on a horizontal axis); otherwise solve refuses.
  std::optional<double> latitude_rad;
  // Estimate the latitude even though one is given (the given value is then only the start).
  bool estimate_latitude = false;
  // Coarse heading (e.g. from the compass): the start of the iteration, and the tie-breaker when
  // the geometry has two equally good solutions (two positions on one axis).
  std::optional<double> coarse_heading_rad;
  // 1-sigma of a mean that carries no sigma of its own: arw / sqrt(duration_s).
  std::optional<double> default_arw_radprs;
  // The gyro's flicker and rate random walk (its Allan figures; the same on every axis, independent
  // between axes). When set, the heading and latitude 1-sigmas count the errors they correlate
  // across the means (the weights, and so the estimate, stay those of the white noise: a sandwich
  // covariance, docs/solver.md); each mean's time span is mid_time_s +- duration_s / 2.
  std::optional<DriftNoise> drift_noise;
  // Estimate a bias drift linear in time per axis beside the bias (each mean at its mid_time_s):
  // with a forward-backward order (0-180-180-0) it costs little; it needs a mean more per axis.
  bool estimate_drift = false;
  // Axes to use where the measurements have them (indexed by axis_index()).
  std::array<bool, 3> use_axes{true, true, true};
  // Largest |pitch| and |roll| accepted (the compensable range of the instrument).
  double max_tilt_rad = deg_to_rad(15.0);
  int max_iterations = 50;
};

struct Solution {
  double heading_rad = 0.0;              // [0, 2*pi)
  double sigma_heading_rad = 0.0;        // 1-sigma from the covariance (a-priori weights; drift_noise included)
  double sigma_heading_white_rad = 0.0;  // the same from the means' own sigmas alone (white noise)
  double latitude_rad = 0.0;             // the known one, or the estimate
  bool latitude_estimated = false;
  double sigma_latitude_rad = 0.0;                          // 0 when the latitude was known
  std::array<std::optional<double>, 3> bias_radps{};        // per axis used
  std::array<std::optional<double>, 3> sigma_bias_radps{};  // per axis used
  // With estimate_drift: the bias's rate of change per axis (rad/s per s) and its 1-sigma (white).
  std::array<std::optional<double>, 3> drift_radps_per_s{};
  std::array<std::optional<double>, 3> sigma_drift_radps_per_s{};
  double residual_rms_radps = 0.0;  // RMS of the unweighted residuals
  double chi2 = 0.0;                // weighted residual sum of squares
  int dof = 0;                      // measurements - parameters
  int iterations = 0;
  bool converged = false;
  int positions_used = 0;
  int measurements_used = 0;
  // True when two headings fit equally well and the coarse heading chose between them.
  bool ambiguity_resolved = false;
  std::optional<double> alternative_heading_rad;
  // Set when the latitude was estimated without a given one and the other hemisphere fits equally
  // well with the same heading (a level base observes only |latitude|); latitude_rad is then the
  // northern one.
  std::optional<double> alternative_latitude_rad;
  std::vector<std::string> parameter_names;  // "heading", "latitude", "bias_x".."bias_z", "drift_x".."drift_z"
  // In the order of parameter_names, SI units; with drift_noise, its heading and latitude block
  // counts the drift too (the bias entries stay white: a bias is no contrast of the means).
  Eigen::MatrixXd covariance;
};

// Solves for heading. Refuses (with the field and the reason) too few positions or measurements
// for the parameters, non-finite numbers, tilt beyond max_tilt_rad, an impossible latitude, a
// latitude that is neither given nor observable, a missing sigma with no default_arw_radprs, and
// an ambiguous geometry without a coarse heading.
Expected<Solution> solve_heading(const std::vector<PositionMeasurement>& positions, const SolverOptions& options);

// The Cramer-Rao bound of the heading for this geometry and these sigmas, at the true heading and
// latitude: sqrt of the heading element of the inverse Fisher information of the same model that
// solve_heading fits (same parameters, same options). The rates in `positions` are not used.
Expected<double> cramer_rao_heading_sigma(const std::vector<PositionMeasurement>& positions, double true_heading_rad,
                                          double true_latitude_rad, const SolverOptions& options);

// Noise-free rate that gyro axis `axis` reads at this position (the model above without bias).
double model_rate(GyroAxis axis, double heading_rad, double latitude_rad, double dial_rad, double pitch_rad,
                  double roll_rad);

}  // namespace nf::dsp
