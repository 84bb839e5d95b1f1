// run_rtl_fidelity(): the scenario in the SystemC virtual platform (testbench/vp, docs/vp.md) with
// the firmware's short-run timing (firmware_config(..., kRtl)).

#include "apps/northfinder/rtl_fidelity.hpp"

#include <fmt/format.h>

#include "dsp/math/units.hpp"
#include "testbench/vp/platform.hpp"

namespace nf::app {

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
  r.sim_s = v.sim_time_s;
  r.wall_s = v.wall_s;
  r.cycles_per_s = v.cycles_per_s;
  r.cycles_per_cpu_s = v.cycles_per_cpu_s;
  r.sentences = v.host_lines;
  judge(s, r);
  if (v.bus_errors != 0 || v.shoot_through_clocks != 0) {
    r.as_expected = false;
    r.verdict += "; but the platform saw " + std::to_string(v.bus_errors) + " bus errors and " +
                 std::to_string(v.shoot_through_clocks) + " shoot-through clocks";
  }
  return r;
}

}  // namespace nf::app
