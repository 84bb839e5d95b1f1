#pragma once
// Internal to the general solver: the measurement model of general_solver.hpp on the rows of a
// Problem, its weighted residuals and Jacobian, and the covariance with an observability check.
// Parameter vector x = [K, (latitude when estimated), bias_0, ..., bias_{n_bias-1}, (drift_0, ... when
// estimate_drift)].

#include <Eigen/Core>

#include "dsp/common/expected.hpp"
#include "dsp/northfinding/detail/solver_problem.hpp"

namespace nf::dsp::detail {

// w(K, lat) = C_n^b(K, 0, 0) [0, wN, wU]^T and its derivatives by K and by lat.
struct LevelEarthRate {
  Eigen::Vector3d w;
  Eigen::Vector3d d_heading;
  Eigen::Vector3d d_latitude;
};
LevelEarthRate level_earth_rate(double heading_rad, double latitude_rad);

inline double heading_of(const Eigen::VectorXd& x) { return x[0]; }
inline double latitude_of(const Problem& p, const Eigen::VectorXd& x) {
  return p.estimate_latitude ? x[1] : p.latitude_rad;
}

// The full parameter vector at (K, lat) with each bias at its weighted least-squares value (the
// model is linear in the biases: each is the weighted mean of its axis' residuals).
Eigen::VectorXd with_best_biases(const Problem& p, double heading_rad, double latitude_rad);

// Residuals m - model and Jacobian d(model)/dx, each row scaled by sqrt(weight). Either may be null.
void linearize(const Problem& p, const Eigen::VectorXd& x, Eigen::VectorXd* weighted_residual,
               Eigen::MatrixXd* weighted_jacobian);

double chi_square(const Problem& p, const Eigen::VectorXd& x);            // sum of weighted residuals^2
double residual_rms(const Problem& p, const Eigen::VectorXd& x);          // RMS of unweighted residuals
Eigen::MatrixXd information(const Problem& p, const Eigen::VectorXd& x);  // J^T W J

// (J^T W J)^-1, or the refusal naming what the geometry does not observe: a singular matrix (after
// scaling to unit diagonal, reciprocal condition below 1e-12), or a heading / latitude 1-sigma
// beyond 1 rad (no information left; the linearization means nothing there).
Expected<Eigen::MatrixXd> covariance(const Problem& p, const Eigen::MatrixXd& information);

// What `drift` adds to `white_covariance` (the covariance above at x) when the estimate keeps the
// white-noise weights: A C A^T, A = (J^T W J)^-1 J^T W, C the drift's covariance of the rows (rows
// of one axis only; axes independent). Valid for the parameters that are contrasts of each axis'
// rows (heading, latitude); the bias entries it returns mean nothing.
Eigen::MatrixXd drift_covariance(const Problem& p, const Eigen::VectorXd& x, const Eigen::MatrixXd& white_covariance,
                                 const DriftNoise& drift);

}  // namespace nf::dsp::detail
