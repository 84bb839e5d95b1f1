// run_rtl_fidelity(): the scenario in the SystemC virtual platform (vp, docs/vp.md) with
// the firmware's short-run timing (firmware_config(..., kRtl)).

#include "apps/northfinder/rtl_fidelity.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <string>

#include <fmt/format.h>

#include "dsp/hal/fpga.hpp"
#include "dsp/math/units.hpp"
#include "vp/platform.hpp"

namespace nf::app {
namespace {

// The twin's comparison: a difference beyond kTwinSigmas, or another end, makes the run not as
// expected, whatever the truth says.
void compare_with_model_twin(const FirmwareRun& m, FirmwareRun& r) {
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
    r.verdict +=
        fmt::format("; its model-fidelity twin's heading {:+.1f}\" away", dsp::rad_to_arcsec(*t.difference_rad));
  } else {
    r.verdict += "; its model-fidelity twin ended alike";
  }
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string minutes(double cpu_s) {
  if (cpu_s < 90.0) return fmt::format("{:.0f} s", cpu_s);
  return cpu_s < 600.0 ? fmt::format("{:.1f} min", cpu_s / 60.0) : fmt::format("{:.0f} min", cpu_s / 60.0);
}

}  // namespace

FirmwareRun run_rtl_fidelity(const ScenarioFile& s, const RtlOptions& o, const ProgressLine& progress) {
  // The model fidelity's plant, host and firmware settings with the rtl fidelity's short-run timing.
  vp::RtlScenario sc;
  static_cast<sim::RunSetup&>(sc) = run_setup(s, Fidelity::kRtl);
  sc.firmware = firmware_config(s, Fidelity::kRtl);
  sc.fst_path = o.trace_path;
  // The twin first (a fraction of a second): the same run at model fidelity, whose instrument time
  // is what this run will simulate (the fidelities differ only in the FPGA), so the run's length
  // and cost are known before it starts.
  const FirmwareRun twin = run_model_fidelity(s, {}, Fidelity::kRtl);
  const double expected_s = twin.sim_s;
  if (progress) {
    progress(
        fmt::format("rtl fidelity: {:.2f} s of instrument time (its model twin's), {:.2g} FPGA clocks: "
                    "about {} of CPU here at {:.2g} clocks per CPU second",
                    expected_s, expected_s * dsp::hal::kFpgaClockHz,
                    minutes(expected_s * dsp::hal::kFpgaClockHz / kRtlClocksPerCpuS), kRtlClocksPerCpuS));
    const double cpu0 = cpu_seconds();
    const auto done_part = [expected_s](double t_s) { return expected_s > 0 ? std::min(t_s / expected_s, 1.0) : 1.0; };
    sc.on_host_line = [&progress, done_part](double t_s, const std::string& line) {
      progress(fmt::format("{:7.3f} s {:3.0f} %  {}", t_s, 100.0 * done_part(t_s), line));
    };
    // Between sentences (a dwell sends one a second: minutes of CPU apart), the share done and the
    // CPU time left at the rate so far.
    sc.tick_s = std::max(expected_s / 20.0, 0.01);
    sc.on_tick = [&progress, done_part, cpu0, expected_s](double t_s) {
      const double used = cpu_seconds() - cpu0;
      const double left = t_s > 0 ? used * (expected_s - t_s) / t_s : 0.0;
      progress(fmt::format("{:7.3f} s {:3.0f} %  ({} of CPU so far, about {} left)", t_s, 100.0 * done_part(t_s),
                           minutes(used), minutes(std::max(left, 0.0))));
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
  compare_with_model_twin(twin, r);
  if (v.bus_errors != 0 || v.shoot_through_clocks != 0) {
    r.as_expected = false;
    r.verdict += "; but the platform saw " + std::to_string(v.bus_errors) + " bus errors and " +
                 std::to_string(v.shoot_through_clocks) + " shoot-through clocks";
  }
  return r;
}

}  // namespace nf::app
