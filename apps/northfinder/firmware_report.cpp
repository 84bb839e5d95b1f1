// The firmware run's report: what the host received, against the truth and the scenario.

#include <fmt/format.h>

#include "apps/northfinder/calibration_file.hpp"
#include "apps/northfinder/firmware_sim.hpp"
#include "apps/northfinder/report.hpp"
#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

const char* fidelity_name(Fidelity f) { return f == Fidelity::kRtl ? "rtl" : "model"; }

}  // namespace

nlohmann::json firmware_run_json(const ScenarioFile& s, const FirmwareRun& r) {
  using dsp::rad_to_arcsec;
  using dsp::rad_to_deg;
  nlohmann::json j;
  j["scenario"] = s.name;
  j["fidelity"] = fidelity_name(r.fidelity);
  j["state"] = r.state;
  j["fault"] = r.fault;
  j["fault_code"] = r.fault_code;
  j["heading_deg"] = r.heading_rad ? nlohmann::json(rad_to_deg(*r.heading_rad)) : nlohmann::json();
  j["sigma_deg"] = r.sigma_rad ? nlohmann::json(rad_to_deg(*r.sigma_rad)) : nlohmann::json();
  j["sigma_arcsec"] = r.sigma_rad ? nlohmann::json(rad_to_arcsec(*r.sigma_rad)) : nlohmann::json();
  j["truth_deg"] = rad_to_deg(r.truth_rad);
  j["initial_dial_deg"] = rad_to_deg(r.initial_dial_rad);
  j["error_arcsec"] = r.error_rad ? nlohmann::json(rad_to_arcsec(*r.error_rad)) : nlohmann::json();
  j["calibration"] = calibration_json(s.calibration);
  j["calibration"]["source"] = s.calibration_source;
  j["calibration"]["reported"] = r.calibration_reported;
  j["instrument_s"] = r.sim_s;
  j["wall_s"] = r.wall_s;
  if (r.fidelity == Fidelity::kRtl) {
    j["fpga_cycles_per_s"] = r.cycles_per_s;
    j["fpga_cycles_per_cpu_s"] = r.cycles_per_cpu_s;
  }
  if (r.model_twin) {
    const ModelTwin& m = *r.model_twin;
    j["model_twin"] = {
        {"state", m.state},
        {"fault_code", m.fault_code},
        {"heading_deg", m.heading_rad ? nlohmann::json(rad_to_deg(*m.heading_rad)) : nlohmann::json()},
        {"sigma_deg", m.sigma_rad ? nlohmann::json(rad_to_deg(*m.sigma_rad)) : nlohmann::json()},
        {"difference_arcsec", m.difference_rad ? nlohmann::json(rad_to_arcsec(*m.difference_rad)) : nlohmann::json()}};
  }
  j["heading_talker"] = s.flags.heading_talker;
  // The heading sentence after the answer's $PNSKHDG, as the host decoded it (null: none came).
  j["hdt"] =
      r.hdt
          ? nlohmann::json{{"talker", r.hdt->talker},
                           {"heading_deg", r.hdt->heading_deg ? nlohmann::json(*r.hdt->heading_deg) : nlohmann::json()},
                           {"sentence", r.hdt->sentence}}
          : nlohmann::json();
  j["hdt_agrees"] = r.hdt_agrees;
  j["answered"] = r.answered;
  j["as_expected"] = r.as_expected;
  j["verdict"] = r.verdict;
  if (r.result) {
    if (r.result->coarse_heading_rad) j["coarse_heading_deg"] = rad_to_deg(*r.result->coarse_heading_rad);
    j["positions"] = positions_json(r.result->positions);
  }
  j["sentences"] = r.sentences;
  return j;
}

std::string firmware_run_text(const ScenarioFile& s, const FirmwareRun& r) {
  using dsp::rad_to_arcsec;
  using dsp::rad_to_deg;
  std::string t;
  if (!s.description.empty()) t += s.description + "\n";
  t += fmt::format("firmware at {} fidelity: {} after {:.1f} s of instrument time ({:.2f} s wall)\n",
                   fidelity_name(r.fidelity), r.state.empty() ? "no answer" : r.state, r.sim_s, r.wall_s);
  if (r.heading_rad && r.sigma_rad)
    t += fmt::format("heading {:.4f} deg, 1-sigma {:.1f}\", truth {:.4f} deg, error {:+.1f}\"\n",
                     rad_to_deg(*r.heading_rad), rad_to_arcsec(*r.sigma_rad), rad_to_deg(r.truth_rad),
                     rad_to_arcsec(*r.error_rad));
  else
    t += fmt::format("no heading: fault {} (code {})\n", r.fault, r.fault_code);
  t += fmt::format(
      "the dial rested at {:.1f} deg at power-on{}\n", rad_to_deg(r.initial_dial_rad),
      r.fault == "index_missing" ? "; the home found no index mark" : "; the firmware homed it to the index mark");
  t += fmt::format("calibration {} ({}: index offset {:.4f} deg, FOG scale factor {:+.1f} ppm), reported as '{}'\n",
                   s.calibration.id, s.calibration_source, rad_to_deg(s.calibration.index_offset_rad),
                   s.calibration.scale_factor_ppm, r.calibration_reported);
  if (r.result && !r.result->positions.empty()) t += positions_text(r.result->positions);
  if (r.fidelity == Fidelity::kRtl)
    t += fmt::format("{:.2f} M FPGA clocks per wall second, {:.2f} M per CPU second\n", r.cycles_per_s * 1e-6,
                     r.cycles_per_cpu_s * 1e-6);
  if (r.model_twin && r.model_twin->heading_rad && r.model_twin->difference_rad)
    t += fmt::format("model-fidelity twin (same timing): heading {:.4f} deg, {:+.1f}\" from this run\n",
                     rad_to_deg(*r.model_twin->heading_rad), rad_to_arcsec(*r.model_twin->difference_rad));
  else if (r.model_twin)
    t += fmt::format("model-fidelity twin (same timing): {} (fault code {})\n", r.model_twin->state,
                     r.model_twin->fault_code);
  t += r.verdict + "\n";
  return t;
}

}  // namespace nf::app
