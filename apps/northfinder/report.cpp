#include "apps/northfinder/report.hpp"

#include <cmath>

#include <fmt/format.h>

#include "apps/northfinder/gyro_spec_file.hpp"
#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

using dsp::rad_to_arcsec;
using dsp::rad_to_deg;
using dsp::radps_to_dph;

std::string axes_name(const std::array<bool, 3>& axes) {
  std::string s;
  for (dsp::GyroAxis a : dsp::kAllGyroAxes)
    if (axes[dsp::axis_index(a)]) s += dsp::axis_name(a);
  return s;
}

nlohmann::json stats_json(const ErrorStats& s) {
  return {{"runs", s.n},
          {"rms_arcsec", rad_to_arcsec(s.rms)},
          {"rms_ci95_arcsec", {rad_to_arcsec(s.rms_low), rad_to_arcsec(s.rms_high)}},
          {"mean_arcsec", rad_to_arcsec(s.mean)},
          {"max_abs_arcsec", rad_to_arcsec(s.max_abs)}};
}

std::string stats_line(const char* label, const ErrorStats& s, std::optional<double> crb) {
  std::string line =
      fmt::format("  {:<34} RMS {:9.2f}\"  [{:.2f}, {:.2f}]  mean {:+8.2f}\"", label, rad_to_arcsec(s.rms),
                  rad_to_arcsec(s.rms_low), rad_to_arcsec(s.rms_high), rad_to_arcsec(s.mean));
  if (crb && *crb > 0.0) line += fmt::format("  x{:.3f} CRB", s.rms / *crb);
  return line + "\n";
}

}  // namespace

std::string scenario_line(const Scenario& s) {
  std::string mode = mode_name(s.plan.mode);
  if (s.plan.mode == dsp::Mode::NPosition) mode = fmt::format("{}-position", s.plan.positions);
  return fmt::format(
      "{}, gyro {} (axes {}), latitude {:.4f} deg, base heading {:.4f} deg pitch {:.3f} roll {:.3f} deg, "
      "{:g} s dwells at {:g} Hz{}{}{}",
      mode, s.gyro.name, axes_name(s.axes), rad_to_deg(s.latitude_rad), rad_to_deg(s.heading_rad),
      rad_to_deg(s.pitch_rad), rad_to_deg(s.roll_rad), s.dwell_s, s.rate_hz,
      s.plan.drift_cancelling ? ", drift-cancelling order" : "", s.estimate_latitude ? ", latitude estimated" : "",
      s.estimate_drift ? ", drift estimated" : "");
}

nlohmann::json solution_json(const dsp::Solution& sol) {
  nlohmann::json j;
  j["heading_deg"] = rad_to_deg(sol.heading_rad);
  j["sigma_deg"] = rad_to_deg(sol.sigma_heading_rad);
  j["sigma_arcsec"] = rad_to_arcsec(sol.sigma_heading_rad);
  j["sigma_white_arcsec"] = rad_to_arcsec(sol.sigma_heading_white_rad);  // the means' own scatter alone
  j["latitude_deg"] = rad_to_deg(sol.latitude_rad);
  j["latitude_estimated"] = sol.latitude_estimated;
  if (sol.latitude_estimated) j["sigma_latitude_deg"] = rad_to_deg(sol.sigma_latitude_rad);
  nlohmann::json bias = nlohmann::json::object(), sigma_bias = nlohmann::json::object();
  for (dsp::GyroAxis a : dsp::kAllGyroAxes) {
    const std::size_t i = static_cast<std::size_t>(dsp::axis_index(a));
    if (sol.bias_radps[i]) bias[std::string(1, dsp::axis_name(a))] = radps_to_dph(*sol.bias_radps[i]);
    if (sol.sigma_bias_radps[i]) sigma_bias[std::string(1, dsp::axis_name(a))] = radps_to_dph(*sol.sigma_bias_radps[i]);
  }
  j["bias_dph"] = bias;
  j["sigma_bias_dph"] = sigma_bias;
  nlohmann::json drift = nlohmann::json::object(), sigma_drift = nlohmann::json::object();
  for (dsp::GyroAxis a : dsp::kAllGyroAxes) {
    const std::size_t i = static_cast<std::size_t>(dsp::axis_index(a));
    const std::string key(1, dsp::axis_name(a));
    if (sol.drift_radps_per_s[i]) drift[key] = radps_to_dph(*sol.drift_radps_per_s[i]) * 3600.0;
    if (sol.sigma_drift_radps_per_s[i]) sigma_drift[key] = radps_to_dph(*sol.sigma_drift_radps_per_s[i]) * 3600.0;
  }
  if (!drift.empty()) {
    j["drift_dph_per_h"] = drift;  // with --estimate-drift: the bias's change per hour
    j["sigma_drift_dph_per_h"] = sigma_drift;
  }
  j["residual_rms_dph"] = radps_to_dph(sol.residual_rms_radps);
  j["chi2"] = sol.chi2;
  j["dof"] = sol.dof;
  j["iterations"] = sol.iterations;
  j["converged"] = sol.converged;
  j["positions_used"] = sol.positions_used;
  j["measurements_used"] = sol.measurements_used;
  j["ambiguity_resolved"] = sol.ambiguity_resolved;
  if (sol.alternative_heading_rad) j["alternative_heading_deg"] = rad_to_deg(*sol.alternative_heading_rad);
  return j;
}

