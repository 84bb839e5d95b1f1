#pragma once
// A simulated north-finding scenario at model fidelity: the site, the base, the sensors, the plan.
// `northfinder simulate` and `montecarlo` build one from their flags; tests and bench build them
// directly.

#include <array>
#include <cstdint>
#include <string>

#include "dsp/math/units.hpp"
#include "dsp/northfinding/dwell.hpp"
#include "dsp/northfinding/plan.hpp"
#include "sim/gyro_model.hpp"
#include "sim/instrument.hpp"

namespace nf::app {

struct Scenario {
  dsp::PlanOptions plan;
  double heading_rad = 0.0;
  double pitch_rad = dsp::deg_to_rad(4.0);  // the paper's section 4.3 set-up
  double roll_rad = dsp::deg_to_rad(-3.0);
  double latitude_rad = dsp::deg_to_rad(39.1);
  bool estimate_latitude = false;  // solve for latitude instead of using the known one
  bool estimate_drift = false;     // solve for a linear bias drift too
  double dwell_s = 60.0;           // per position (paper section 2.2)
  double rate_hz = 1000.0;         // gyro output rate (DESIGN.md FOG frame rate)
  sim::GyroSpec gyro;
  double gyro_on_s = sim::kDefaultGyroOnS;       // the gyro's warm-up elapsed at the start
  std::array<bool, 3> axes{false, true, false};  // the single-FOG design: g_y only
  int compass_readings = 8;                      // one second of the 8 Hz compass, averaged
  sim::InclinometerSpec inclinometer = default_inclinometer();
  sim::CompassSpec compass;
  sim::TurntableSpec turntable;
  sim::BaseSpec disturbance;  // only its sway/jitter fields are used
  dsp::DwellOptions dwell_options;
  std::uint64_t seed = 1;

  static sim::InclinometerSpec default_inclinometer() {
    sim::InclinometerSpec s;
    s.noise_rad = dsp::deg_to_rad(0.001);
    return s;
  }
};

// Refuses a scenario the instrument cannot run, naming the command-line flag
// (e.g. "--pitch-deg"): throws InputError.
void validate(const Scenario& scenario);

sim::InstrumentConfig instrument_config(const Scenario& scenario);

// The mode names of the command line: "2pos", "4pos", "npos".
const char* mode_name(dsp::Mode mode);

}  // namespace nf::app
