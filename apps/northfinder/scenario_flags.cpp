#include "apps/northfinder/scenario_flags.hpp"

#include "apps/northfinder/gyro_spec_file.hpp"
#include "apps/northfinder/input_error.hpp"
#include "dsp/math/units.hpp"

namespace nf::app {

void add_scenario_flags(CLI::App& app, ScenarioFlags& f) {
  const std::string group_before = app.option_defaults()->get_group();
  app.option_defaults()->group(kScenarioGroup);
  app.add_option("--mode", f.mode, "2pos (paper section 2.3), 4pos (2.4) or npos")
      ->check(CLI::IsMember({"2pos", "4pos", "npos"}))
      ->capture_default_str();
  app.add_option("--positions", f.positions, "number of positions for npos (default 8)");
  app.add_option("--first-position", f.first_position,
                 "2pos first-position rule: paper (45 deg turn within +-10 deg of 0/180) or optimal (axis east-west)")
      ->check(CLI::IsMember({"paper", "optimal"}))
      ->capture_default_str();
  app.add_flag("--drift-cancelling", f.drift_cancelling, "visit the positions forward then backward (0-180-180-0)");
  app.add_option("--heading-deg", f.heading_deg, "true heading of the base")->capture_default_str();
  app.add_option("--pitch-deg", f.pitch_deg, "base pitch")->capture_default_str();
  app.add_option("--roll-deg", f.roll_deg, "base roll")->capture_default_str();
  app.add_option("--initial-dial-deg", f.initial_dial_deg,
                 "where the dial rests at power-on (default: an angle drawn from the seed; the firmware homes)");
  app.add_option("--latitude-deg", f.latitude_deg, "site latitude (known to the solver unless --estimate-latitude)")
      ->capture_default_str();
  app.add_flag("--estimate-latitude", f.estimate_latitude, "solve for the latitude too (needs 3+ positions)");
  app.add_flag("--estimate-drift", f.estimate_drift,
               "solve for a bias drift linear in time too (needs a mean more; with --drift-cancelling)");
  app.add_option("--dwell-s", f.dwell_s, "dwell at each position, s")->capture_default_str();
  app.add_option("--settle-s", f.settle_s, "discarded after each turn, s")->capture_default_str();
  app.add_option("--rate-hz", f.rate_hz, "gyro output rate")->capture_default_str();
  app.add_option("--gyro", f.gyro, "gyro model: f120h-m, tactical or FILE.json")->capture_default_str();
  app.add_option("--gyro-on-s", f.gyro_on_s, "how long the gyro has been on at the start (its warm-up; 0: cold start)")
      ->capture_default_str();
  app.add_flag("--white-noise", f.white_noise, "keep only the gyro's white noise (ARW)");
  app.add_option("--axes", f.axes, "gyro axes present: y, xy, xyz, ...")->capture_default_str();
  app.add_option("--sway-deg", f.sway_deg, "base sway amplitude (disturbance)")->capture_default_str();
  app.add_option("--sway-hz", f.sway_hz, "base sway frequency")->capture_default_str();
  app.add_option("--inclinometer-noise-deg", f.inclinometer_noise_deg, "1-sigma per reading")->capture_default_str();
  app.add_option("--inclinometer-bias-deg", f.inclinometer_bias_deg, "bias on pitch and roll")->capture_default_str();
  app.add_option("--compass-noise-deg", f.compass_noise_deg, "1-sigma per compass reading")->capture_default_str();
  app.add_option("--seed", f.seed, "random seed (runs are deterministic for a seed)")->capture_default_str();
  app.add_option("--heading-talker", f.heading_talker,
                 "talker of the heading sentence ($XXHDT): HE (a north-seeking gyro; Signal K reads it), HC, GP, "
                 "IN or GN for gpsd, which drops HE")
      ->capture_default_str();
  app.option_defaults()->group(group_before);
}

Scenario build_scenario(const ScenarioFlags& f) {
  Scenario s;
  if (f.mode == "2pos") {
    s.plan.mode = dsp::Mode::TwoPosition;
    s.plan.positions = 2;
  } else if (f.mode == "4pos") {
    s.plan.mode = dsp::Mode::FourPosition;
    s.plan.positions = 4;
  } else {
    s.plan.mode = dsp::Mode::NPosition;
    s.plan.positions = f.positions > 0 ? f.positions : 8;
  }
  if (f.positions > 0 && f.mode != "npos")
    throw InputError("", 0, "--positions", "only --mode npos takes a number of positions");
  s.plan.first_position =
      f.first_position == "optimal" ? dsp::FirstPositionRule::Optimal : dsp::FirstPositionRule::Paper;
  s.plan.drift_cancelling = f.drift_cancelling;
  s.heading_rad = dsp::wrap_two_pi(dsp::deg_to_rad(f.heading_deg));
  if (!std::isfinite(f.heading_deg)) throw InputError("", 0, "--heading-deg", "expected a finite angle");
  if (!std::isnan(f.initial_dial_deg) && !std::isfinite(f.initial_dial_deg))
    throw InputError("", 0, "--initial-dial-deg", "expected a finite angle");
  s.pitch_rad = dsp::deg_to_rad(f.pitch_deg);
  s.roll_rad = dsp::deg_to_rad(f.roll_deg);
  s.latitude_rad = dsp::deg_to_rad(f.latitude_deg);
  s.estimate_latitude = f.estimate_latitude;
  s.estimate_drift = f.estimate_drift;
  s.dwell_s = f.dwell_s;
  s.dwell_options.settle_s = f.settle_s;
  if (!(f.settle_s >= 0.0)) throw InputError("", 0, "--settle-s", "expected a time >= 0 s");
  s.rate_hz = f.rate_hz;
  s.gyro = resolve_gyro(f.gyro);
  if (f.white_noise) s.gyro = white_noise_only(s.gyro);
  if (!(f.gyro_on_s >= 0.0 && std::isfinite(f.gyro_on_s)))
    throw InputError("", 0, "--gyro-on-s", "expected a time >= 0 s");
  s.gyro_on_s = f.gyro_on_s;
  s.axes = {false, false, false};
  for (char c : f.axes) {
    if (c != 'x' && c != 'y' && c != 'z')
      throw InputError("", 0, "--axes", "'" + f.axes + "': expected letters from x, y, z (e.g. y or xy)");
    s.axes[static_cast<std::size_t>(c - 'x')] = true;
  }
  if (!(f.sway_deg >= 0.0 && f.sway_deg <= 1.0)) throw InputError("", 0, "--sway-deg", "expected 0..1 deg");
  if (!(f.sway_hz > 0.0 && f.sway_hz <= 50.0)) throw InputError("", 0, "--sway-hz", "expected 0..50 Hz");
  s.disturbance.sway_amplitude_rad = dsp::deg_to_rad(f.sway_deg);
  s.disturbance.sway_frequency_hz = f.sway_hz;
  if (!(f.inclinometer_noise_deg >= 0.0)) throw InputError("", 0, "--inclinometer-noise-deg", "expected a value >= 0");
  s.inclinometer.noise_rad = dsp::deg_to_rad(f.inclinometer_noise_deg);
  s.inclinometer.bias_pitch_rad = s.inclinometer.bias_roll_rad = dsp::deg_to_rad(f.inclinometer_bias_deg);
  if (!(f.compass_noise_deg >= 0.0)) throw InputError("", 0, "--compass-noise-deg", "expected a value >= 0");
  s.compass.noise_rad = dsp::deg_to_rad(f.compass_noise_deg);
  s.seed = f.seed;
  if (!dsp::protocol::is_heading_talker(f.heading_talker))
    throw InputError("", 0, "--heading-talker",
                     "'" + f.heading_talker + "': expected two upper-case letters, not P... (HE, HC, GP, IN, GN)");
  validate(s);
  return s;
}

}  // namespace nf::app
