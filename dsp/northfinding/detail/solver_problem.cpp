// Validation of the solver's input and its flattening into rows (see solver_problem.hpp).
#include "dsp/northfinding/detail/solver_problem.hpp"

#include <cmath>

#include "dsp/math/frames.hpp"
#include "dsp/northfinding/detail/text.hpp"

namespace nf::dsp::detail {
namespace {

std::optional<Error> check_options(const SolverOptions& o) {
  if (!std::isfinite(o.max_tilt_rad) || o.max_tilt_rad <= 0.0 || o.max_tilt_rad >= kPi / 2.0)
    return make_error("max_tilt_rad", "must be between 0 and 90 deg, got " + number(o.max_tilt_rad));
  if (o.max_iterations < 1) return make_error("max_iterations", "must be at least 1");
  if (o.default_arw_radprs && !(std::isfinite(*o.default_arw_radprs) && *o.default_arw_radprs > 0.0))
    return make_error("default_arw_radprs", "must be a positive finite number");
  if (o.drift_noise &&
      !(std::isfinite(o.drift_noise->bias_instability_radps) && o.drift_noise->bias_instability_radps >= 0.0 &&
        std::isfinite(o.drift_noise->rrw_radps_per_rts) && o.drift_noise->rrw_radps_per_rts >= 0.0))
    return make_error("drift_noise", "bias instability and rate random walk must be finite and >= 0");
  if (o.coarse_heading_rad && !std::isfinite(*o.coarse_heading_rad))
    return make_error("coarse_heading_rad", "not a finite number");
  if (!o.use_axes[0] && !o.use_axes[1] && !o.use_axes[2]) return make_error("use_axes", "no gyro axis selected");
  if (o.latitude_rad) return check_latitude(*o.latitude_rad, "latitude_rad");
  return std::nullopt;
}

std::optional<Error> check_attitude(std::size_t i, const PositionMeasurement& p, double max_tilt) {
  const std::array<std::pair<const char*, double>, 3> angles{
      {{"dial", p.dial_rad}, {"pitch", p.pitch_rad}, {"roll", p.roll_rad}}};
  for (const auto& [name, value] : angles)
    if (!std::isfinite(value)) return make_error(position_field(i, name), "not a finite number");
  for (const auto& [name, value] : {angles[1], angles[2]})
    if (std::abs(value) > max_tilt)
      return make_error(position_field(i, name),
                        degrees(value) + " is beyond the compensable tilt of +-" + degrees(max_tilt));
  return std::nullopt;
}

// 1/sigma^2 of one mean: its own sigma, else default_arw / sqrt(duration).
Expected<double> weight_of(std::size_t i, const PositionMeasurement& p, GyroAxis a, const SolverOptions& o) {
  const std::optional<double>& sigma = p.sigma_radps[axis_index(a)];
  if (sigma) {
    if (!(std::isfinite(*sigma) && *sigma > 0.0))
      return make_error(position_field(i, axis_member("sigma", a)), "must be a positive finite number");
    return 1.0 / (*sigma * *sigma);
  }
  if (!o.default_arw_radprs)
    return make_error(position_field(i, axis_member("sigma", a)),
                      "no sigma for this mean and no default_arw_radprs to derive one");
  if (!(std::isfinite(p.duration_s) && p.duration_s > 0.0))
    return make_error(position_field(i, "duration_s"), "must be positive to derive the sigma from default_arw_radprs");
  const double s = *o.default_arw_radprs / std::sqrt(p.duration_s);
  return 1.0 / (s * s);
}

}  // namespace

std::optional<Error> check_latitude(double latitude_rad, const std::string& field) {
  if (!std::isfinite(latitude_rad)) return make_error(field, "not a finite number");
  if (std::abs(latitude_rad) > kPi / 2.0)
    return make_error(field, "impossible latitude " + degrees(latitude_rad) + " (beyond +-90 deg)");
  if (std::abs(latitude_rad) > kMaxLatitudeRad)
    return make_error(field, "latitude " + degrees(latitude_rad) +
                                 " is too close to the pole: the horizontal "
                                 "Earth rate gives no usable heading beyond +-89 deg");
  return std::nullopt;
}

std::vector<std::string> Problem::parameter_names() const {
  std::vector<std::string> names{"heading"};
  if (estimate_latitude) names.emplace_back("latitude");
  for (GyroAxis a : kAllGyroAxes)
    if (bias_of_axis[axis_index(a)] >= 0) names.push_back(std::string("bias_") + axis_name(a));
  if (estimate_drift)
    for (GyroAxis a : kAllGyroAxes)
      if (bias_of_axis[axis_index(a)] >= 0) names.push_back(std::string("drift_") + axis_name(a));
  return names;
}

Expected<Problem> build_problem(const std::vector<PositionMeasurement>& positions, const SolverOptions& options,
                                RatesUse use) {
  if (auto e = check_options(options)) return *e;
  if (positions.empty()) return make_error("positions", "no positions");

  Problem problem;
  problem.latitude_given = options.latitude_rad.has_value();
  problem.latitude_rad = options.latitude_rad.value_or(0.0);
  problem.estimate_latitude = !problem.latitude_given || options.estimate_latitude;

  // Bias indices in axis order, for the axes that some position actually has.
  for (GyroAxis a : kAllGyroAxes) {
    if (!options.use_axes[axis_index(a)]) continue;
    for (const PositionMeasurement& p : positions)
      if (p.has(a)) {
        problem.bias_of_axis[axis_index(a)] = problem.n_bias++;
        break;
      }
  }

  for (std::size_t i = 0; i < positions.size(); ++i) {
    const PositionMeasurement& p = positions[i];
    if (auto e = check_attitude(i, p, options.max_tilt_rad)) return *e;
    if (options.drift_noise || options.estimate_drift) {
      if (!(std::isfinite(p.duration_s) && p.duration_s > 0.0))
        return make_error(position_field(i, "duration_s"),
                          "must be positive to count or estimate the drift (drift_noise, estimate_drift)");
      if (!std::isfinite(p.mid_time_s)) return make_error(position_field(i, "mid_time_s"), "not a finite number");
    }
    const Eigen::Matrix3d tilt = dcm_nav_to_body(0.0, p.pitch_rad, p.roll_rad);
    bool used = false;
    for (GyroAxis a : kAllGyroAxes) {
      const int bias = problem.bias_of_axis[axis_index(a)];
      if (bias < 0 || !p.has(a)) continue;
      const double value = *p.rate_radps[axis_index(a)];
      if (use == RatesUse::Fit && !std::isfinite(value))
        return make_error(position_field(i, axis_member("rate", a)), "not a finite number");
      const Expected<double> weight = weight_of(i, p, a, options);
      if (!weight) return weight.error();
      Row row;
      row.r = gyro_axis_in_body(a, p.dial_rad).transpose() * tilt;
      row.value = use == RatesUse::Fit ? value : 0.0;
      row.weight = *weight;
      row.bias = bias;
      row.t_begin_s = p.mid_time_s - 0.5 * p.duration_s;
      row.t_end_s = p.mid_time_s + 0.5 * p.duration_s;
      row.t_mid_s = p.mid_time_s;
      problem.rows.push_back(row);
      used = true;
    }
    if (used) ++problem.positions_used;
  }
  if (problem.rows.empty()) return make_error("positions", "no mean on a gyro axis selected by use_axes");
  problem.estimate_drift = options.estimate_drift;
  if (problem.estimate_drift) {
    std::vector<double> tw(static_cast<std::size_t>(problem.n_bias), 0.0), w(tw), spread(tw);
    for (const Row& row : problem.rows) {
      tw[static_cast<std::size_t>(row.bias)] += row.weight * row.t_mid_s;
      w[static_cast<std::size_t>(row.bias)] += row.weight;
    }
    for (std::size_t b = 0; b < tw.size(); ++b) problem.t_ref.push_back(tw[b] / w[b]);
    for (const Row& row : problem.rows) spread[static_cast<std::size_t>(row.bias)] += std::abs(problem.u(row));
    for (double s : spread)
      if (!(s > 0.0)) return make_error("positions", "the means of an axis share one time: no drift to estimate");
  }

  const auto n_rows = static_cast<int>(problem.rows.size());
  if (n_rows < problem.n_params()) {
    const std::string counts = std::to_string(n_rows) + " means cannot fit " + std::to_string(problem.n_params()) +
                               " parameters (heading" + (problem.estimate_latitude ? ", latitude" : "") + ", " +
                               std::to_string(problem.n_bias) + " bias" +
                               (problem.estimate_drift ? ", " + std::to_string(problem.n_bias) + " drift" : "") + ")";
    if (!problem.latitude_given) return make_error("latitude_rad", "not given, and " + counts + "; give the latitude");
    return make_error("positions", counts + "; use more positions or axes");
  }
  return problem;
}

}  // namespace nf::dsp::detail
