#include "dsp/northfinding/installation_calibration.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "dsp/math/units.hpp"
#include "dsp/northfinding/general_solver.hpp"

namespace nf::dsp {
namespace {

constexpr int kGridSteps = 720;  // the offset's search: every 0.5 deg
constexpr double kDerivStepRad = 1e-6;

// One position in the raw frame (the applied calibration taken out).
struct Obs {
  std::size_t run;
  double heading, latitude, dial, pitch, roll, rate, sigma;
};

double model(const Obs& o, double offset) {
  return model_rate(GyroAxis::Y, o.heading, o.latitude, o.dial + offset, o.pitch, o.roll);
}

// The linear part for a given offset: (1 + k) and the biases by weighted least squares.
struct LinearFit {
  Eigen::VectorXd x;  // [c = 1 + k, b_0, ..., b_{n-1}]
  double chi2 = 0.0;
  bool ok = false;
};

LinearFit fit_linear(const std::vector<Obs>& obs, std::size_t runs, double offset) {
  const auto n = static_cast<Eigen::Index>(runs + 1);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(obs.size()), n);
  Eigen::VectorXd y(static_cast<Eigen::Index>(obs.size()));
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    const double w = 1.0 / obs[i].sigma;
    a(r, 0) = w * model(obs[i], offset);
    a(r, 1 + static_cast<Eigen::Index>(obs[i].run)) = w;
    y(r) = w * obs[i].rate;
  }
  LinearFit f;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < n) return f;
  f.x = qr.solve(y);
  f.chi2 = (a * f.x - y).squaredNorm();
  f.ok = true;
  return f;
}

// offset + pi with a negative scale fits as well: the scale must be positive.
double chi2_at(const std::vector<Obs>& obs, std::size_t runs, double offset) {
  const LinearFit f = fit_linear(obs, runs, offset);
  return f.ok && f.x(0) > 0.0 ? f.chi2 : HUGE_VAL;
}

}  // namespace

