// run_rtl_fidelity(): the scenario in the SystemC virtual platform (testbench/vp, docs/vp.md) with
// the firmware's short-run timing (firmware_config(..., kRtl)).

#include "apps/northfinder/rtl_fidelity.hpp"

#include <cmath>

#include <fmt/format.h>

#include "dsp/math/units.hpp"
#include "testbench/vp/platform.hpp"

namespace nf::app {
namespace {

// The twin's run (a fraction of a second) and the comparison: a difference beyond kTwinSigmas, or
// another end, makes the run not as expected, whatever the truth says.
void compare_with_model_twin(const ScenarioFile& s, FirmwareRun& r) {
  const FirmwareRun m = run_model_fidelity(s, {}, Fidelity::kRtl);
  ModelTwin t;
  t.state = m.state;
  t.fault_code = m.fault_code;
  t.heading_rad = m.heading_rad;
  t.sigma_rad = m.sigma_rad;
  if (r.heading_rad && m.heading_rad) t.difference_rad = dsp::wrap_pi(*r.heading_rad - *m.heading_rad);
  r.model_twin = t;
  if (t.state != r.state || t.fault_code != r.fault_code) {
    r.as_expected = false;
    r.verdict += fmt::format("; but its model-fidelity twin ended in {} (fault {})", t.state, m.fault);
  } else if (t.difference_rad && r.sigma_rad && std::abs(*t.difference_rad) > kTwinSigmas * *r.sigma_rad) {
    r.as_expected = false;
    r.verdict += fmt::format("; but its model-fidelity twin's heading differs by {:.2f} sigma (more than {:g})",
                             std::abs(*t.difference_rad) / *r.sigma_rad, kTwinSigmas);
  } else if (t.difference_rad) {
    r.verdict += fmt::format("; its model-fidelity twin's heading {:+.1f}\" away", dsp::rad_to_arcsec(*t.difference_rad));
  } else {
    r.verdict += "; its model-fidelity twin ended alike";
  }
}

}  // namespace

FirmwareRun run_rtl_fidelity(const ScenarioFile& s, const RtlOptions& o, const ProgressLine& progress) {
  // The model fidelity's plant, host and firmware settings with the rtl fidelity's short-run timing.
  vp::RtlScenario sc;
  sc.plant = plant_config(s, Fidelity::kRtl);
  sc.host = host_config(s, Fidelity::kRtl);
  sc.firmware = firmware_config(s, Fidelity::kRtl);
  sc.max_time_s = time_limit_s(s, Fidelity::kRtl);
  sc.fst_path = o.trace_path;
  if (progress) {
    progress("rtl fidelity: about a microsecond of CPU per FPGA clock; a short run takes minutes");
    sc.on_host_line = [&progress](double t_s, const std::string& line) {
      progress(fmt::format("{:7.3f} s  {}", t_s, line));
    };
  }

  const vp::RtlResult v = vp::run_rtl_scenario(sc);
  FirmwareRun r;
  r.fidelity = Fidelity::kRtl;
  r.answered = v.finished;
  r.state = v.state;
  r.fault_code = v.fault_code < 0 ? 0 : v.fault_code;
  if (v.heading_deg && v.sigma_deg) {
    r.heading_rad = dsp::deg_to_rad(*v.heading_deg);
    r.sigma_rad = dsp::deg_to_rad(*v.sigma_deg);
  }
  r.truth_rad = dsp::deg_to_rad(v.truth_deg);
  r.initial_dial_rad = sc.plant.initial_dial_rad;
  r.sim_s = v.sim_time_s;
  r.wall_s = v.wall_s;
  r.cycles_per_s = v.cycles_per_s;
  r.cycles_per_cpu_s = v.cycles_per_cpu_s;
  r.sentences = v.host_lines;
  r.hdt = v.hdt;
  judge(s, r);
  compare_with_model_twin(s, r);
  if (v.bus_errors != 0 || v.shoot_through_clocks != 0) {
    r.as_expected = false;
    r.verdict += "; but the platform saw " + std::to_string(v.bus_errors) + " bus errors and " +
                 std::to_string(v.shoot_through_clocks) + " shoot-through clocks";
  }
  return r;
}

}  // namespace nf::app
