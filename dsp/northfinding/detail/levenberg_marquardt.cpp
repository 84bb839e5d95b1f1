// Levenberg-Marquardt refinement (see levenberg_marquardt.hpp).
#include "dsp/northfinding/detail/levenberg_marquardt.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "dsp/math/units.hpp"
#include "dsp/northfinding/detail/solver_model.hpp"

namespace nf::dsp::detail {
namespace {

constexpr double kInitialLambda = 1e-6;  // the starts are close: begin as plain Gauss-Newton
constexpr double kMinLambda = 1e-12;
constexpr double kMaxLambda = 1e16;
constexpr double kStepTolerance = 1e-9;  // in units of each parameter's 1/sqrt(information)
// Relative change of chi2 below which a step is lost in rounding: chi2 is a sum of squared
// differences of nearly equal rates, so near the minimum it cannot rank steps this small.
constexpr double kChi2Resolution = 1e-12;

}  // namespace

Fit levenberg_marquardt(const Problem& p, const Eigen::VectorXd& x0, int max_iterations) {
  Fit fit{x0, chi_square(p, x0), 0, false};
  const Eigen::Index n = x0.size();
  double lambda = kInitialLambda;
  Eigen::VectorXd r;
  Eigen::MatrixXd j;
  while (fit.iterations < max_iterations) {
    ++fit.iterations;
    linearize(p, fit.x, &r, &j);
    const Eigen::MatrixXd info = j.transpose() * j;
    Eigen::VectorXd d(n);
    for (Eigen::Index i = 0; i < n; ++i) d[i] = info(i, i) > 0.0 ? 1.0 / std::sqrt(info(i, i)) : 1.0;
    const Eigen::MatrixXd scaled = d.asDiagonal() * info * d.asDiagonal();
    const Eigen::VectorXd gradient = d.asDiagonal() * (j.transpose() * r);
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
    // The (almost) undamped Gauss-Newton step and the decrease of chi2 it promises: g^T H^-1 g.
    const Eigen::VectorXd newton = (scaled + kMinLambda * identity).ldlt().solve(gradient);
    const double promised = gradient.dot(newton);
    if (newton.lpNorm<Eigen::Infinity>() < kStepTolerance || promised <= kChi2Resolution * fit.chi2) {
      // At the minimum to within what chi2 can resolve: take the last step unless it rounds uphill.
      const Eigen::VectorXd x_new = fit.x + d.asDiagonal() * newton;
      const double chi2_new = chi_square(p, x_new);
      if (chi2_new <= fit.chi2) {
        fit.x = x_new;
        fit.chi2 = chi2_new;
      }
      fit.converged = true;
      break;
    }
    for (;;) {
      const Eigen::VectorXd step_scaled = (scaled + lambda * identity).ldlt().solve(gradient);
      const Eigen::VectorXd x_new = fit.x + d.asDiagonal() * step_scaled;
      const double chi2_new = chi_square(p, x_new);
      // Strictly downhill only: accepting equal chi2 lets rounding cycle lambda up and down forever.
      if (chi2_new < fit.chi2) {
        fit.x = x_new;
        fit.chi2 = chi2_new;
        lambda = std::max(lambda * 0.1, kMinLambda);
        break;
      }
      lambda *= 10.0;
      if (lambda > kMaxLambda) {
        fit.converged = true;  // no lower chi2 within reach: the minimum, to rounding
        break;
      }
    }
    if (fit.converged) break;
  }
  return fit;
}

void normalize_angles(const Problem& p, Eigen::VectorXd& x) {
  if (p.estimate_latitude) {
    double lat = wrap_pi(x[1]);
    if (lat > kPi / 2.0) {
      lat = kPi - lat;
      x[0] += kPi;
    } else if (lat < -kPi / 2.0) {
      lat = -kPi - lat;
      x[0] += kPi;
    }
    x[1] = lat;
  }
  x[0] = wrap_two_pi(x[0]);
}

}  // namespace nf::dsp::detail