nlohmann::json positions_json(const std::vector<dsp::PositionMeasurement>& positions) {
  nlohmann::json arr = nlohmann::json::array();
  for (const dsp::PositionMeasurement& p : positions) {
    nlohmann::json j{{"dial_deg", rad_to_deg(p.dial_rad)},
                     {"pitch_deg", rad_to_deg(p.pitch_rad)},
                     {"roll_deg", rad_to_deg(p.roll_rad)},
                     {"duration_s", p.duration_s},
                     {"mid_time_s", p.mid_time_s}};
    nlohmann::json rate = nlohmann::json::object(), sigma = nlohmann::json::object();
    for (dsp::GyroAxis a : dsp::kAllGyroAxes) {
      const std::size_t i = static_cast<std::size_t>(dsp::axis_index(a));
      if (p.rate_radps[i]) rate[std::string(1, dsp::axis_name(a))] = radps_to_dph(*p.rate_radps[i]);
      if (p.sigma_radps[i]) sigma[std::string(1, dsp::axis_name(a))] = radps_to_dph(*p.sigma_radps[i]);
    }
    j["rate_dph"] = rate;
    if (!sigma.empty()) j["sigma_dph"] = sigma;
    arr.push_back(j);
  }
  return arr;
}

std::string positions_text(const std::vector<dsp::PositionMeasurement>& positions) {
  std::string out;
  int n = 1;
  for (const dsp::PositionMeasurement& p : positions) {
    out += fmt::format("  position {:<2} dial {:9.4f} deg  pitch {:7.4f}  roll {:7.4f} deg  {:6.1f} s", n++,
                       rad_to_deg(p.dial_rad), rad_to_deg(p.pitch_rad), rad_to_deg(p.roll_rad), p.duration_s);
    for (dsp::GyroAxis a : dsp::kAllGyroAxes) {
      const std::size_t i = static_cast<std::size_t>(dsp::axis_index(a));
      if (!p.rate_radps[i]) continue;
      out += fmt::format("  g{} {:+9.4f}", dsp::axis_name(a), radps_to_dph(*p.rate_radps[i]));
      if (p.sigma_radps[i]) out += fmt::format(" +-{:.4f}", radps_to_dph(*p.sigma_radps[i]));
      out += " deg/h";
    }
    out += "\n";
  }
  return out;
}

