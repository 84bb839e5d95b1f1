#include "apps/northfinder/firmware_sim.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "apps/northfinder/gyro_spec_file.hpp"
#include "dsp/app/firmware.hpp"
#include "dsp/math/units.hpp"
#include "dsp/protocol/host_command.hpp"
#include "dsp/protocol/nmea.hpp"
#include "dsp/hal/fpga.hpp"
#include "sim/model_run.hpp"

namespace nf::app {
namespace {

constexpr double kVerdictSigmas = 3.0;

std::string fault_name(int code) {
  if (code < 0 || code > dsp::app::code(dsp::app::kLastFaultCode)) return "unknown";
  return dsp::app::to_string(static_cast<dsp::app::FaultCode>(code));
}

int positions(const ScenarioFile& s) {
  if (s.flags.mode == "2pos") return 2;
  if (s.flags.mode == "4pos") return 4;
  return s.flags.positions > 0 ? s.flags.positions : 8;
}

}  // namespace

// The scenario's gyro as the plant has it (and as the firmware's data sheet describes it).
sim::GyroSpec gyro_of(const ScenarioFlags& f) {
  const sim::GyroSpec g = resolve_gyro(f.gyro);
  return f.white_noise ? white_noise_only(g) : g;
}

double dwell_s(const ScenarioFile& s, Fidelity fidelity) {
  return fidelity == Fidelity::kRtl ? s.rtl_dwell_s.value_or(kDefaultRtlDwellS) : s.flags.dwell_s;
}

sim::PlantConfig plant_config(const ScenarioFile& s, Fidelity timing) {
  const ScenarioFlags& f = s.flags;
  if (f.axes != "y")
    throw InputError(s.name, 0, "sensors.axes", "the firmware runs the single-FOG design: expected \"y\"");
  if (f.estimate_latitude)
    throw InputError(s.name, 0, "workflow.estimate_latitude",
                     "the firmware takes the latitude from the GPS or the host (use --no-firmware to estimate it)");
  if (f.drift_cancelling)
    throw InputError(s.name, 0, "workflow.drift_cancelling", "the firmware has no drift-cancelling order yet");
  if (f.estimate_drift)
    throw InputError(s.name, 0, "workflow.estimate_drift", "the firmware estimates no drift yet (use --no-firmware)");
  sim::PlantConfig c;
  c.latitude_rad = dsp::deg_to_rad(f.latitude_deg);
  c.longitude_rad = dsp::deg_to_rad(s.longitude_deg);
  c.base.heading_rad = dsp::wrap_two_pi(dsp::deg_to_rad(f.heading_deg));
  c.base.pitch_rad = dsp::deg_to_rad(f.pitch_deg);
  c.base.roll_rad = dsp::deg_to_rad(f.roll_deg);
  c.base.sway_amplitude_rad = dsp::deg_to_rad(f.sway_deg);
  c.base.sway_frequency_hz = f.sway_hz;
  c.gyro = gyro_of(f);
  c.gyro_on_s = f.gyro_on_s;
  sim::apply_mounting(s.mounting, c);  // the unit's index offset, FOG axis and scale factor
  c.initial_dial_rad = std::isnan(f.initial_dial_deg) ? sim::initial_dial_from_seed(f.seed)
                                                      : dsp::wrap_two_pi(dsp::deg_to_rad(f.initial_dial_deg));
  c.inclinometer = Scenario::default_inclinometer();
  c.inclinometer.noise_rad = dsp::deg_to_rad(f.inclinometer_noise_deg);
  c.inclinometer.bias_pitch_rad = c.inclinometer.bias_roll_rad = dsp::deg_to_rad(f.inclinometer_bias_deg);
  c.compass.noise_rad = dsp::deg_to_rad(f.compass_noise_deg);
  c.fog_rate_hz = f.rate_hz;
  c.seed = f.seed;
  c.faults.gps_never_fixes = !s.position_from_gps;  // no GPS fitted: the host gives the position
  const std::optional<sim::GpsReceiverSpec> receiver = sim::gps_receiver_preset(s.gps_receiver);
  if (!receiver) throw InputError(s.name, 0, "sensors.gps_receiver", "unknown receiver '" + s.gps_receiver + "'");
  c.gps_receiver = *receiver;
  if (timing == Fidelity::kRtl) c.gps_first_fix_s = 0.0;
  for (FaultInjection fi : s.faults) {
    if (timing == Fidelity::kRtl && fi.rtl_at_s) fi.at_s = *fi.rtl_at_s;
    switch (fi.kind) {
      case FaultKind::kGyroFramesStop: c.faults.gyro_frames_stop_s = fi.at_s; break;
      case FaultKind::kGyroStatusBad: c.faults.gyro_status_bad_s = fi.at_s; break;
      case FaultKind::kGyroFramesDropped:
        c.faults.fog_drop_probability = fi.probability;
        c.faults.fog_drop_from_s = fi.at_s;
        break;
      case FaultKind::kInclinometerSilent: c.faults.inclinometer_silent_s = fi.at_s; break;
      case FaultKind::kEncoderOpen:
        c.faults.encoder_open_s = fi.at_s;
        c.faults.encoder_break = fi.both_wires ? sim::EncoderBreak::kBothOpen : sim::EncoderBreak::kSinOpen;
        break;
      case FaultKind::kDialJammed: c.faults.dial_jammed_s = fi.at_s; break;
      case FaultKind::kDialDrag:
        c.faults.dial_drag_s = fi.at_s;
        c.faults.dial_drag_nm_per_radps = fi.drag_nm_per_radps;
        break;
      case FaultKind::kGpsNoFix: c.faults.gps_never_fixes = true; break;
      case FaultKind::kIndexMissing: c.faults.encoder_no_index = true; break;
      case FaultKind::kEncoderGlitch:
        c.faults.encoder_glitch_s = fi.at_s;
        c.faults.encoder_glitch_periods = fi.periods;
        break;
      case FaultKind::kBaseBump: {
        sim::BaseBump b;
        b.t_s = fi.at_s;
        b.pitch_rad = dsp::deg_to_rad(fi.pitch_deg);
        b.roll_rad = dsp::deg_to_rad(fi.roll_deg);
        c.faults.bump = b;
        break;
      }
    }
  }
  return c;
}

dsp::app::FirmwareConfig firmware_config(const ScenarioFile& s, Fidelity timing) {
  dsp::app::FirmwareConfig c;
  c.dwell_s = dwell_s(s, timing);
  c.limits.settle_s = s.flags.settle_s;
  c.calibration = s.calibration;
  if (timing == Fidelity::kRtl) {
    c.limits.settle_s = std::min(s.flags.settle_s, 0.1);
    c.limits.coarse_s = 0.4;
    c.loop.limits.max_rate_radps = dsp::deg_to_rad(480.0);
    c.loop.limits.accel_radps2 = dsp::deg_to_rad(2880.0);
    // The home in half a second on average: the search at 480 deg/s (the interpolator tracks 879),
    // braked hard (the motor gives 5000 deg/s^2), the approach at 10 deg/s (186 counts per sample).
    c.homing.search_rate_radps = dsp::deg_to_rad(480.0);
    c.homing.accel_radps2 = dsp::deg_to_rad(2880.0);
    c.homing.approach_rate_radps = dsp::deg_to_rad(10.0);
    c.homing.backoff_rad = dsp::deg_to_rad(0.3);
  }
  c.limits.gyro_rate_hz = s.flags.rate_hz;
  // The unit's FOG data sheet, as the firmware would load it with the calibration.
  c.gyro_drift = drift_noise_of(gyro_of(s.flags));
  c.first_position =
      s.flags.first_position == "optimal" ? dsp::FirstPositionRule::Optimal : dsp::FirstPositionRule::Paper;
  return c;
}

sim::HostSessionConfig host_config(const ScenarioFile& s, Fidelity fidelity) {
  sim::HostSessionConfig h;
  // The dwell goes in the command; one shorter than the protocol's minimum (rtl fidelity's short
  // runs) is the firmware's configured default instead (firmware_config()).
  const double d = dwell_s(s, fidelity);
  const std::string dwell = d >= dsp::protocol::kMinDwellS ? fmt::format(",{:g}", d) : "";
  if (s.flags.mode == "2pos")
    h.seek_command = "SEEK,2POS" + dwell;
  else if (s.flags.mode == "4pos")
    h.seek_command = "SEEK,4POS" + dwell;
  else
    h.seek_command = fmt::format("SEEK,NPOS,{}{}", positions(s), dwell);
  const bool gps_dead = [&] {
    for (const FaultInjection& fi : s.faults)
      if (fi.kind == FaultKind::kGpsNoFix) return true;
    return false;
  }();
  // Without a GPS the host gives the position; a scenario whose GPS fails gets none (the fault).
  h.send_position = !s.position_from_gps && !gps_dead;
  h.latitude_deg = s.flags.latitude_deg;
  h.longitude_deg = s.longitude_deg;
  // The host asks for its talker when the firmware's default is not it (gpsd reads no HE).
  h.heading_talker = s.flags.heading_talker;
  h.send_talker = h.heading_talker != dsp::app::FirmwareConfig{}.heading_talker;
  return h;
}

double time_limit_s(const ScenarioFile& s, Fidelity fidelity) {
  // Power-on, the home (1.2 turns of search at most) and BIT, the position wait, the coarse step,
  // and per position a turn (at most the firmware's turn timeout), the settling and the dwell; then
  // a margin.
  const dsp::app::FirmwareConfig fw = firmware_config(s, fidelity);
  const double home_s = fw.homing.max_search_rad / fw.homing.search_rate_radps + 5.0;
  return 30.0 + home_s + positions(s) * (fw.limits.turn_timeout_s + fw.limits.settle_s + dwell_s(s, fidelity)) * 1.5;
}

// The calibration's name in the last $PNSKPRG (the firmware's own word for what it applied).
std::string reported_calibration(const std::vector<std::string>& sentences) {
  for (auto it = sentences.rbegin(); it != sentences.rend(); ++it) {
    const auto p = dsp::protocol::split_nmea(*it);
    if (p && p->address == "PNSKPRG" && p->fields.size() >= 5) return std::string(p->fields[4]);
  }
  return "";
}

namespace {

void judge_heading_report(const ScenarioFile& s, FirmwareRun& r) {
  if (r.heading_rad) r.error_rad = dsp::wrap_pi(*r.heading_rad - r.truth_rad);
  if (!r.answered) {
    r.as_expected = false;
    r.verdict = fmt::format("no answer to the seek within {:.0f} s of instrument time", r.sim_s);
    return;
  }
  if (!s.expect_fault.empty()) {
    r.as_expected = r.state == "FAULT" && r.fault == s.expect_fault && !r.heading_rad;
    r.verdict = r.as_expected ? "ended in fault " + r.fault + " as the scenario expects"
                              : fmt::format("ended in {} (fault {}) but the scenario expects fault {}", r.state,
                                            r.fault, s.expect_fault);
    return;
  }
  const std::string want = s.expect_state.empty() ? "DONE" : s.expect_state;
  std::string upper;
  for (char c : want) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  r.as_expected = r.state == upper && (upper != "DONE" || (r.heading_rad && r.sigma_rad));
  r.verdict = r.as_expected
                  ? "ended in " + r.state + " as the scenario expects"
                  : fmt::format("ended in {} (fault {}) but the scenario expects {}", r.state, r.fault, upper);
  // A heading must also be right within its own uncertainty: 3 sigma (a correct run misses this
  // in 0.27 % of seeds; the shipped scenarios' seeds are fixed).
  if (r.as_expected && r.error_rad && r.sigma_rad && std::abs(*r.error_rad) > kVerdictSigmas * *r.sigma_rad) {
    r.as_expected = false;
    r.verdict = fmt::format("ended in DONE but {:.1f} sigma from the truth (more than {:g})",
                            std::abs(*r.error_rad) / *r.sigma_rad, kVerdictSigmas);
  } else if (r.as_expected && r.error_rad && r.sigma_rad) {
    r.verdict += fmt::format(", {:.2f} sigma from the truth", std::abs(*r.error_rad) / *r.sigma_rad);
  }
  if (r.as_expected && r.calibration_reported != s.calibration.id) {
    r.as_expected = false;
    r.verdict += fmt::format("; but the firmware reported calibration '{}', not the '{}' it was given",
                             r.calibration_reported, s.calibration.id);
  }
}

// What is wrong with the heading sentence the host got after the answer's $PNSKHDG, if anything:
// it must come from the scenario's talker and carry the same heading to the sentences' 4
// decimals, or no heading when $PNSKHDG has none (FAULT).
std::string hdt_problem(const ScenarioFile& s, const FirmwareRun& r) {
  const std::string want = "$" + s.flags.heading_talker + "HDT";
  if (!r.hdt) return "no " + want + " reached the host after the $PNSKHDG";
  const sim::HostHdt& d = *r.hdt;
  if (d.talker != s.flags.heading_talker) return "the heading sentence came as $" + d.talker + "HDT, not " + want;
  const auto ten_thousandths = [](double deg) { return std::llround(deg * 1e4); };
  std::optional<double> hdg_deg;
  if (r.heading_rad) hdg_deg = dsp::rad_to_deg(*r.heading_rad);
  if (hdg_deg && !d.heading_deg) return fmt::format("{} has no heading but $PNSKHDG has {:.4f}", want, *hdg_deg);
  if (!hdg_deg && d.heading_deg)
    return fmt::format("{} has heading {:.4f} but $PNSKHDG has none", want, *d.heading_deg);
  if (hdg_deg && ten_thousandths(*d.heading_deg) != ten_thousandths(*hdg_deg))
    return fmt::format("{} heading {:.4f} differs from $PNSKHDG's {:.4f}", want, *d.heading_deg, *hdg_deg);
  return {};
}

}  // namespace

void judge(const ScenarioFile& s, FirmwareRun& r) {
  r.fault = fault_name(r.fault_code);
  r.calibration_reported = reported_calibration(r.sentences);
  judge_heading_report(s, r);
  if (!r.answered) return;
  const std::string problem = hdt_problem(s, r);
  r.hdt_agrees = problem.empty();
  if (!r.hdt_agrees) {
    r.as_expected = false;
    r.verdict += "; but " + problem;
  } else {
    r.verdict += "; $" + s.flags.heading_talker + "HDT agrees";
  }
}

sim::RunSetup run_setup(const ScenarioFile& s, Fidelity timing) {
  sim::RunSetup setup;
  setup.plant = plant_config(s, timing);
  setup.host = host_config(s, timing);
  setup.max_time_s = time_limit_s(s, timing);
  return setup;
}

FirmwareRun run_model_fidelity(const ScenarioFile& s, const ProgressLine& progress, Fidelity timing) {
  sim::RunSetup setup = run_setup(s, timing);
  std::string shown_state;
  double shown_at = -1e9;
  if (progress) {  // each state change, and every 10 s of instrument time
    setup.on_host_line = [&](double now, const std::string& line) {
      const auto p = dsp::protocol::split_nmea(line);
      const std::string state = p && p->address == "PNSKPRG" && !p->fields.empty() ? std::string(p->fields[0]) : "";
      if ((!state.empty() && state != shown_state) || now - shown_at >= 10.0) {
        progress(fmt::format("{:7.1f} s  {}", now, line));
        if (!state.empty()) shown_state = state;
        shown_at = now;
      }
    };
  }
  FirmwareRun r;
  r.fidelity = Fidelity::kModel;
  const sim::ModelRun m = sim::run_on_model<dsp::app::Firmware>(
      setup, firmware_config(s, timing), [&](const dsp::app::Firmware& fw, sim::FpgaModel&, sim::Plant&) {
        if (const dsp::app::Result* res = fw.result()) r.result = *res;
      });
  r.sim_s = m.run.sim_s;
  r.wall_s = m.run.wall_s;
  r.cycles_per_s = m.run.wall_s > 0 ? m.run.sim_s * dsp::hal::kFpgaClockHz / m.run.wall_s : 0.0;
  r.answered = m.finished;
  r.sentences = m.host_lines;
  r.truth_rad = m.truth_heading_rad;
  r.initial_dial_rad = setup.plant.initial_dial_rad;
  if (const auto& h = m.last_heading) {
    r.state = h->state;
    r.fault_code = h->fault_code;
    if (h->heading_deg && h->sigma_deg) {
      r.heading_rad = dsp::deg_to_rad(*h->heading_deg);
      r.sigma_rad = dsp::deg_to_rad(*h->sigma_deg);
    }
  }
  r.hdt = m.hdt;
  judge(s, r);
  return r;
}

}  // namespace nf::app
