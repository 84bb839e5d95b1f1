// The general solver: search, refinement, choice, and the numbers the caller sees.
// The pieces live in detail/: solver_problem (validation, rows), heading_search (starts),
// levenberg_marquardt (refinement), solution_choice (ambiguity), solver_model (model, covariance).
#include "dsp/northfinding/general_solver.hpp"

#include <algorithm>
#include <cmath>

#include "dsp/math/earth.hpp"
#include "dsp/northfinding/detail/heading_search.hpp"
#include "dsp/northfinding/detail/levenberg_marquardt.hpp"
#include "dsp/northfinding/detail/solution_choice.hpp"
#include "dsp/northfinding/detail/solver_model.hpp"
#include "dsp/northfinding/detail/solver_problem.hpp"
#include "dsp/northfinding/detail/text.hpp"

namespace nf::dsp {
namespace {

using detail::Fit;
using detail::Problem;

constexpr double kSameMinimumRad = 1e-7;

// Refines every start and keeps the distinct minima, lowest chi2 first.
std::vector<Fit> local_minima(const Problem& p, int max_iterations) {
  std::vector<Fit> fits;
  for (const Eigen::VectorXd& start : detail::starting_points(p)) {
    Fit fit = detail::levenberg_marquardt(p, start, max_iterations);
    detail::normalize_angles(p, fit.x);
    const auto same = std::find_if(fits.begin(), fits.end(), [&](const Fit& f) {
      return std::abs(wrap_pi(f.x[0] - fit.x[0])) < kSameMinimumRad &&
             std::abs(detail::latitude_of(p, f.x) - detail::latitude_of(p, fit.x)) < kSameMinimumRad;
    });
    if (same == fits.end())
      fits.push_back(fit);
    else if (fit.chi2 < same->chi2)
      *same = fit;
  }
  std::sort(fits.begin(), fits.end(), [](const Fit& a, const Fit& b) { return a.chi2 < b.chi2; });
  return fits;
}

}  // namespace

Expected<Solution> solve_heading(const std::vector<PositionMeasurement>& positions, const SolverOptions& options) {
  const Expected<Problem> problem = detail::build_problem(positions, options, detail::RatesUse::Fit);
  if (!problem) return problem.error();
  const Problem& p = *problem;

  const std::vector<Fit> fits = local_minima(p, options.max_iterations);
  const Expected<detail::Choice> choice = detail::choose_solution(p, fits, options.coarse_heading_rad);
  if (!choice) return choice.error();
  const Fit& fit = fits[choice->index];
  if (!fit.converged)
    return make_error("max_iterations",
                      "the iteration did not converge in " + std::to_string(options.max_iterations) + " steps");

  Solution s;
  s.covariance = choice->covariance;
  if (options.drift_noise) {
    // Heading and latitude are contrasts of each axis' means (a bias per axis is fitted), so the
    // drift's generalized covariance gives their variance exactly; the biases keep the white one.
    const Eigen::MatrixXd drift = detail::drift_covariance(p, fit.x, choice->covariance, *options.drift_noise);
    const int angles = p.estimate_latitude ? 2 : 1;
    s.covariance.topLeftCorner(angles, angles) += drift.topLeftCorner(angles, angles);
  }
  s.heading_rad = detail::heading_of(fit.x);
  s.sigma_heading_white_rad = std::sqrt(choice->covariance(0, 0));
  s.sigma_heading_rad = std::sqrt(s.covariance(0, 0));
  s.latitude_rad = detail::latitude_of(p, fit.x);
  s.latitude_estimated = p.estimate_latitude;
  if (p.estimate_latitude) {
    if (std::abs(s.latitude_rad) > detail::kMaxLatitudeRad)
      return make_error("latitude_rad", "the estimated latitude " + detail::degrees(s.latitude_rad) +
                                            " is beyond the +-89 deg limit of the instrument");
    s.sigma_latitude_rad = std::sqrt(s.covariance(1, 1));
  }
  for (GyroAxis a : kAllGyroAxes) {
    const int b = p.bias_of_axis[axis_index(a)];
    if (b < 0) continue;
    const int k = p.bias_param(b);
    s.bias_radps[axis_index(a)] = fit.x[k];
    s.sigma_bias_radps[axis_index(a)] = std::sqrt(choice->covariance(k, k));
    if (p.estimate_drift) {
      const int d = p.drift_param(b);
      s.drift_radps_per_s[axis_index(a)] = fit.x[d];
      s.sigma_drift_radps_per_s[axis_index(a)] = std::sqrt(choice->covariance(d, d));
    }
  }
  s.residual_rms_radps = detail::residual_rms(p, fit.x);
  s.chi2 = fit.chi2;
  s.measurements_used = static_cast<int>(p.rows.size());
  s.dof = s.measurements_used - p.n_params();
  s.iterations = fit.iterations;
  s.converged = fit.converged;
  s.positions_used = p.positions_used;
  s.ambiguity_resolved = choice->ambiguity_resolved;
  s.alternative_heading_rad = choice->alternative_heading_rad;
  s.alternative_latitude_rad = choice->alternative_latitude_rad;
  s.parameter_names = p.parameter_names();
  return s;
}

Expected<double> cramer_rao_heading_sigma(const std::vector<PositionMeasurement>& positions, double true_heading_rad,
                                          double true_latitude_rad, const SolverOptions& options) {
  if (!std::isfinite(true_heading_rad)) return make_error("true_heading_rad", "not a finite number");
  if (auto e = detail::check_latitude(true_latitude_rad, "true_latitude_rad")) return *e;
  Expected<Problem> problem = detail::build_problem(positions, options, detail::RatesUse::GeometryOnly);
  if (!problem) return problem.error();
  Problem& p = *problem;
  // The information does not depend on the biases (the model is linear in them).
  Eigen::VectorXd truth = Eigen::VectorXd::Zero(p.n_params());
  truth[0] = true_heading_rad;
  if (p.estimate_latitude)
    truth[1] = true_latitude_rad;
  else
    p.latitude_rad = true_latitude_rad;
  const Expected<Eigen::MatrixXd> cov = detail::covariance(p, detail::information(p, truth));
  if (!cov) return cov.error();
  return std::sqrt((*cov)(0, 0));
}

double model_rate(GyroAxis axis, double heading_rad, double latitude_rad, double dial_rad, double pitch_rad,
                  double roll_rad) {
  return gyro_axis_in_body(axis, dial_rad)
      .dot(dcm_nav_to_body(heading_rad, pitch_rad, roll_rad) * earth_rate_nav(latitude_rad));
}

}  // namespace nf::dsp