std::string solution_text(const dsp::Solution& sol) {
  std::string out = fmt::format("heading    {:10.4f} deg\n1-sigma    {:10.2f} arcsec\n", rad_to_deg(sol.heading_rad),
                                rad_to_arcsec(sol.sigma_heading_rad));
  if (sol.latitude_estimated)
    out += fmt::format("latitude   {:10.4f} deg (estimated, 1-sigma {:.4f} deg)\n", rad_to_deg(sol.latitude_rad),
                       rad_to_deg(sol.sigma_latitude_rad));
  out += fmt::format("residual   {:10.5f} deg/h RMS over {} measurements at {} positions ({} dof)\n",
                     radps_to_dph(sol.residual_rms_radps), sol.measurements_used, sol.positions_used, sol.dof);
  if (sol.ambiguity_resolved && sol.alternative_heading_rad)
    out += fmt::format("note       two headings fit; the coarse heading chose this one over {:.4f} deg\n",
                       rad_to_deg(*sol.alternative_heading_rad));
  return out;
}

nlohmann::json run_json(const Scenario& s, const RunResult& r) {
  nlohmann::json j = solution_json(r.solution);
  j["truth_deg"] = rad_to_deg(r.truth_heading_rad);
  j["error_arcsec"] = rad_to_arcsec(r.error_rad);
  j["duration_s"] = r.duration_s;
  j["gyro_time_s"] = r.gyro_time_s;
  j["coarse_heading_deg"] = rad_to_deg(r.coarse_heading_rad);
  j["mode"] = mode_name(s.plan.mode);
  j["seed"] = s.seed;
  j["gyro"] = gyro_spec_to_json(s.gyro);
  j["positions"] = positions_json(r.positions);
  if (r.paper_error_rad) j["paper_error_arcsec"] = rad_to_arcsec(*r.paper_error_rad);
  if (r.paper_uncompensated_error_rad)
    j["paper_uncompensated_error_arcsec"] = rad_to_arcsec(*r.paper_uncompensated_error_rad);
  if (r.uncompensated_error_rad) j["uncompensated_error_arcsec"] = rad_to_arcsec(*r.uncompensated_error_rad);
  return j;
}

std::string run_text(const Scenario& s, const RunResult& r) {
  std::string out = "northfinder simulate: " + scenario_line(s) + "\n";
  out +=
      fmt::format("  coarse heading (compass) {:.2f} deg; positions planned at dial", rad_to_deg(r.coarse_heading_rad));
  for (double d : r.planned_dials_rad) out += fmt::format(" {:g}", rad_to_deg(d));
  out += " deg\n";
  out += positions_text(r.positions);
  out += solution_text(r.solution);
  out += fmt::format("truth      {:10.4f} deg\nerror      {:+10.2f} arcsec ({:+.2f} sigma)\n",
                     rad_to_deg(r.truth_heading_rad), rad_to_arcsec(r.error_rad),
                     r.solution.sigma_heading_rad > 0.0 ? r.error_rad / r.solution.sigma_heading_rad : 0.0);
  out += fmt::format("duration   {:10.1f} s of instrument time ({:.1f} s of gyro data used)\n", r.duration_s,
                     r.gyro_time_s);
  if (r.paper_error_rad)
    out += fmt::format("paper      {:+10.2f} arcsec with the paper's closed-form formula on the same data\n",
                       rad_to_arcsec(*r.paper_error_rad));
  return out;
}

nlohmann::json montecarlo_json(const CampaignLabel& s, const MonteCarloResult& m) {
  nlohmann::json j;
  j["scenario"] = s.scenario;
  j["mode"] = mode_name(s.mode);
  j["positions"] = s.positions;
  j["dwell_s"] = s.dwell_s;
  j["seed"] = s.seed;
  j["runs"] = m.runs;
  j["failures"] = m.failures;
  j["failure_reasons"] = m.failure_reasons;
  if (m.general.n == 0) return j;  // no run gave a heading: no statistics
  j["general"] = stats_json(m.general);
  j["rms_arcsec"] = rad_to_arcsec(m.general.rms);
  if (m.crb_rad) {
    j["crb_arcsec"] = rad_to_arcsec(*m.crb_rad);
    j["ratio_to_crb"] = m.general.rms / *m.crb_rad;
    j["ratio_to_crb_ci95"] = {m.general.rms_low / *m.crb_rad, m.general.rms_high / *m.crb_rad};
  }
  j["reported_sigma_arcsec"] = rad_to_arcsec(m.mean_sigma_rad);
  j["normalized_error_rms"] = m.normalized_rms;
  if (m.uncompensated) j["uncompensated"] = stats_json(*m.uncompensated);
  if (m.paper) j["paper"] = stats_json(*m.paper);
  if (m.paper_uncompensated) j["paper_uncompensated"] = stats_json(*m.paper_uncompensated);
  j["gyro_time_s"] = m.gyro_time_s;
  j["duration_s"] = m.duration_s;
  j["wall_s"] = m.wall_s;
  return j;
}

