#pragma once
// `--scenario FILE.json`: a whole simulated run as data, the same file for both fidelities (model and
// rtl): site, base attitude and disturbances, sensors, the workflow asked for, faults to inject and
// when, and what the run must end in. Example (sim/scenarios/ holds the shipped ones):
//   {
//     "description": "Paper table 1: heading 0, pitch 4, roll -3, 1-minute dwells",
//     "site":     {"latitude_deg": 39.1, "longitude_deg": 116.3, "position_from": "gps"},
//     "base":     {"heading_deg": 0, "pitch_deg": 4, "roll_deg": -3, "sway_deg": 0, "sway_hz": 0.5,
//                  "initial_dial_deg": 200},
//     "instrument": {"index_offset_deg": 41.7, "fog_in_plane_arcsec": 95, "fog_out_of_plane_arcsec": -140,
//                    "fog_scale_factor_ppm": 60},
//     "calibration": "factory",
//     "sensors":  {"gyro": "f120h-m", "inclinometer_noise_deg": 0.001, "compass_noise_deg": 0.5,
//                  "gps_receiver": "nmea2"},
//     "workflow": {"mode": "2pos", "dwell_s": 60, "rtl_dwell_s": 0.5},
//     "output":   {"heading_talker": "HC"},
//     "faults":   [{"kind": "gyro_frames_stop", "at_s": 30, "rtl_at_s": 1.2}],
//     "expect":   {"fault": "no_gyro_frames"},
//     "seed": 1
//   }
// Every key is optional except where noted; the defaults are the command line's. A value the
// command line would refuse is refused here with the file, line and field.

#include <optional>
#include <string>
#include <vector>

#include "apps/northfinder/json_file.hpp"
#include "apps/northfinder/scenario_flags.hpp"
#include "dsp/northfinding/installation_calibration.hpp"
#include "sim/unit_mounting.hpp"

namespace nf::app {

// What a fault injection does (sim/plant's fault model); `at_s` is instrument time from power-on;
// `rtl_at_s`, when given, the time at rtl fidelity, whose short-run timing puts the same moment of
// the workflow (a dwell, a turn) much earlier.
enum class FaultKind {
  kGyroFramesStop,      // the FOG goes silent
  kGyroStatusBad,       // the FOG reports its light source failed
  kGyroFramesDropped,   // frames lost on the line with `probability` each (the counter shows the gaps)
  kInclinometerSilent,  // the inclinometer goes silent
  kEncoderOpen,         // the encoder's sin wire opens (`wire` "sin"), or its connector comes off ("both")
  kDialJammed,          // the dial cannot turn (the motor stalls)
  kDialDrag,            // a dragging bearing adds `drag_nm_per_radps` of viscous torque: turns run out of time
  kGpsNoFix,            // the GPS never reports a fix
  kBaseBump,            // the base's attitude steps by `pitch_deg`, `roll_deg` (someone knocks the tripod)
  kIndexMissing,        // the encoder has no index mark (from power-on)
  kEncoderGlitch,       // the encoder's count slips `periods` whole signal periods the next time the dial turns
};

struct FaultInjection {
  FaultKind kind = FaultKind::kGyroFramesStop;
  double at_s = 0.0;
  std::optional<double> rtl_at_s;
  double probability = 0.0;        // kGyroFramesDropped
  double drag_nm_per_radps = 0.0;  // kDialDrag
  double pitch_deg = 0.0;          // kBaseBump
  double roll_deg = 0.0;
  int periods = -1;         // kEncoderGlitch
  bool both_wires = false;  // kEncoderOpen: "wire": "both"
};

struct ScenarioFile {
  std::string name;  // the file
  std::string description;
  ScenarioFlags flags;  // everything the command line can say
  double longitude_deg = 116.3;
  bool position_from_gps = true;       // false: the host sends $PNSKCMD,POS (no GPS fitted)
  std::string gps_receiver = "nmea2";  // sensors.gps_receiver: the GPS's sentence format (sim::gps_receiver_preset)
  std::optional<double> rtl_dwell_s;   // dwell at rtl fidelity (short: cycle-accurate time is slow)
  std::vector<FaultInjection> faults;
  // The unit (its installation errors; "instrument") and the calibration its firmware loads
  // ("calibration": "factory", the default unit's; "none"; or a file, relative to the scenario's).
  sim::UnitMounting mounting = sim::UnitMounting::default_unit();
  std::string calibration_source = "factory";
  dsp::InstallationCalibration calibration;
  // What the run must end in: a state name ("done") or a fault name ("motor_stall"); empty: not checked.
  std::string expect_state = "done";
  std::string expect_fault;
};

// Throws InputError (file, line, field) for anything the run cannot use.
ScenarioFile read_scenario_file(const JsonFile& file);
ScenarioFile load_scenario_file(const std::string& path);

const char* fault_kind_name(FaultKind kind);

}  // namespace nf::app
