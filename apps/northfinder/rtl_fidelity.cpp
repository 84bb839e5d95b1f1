// run_rtl_fidelity(): the scenario in the SystemC virtual platform (testbench/vp, docs/vp.md) with
// the firmware's short-run timing (firmware_config(..., kRtl)).

#include "apps/northfinder/rtl_fidelity.hpp"

#include "apps/northfinder/input_error.hpp"
#include "dsp/math/units.hpp"
#include "sim/gyro_model.hpp"
#include "testbench/vp/platform.hpp"

namespace nf::app {
namespace {

// The platform's plant (testbench/vp/sim_plant) is a still base with the default sensors and no
// fault model yet: refuse what it would otherwise silently drop.
void refuse_what_the_platform_lacks(const ScenarioFile& s) {
  const ScenarioFlags d;
  auto refuse = [&](const char* field, const char* why) {
    throw InputError(s.name, 0, field, std::string(why) + " at rtl fidelity (the virtual platform's plant has none yet; "
                                                          "run it at model fidelity)");
  };
  if (!s.faults.empty()) refuse("faults", "fault injection");
  if (!s.position_from_gps) refuse("site.position_from", "a position from the host");
  if (s.flags.sway_deg != d.sway_deg) refuse("base.sway_deg", "base sway");
  if (!sim::gyro_preset(s.flags.gyro)) refuse("sensors.gyro", "a gyro file");
  if (s.flags.white_noise) refuse("sensors.white_noise", "a white-noise gyro");
  if (s.flags.inclinometer_noise_deg != d.inclinometer_noise_deg || s.flags.inclinometer_bias_deg != d.inclinometer_bias_deg)
    refuse("sensors.inclinometer_noise_deg", "another inclinometer");
  if (s.flags.compass_noise_deg != d.compass_noise_deg) refuse("sensors.compass_noise_deg", "another compass");
  if (s.flags.rate_hz != d.rate_hz) refuse("sensors.rate_hz", "another FOG rate");
}

}  // namespace

FirmwareRun run_rtl_fidelity(const ScenarioFile& s, const RtlOptions& o, const ProgressLine& progress) {
  (void)plant_config(s);  // the firmware's own refusals (axes, latitude estimation), as at model fidelity
  refuse_what_the_platform_lacks(s);
  const dsp::app::FirmwareConfig fw = firmware_config(s, Fidelity::kRtl);
  vp::RtlScenario sc;
  sc.plant.latitude_rad = dsp::deg_to_rad(s.flags.latitude_deg);
  sc.plant.longitude_rad = dsp::deg_to_rad(s.longitude_deg);
  sc.plant.heading_rad = dsp::wrap_two_pi(dsp::deg_to_rad(s.flags.heading_deg));
  sc.plant.pitch_rad = dsp::deg_to_rad(s.flags.pitch_deg);
  sc.plant.roll_rad = dsp::deg_to_rad(s.flags.roll_deg);
  sc.plant.gyro = s.flags.gyro;
  sc.plant.seed = s.flags.seed;
  sc.commands = {{0.05, "PNSKCMD," + host_config(s, Fidelity::kRtl).seek_command}};
  sc.dwell_s = fw.dwell_s;
  sc.settle_s = fw.limits.settle_s;
  sc.coarse_s = fw.limits.coarse_s;
  sc.turn_rate_dps = dsp::rad_to_deg(fw.loop.limits.max_rate_radps);
  sc.turn_accel_dps2 = dsp::rad_to_deg(fw.loop.limits.accel_radps2);
  sc.max_time_s = time_limit_s(s, Fidelity::kRtl);
  sc.fst_path = o.trace_path;
  if (progress) progress("rtl fidelity: about a microsecond of CPU per FPGA clock; a short run takes minutes");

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