std::string montecarlo_text(const CampaignLabel& s, const MonteCarloResult& m) {
  std::string out = "northfinder montecarlo: " + s.scenario + "\n";
  out += fmt::format("  {} runs ({} failed), {:.1f} s of gyro data per run, {:.1f} s wall\n", m.runs, m.failures,
                     m.gyro_time_s, m.wall_s);
  for (const std::string& f : m.failure_reasons) out += "  failed: " + f + "\n";
  if (m.general.n == 0) return out + "  no run gave a heading: no statistics\n";
  out += fmt::format("  heading error of the {} runs with a heading (RMS, its 95 % interval, mean):\n", m.general.n);
  out += stats_line("general solver (tilt-compensated)", m.general, m.crb_rad);
  if (m.uncompensated) out += stats_line("general solver, tilt ignored", *m.uncompensated, m.crb_rad);
  if (m.paper) {
    const char* label = s.mode == dsp::Mode::FourPosition ? "paper eq. (8)" : "paper eq. (15) (tilt-compensated)";
    out += stats_line(label, *m.paper, m.crb_rad);
  }
  if (m.paper_uncompensated && s.mode == dsp::Mode::TwoPosition)
    out += stats_line("paper eq. (2) (level formula)", *m.paper_uncompensated, m.crb_rad);
  if (m.crb_rad)
    out += fmt::format("  Cramer-Rao bound (white noise)     {:9.2f}\"  ratio RMS/CRB {:.3f} [{:.3f}, {:.3f}]\n",
                       rad_to_arcsec(*m.crb_rad), m.general.rms / *m.crb_rad, m.general.rms_low / *m.crb_rad,
                       m.general.rms_high / *m.crb_rad);
  out += fmt::format("  reported 1-sigma (RMS)             {:9.2f}\"  error/sigma RMS {:.3f}\n",
                     rad_to_arcsec(m.mean_sigma_rad), m.normalized_rms);
  return out;
}

nlohmann::json allan_json(const std::vector<dsp::AllanPoint>& curve, const dsp::NoiseFigures& f) {
  nlohmann::json j;
  j["arw_dprh"] = f.arw / 60.0;  // (deg/h)*sqrt(s) -> deg/sqrt(h)
  j["bias_instability_dph"] = f.bias_instability;
  j["tau_at_minimum_s"] = f.tau_at_minimum_s;
  nlohmann::json pts = nlohmann::json::array();
  for (const dsp::AllanPoint& p : curve)
    pts.push_back(
        {{"tau_s", p.tau_s}, {"adev_dph", p.adev}, {"adev_error_dph", p.adev_error}, {"clusters", p.clusters}});
  j["curve"] = pts;
  return j;
}

std::string allan_text(const std::vector<dsp::AllanPoint>& curve, const dsp::NoiseFigures& f) {
  std::string out = "      tau_s      adev_dph     +-error   clusters\n";
  for (const dsp::AllanPoint& p : curve)
    out += fmt::format("{:11.4g} {:13.6g} {:11.3g} {:10}\n", p.tau_s, p.adev, p.adev_error, p.clusters);
  out += fmt::format("angle random walk   {:.6g} deg/sqrt(h)\n", f.arw / 60.0);
  out += fmt::format("bias instability    {:.6g} deg/h (minimum at tau = {:.4g} s)\n", f.bias_instability,
                     f.tau_at_minimum_s);
  return out;
}

}  // namespace nf::app