Expected<CalibrationEstimate> estimate_installation_calibration(const std::vector<CalibrationRun>& runs) {
  if (runs.size() < 2) return make_error("runs", "expected at least 2 runs at different reference headings");
  std::vector<Obs> obs;
  const auto y = static_cast<std::size_t>(axis_index(GyroAxis::Y));
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const CalibrationRun& run = runs[r];
    const std::string at = "runs[" + std::to_string(r) + "]";
    if (run.positions.empty()) return make_error(at + ".positions", "expected at least one position");
    if (!std::isfinite(run.reference_heading_rad) || !std::isfinite(run.latitude_rad))
      return make_error(at, "expected a finite reference heading and latitude");
    const double c_applied = 1.0 + run.applied.scale_factor_ppm * 1e-6;
    for (std::size_t j = 0; j < run.positions.size(); ++j) {
      const PositionMeasurement& p = run.positions[j];
      const std::string pj = at + ".positions[" + std::to_string(j) + "]";
      if (!p.rate_radps[y] || !p.sigma_radps[y]) return make_error(pj, "expected a g_y rate with its sigma");
      if (!(*p.sigma_radps[y] > 0.0)) return make_error(pj + ".sigma", "expected a sigma > 0");
      Obs o{r,
            run.reference_heading_rad,
            run.latitude_rad,
            p.dial_rad - run.applied.index_offset_rad,
            p.pitch_rad,
            p.roll_rad,
            *p.rate_radps[y] * c_applied,
            *p.sigma_radps[y] * c_applied};
      if (!std::isfinite(o.dial) || !std::isfinite(o.rate) || !std::isfinite(o.pitch) || !std::isfinite(o.roll))
        return make_error(pj, "expected finite numbers");
      obs.push_back(o);
    }
  }
  const std::size_t params = runs.size() + 2;
  if (obs.size() <= params)
    return make_error("positions", std::to_string(obs.size()) + " positions for " + std::to_string(params) +
                                       " parameters (offset, scale factor, a bias per run): expected more");

  // The offset over the whole circle, then golden-section refinement around the best step.
  double best = 0.0, best_chi2 = HUGE_VAL;
  for (int i = 0; i < kGridSteps; ++i) {
    const double o = kTwoPi * i / kGridSteps;
    const double c2 = chi2_at(obs, runs.size(), o);
    if (c2 < best_chi2) {
      best_chi2 = c2;
      best = o;
    }
  }
  if (!std::isfinite(best_chi2))
    return make_error("runs",
                      "the geometry does not observe the scale factor and the biases (more dial angles needed)");
  double lo = best - kTwoPi / kGridSteps, hi = best + kTwoPi / kGridSteps;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = chi2_at(obs, runs.size(), x1), f2 = chi2_at(obs, runs.size(), x2);
  for (int it = 0; it < 80 && hi - lo > 1e-12; ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = chi2_at(obs, runs.size(), x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = chi2_at(obs, runs.size(), x2);
    }
  }
  const double offset = 0.5 * (lo + hi);
  const LinearFit fit = fit_linear(obs, runs.size(), offset);
  if (!fit.ok) return make_error("runs", "the geometry does not observe the scale factor and the biases");

  // Covariance of [offset, c, b...] from the whitened Jacobian of the full model.
  const auto n = static_cast<Eigen::Index>(params);
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(obs.size()), n);
  double sum_r2 = 0.0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    const double w = 1.0 / obs[i].sigma;
    const double dm =
        (model(obs[i], offset + kDerivStepRad) - model(obs[i], offset - kDerivStepRad)) / (2 * kDerivStepRad);
    jac(r, 0) = w * fit.x(0) * dm;
    jac(r, 1) = w * model(obs[i], offset);
    jac(r, 2 + static_cast<Eigen::Index>(obs[i].run)) = w;
    const double res =
        obs[i].rate - fit.x(0) * model(obs[i], offset) - fit.x(1 + static_cast<Eigen::Index>(obs[i].run));
    sum_r2 += res * res;
  }
  const Eigen::MatrixXd info = jac.transpose() * jac;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(info);
  if (lu.rank() < n)
    return make_error("runs", "the geometry does not observe the offset and the scale factor together");
  const Eigen::MatrixXd cov = lu.inverse();

  CalibrationEstimate e;
  e.runs = static_cast<int>(runs.size());
  e.positions = static_cast<int>(obs.size());
  e.chi2 = fit.chi2;
  e.dof = static_cast<int>(obs.size() - params);
  e.sigma_scale = std::max(1.0, std::sqrt(e.chi2 / e.dof));
  e.residual_rms_radps = std::sqrt(sum_r2 / static_cast<double>(obs.size()));
  e.calibration.index_offset_rad = wrap_two_pi(offset);
  if (e.calibration.index_offset_rad >= kTwoPi) e.calibration.index_offset_rad = 0.0;  // rounding at the wrap
  e.calibration.scale_factor_ppm = (fit.x(0) - 1.0) * 1e6;
  if (!(std::abs(e.calibration.scale_factor_ppm) <= kMaxScaleFactorPpm))
    return make_error("runs", "a scale factor of " + std::to_string(e.calibration.scale_factor_ppm) +
                                  " ppm: beyond +-5000 ppm, not a FOG's (wrong reference headings or latitude?)");
  e.sigma_index_offset_rad = e.sigma_scale * std::sqrt(cov(0, 0));
  e.sigma_scale_factor_ppm = e.sigma_scale * std::sqrt(cov(1, 1)) * 1e6;
  e.calibration.sigma_index_offset_rad = e.sigma_index_offset_rad;
  e.calibration.sigma_scale_factor_ppm = e.sigma_scale_factor_ppm;
  e.correlation = cov(0, 1) / std::sqrt(cov(0, 0) * cov(1, 1));
  for (std::size_t r = 0; r < runs.size(); ++r) e.bias_radps.push_back(fit.x(1 + static_cast<Eigen::Index>(r)));
  return e;
}

}  // namespace nf::dsp
