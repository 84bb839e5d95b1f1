#pragma once
// The scenario flags shared by `simulate` and `montecarlo`.

#include <cstdint>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

#include "apps/northfinder/scenario.hpp"
#include "dsp/protocol/output_sentence.hpp"

namespace nf::app {

// The option group the scenario flags are in (help output; simulate refuses them beside --scenario).
inline constexpr const char* kScenarioGroup = "Scenario";

struct ScenarioFlags {
  std::string mode = "2pos";
  int positions = 0;  // npos: how many; 0 = 8
  std::string first_position = "paper";
  bool drift_cancelling = false;
  double heading_deg = 0.0;
  double pitch_deg = 4.0;
  double roll_deg = -3.0;
  // Where the dial rests at power-on; NaN: drawn from the seed (sim::initial_dial_from_seed).
  double initial_dial_deg = std::numeric_limits<double>::quiet_NaN();
  double latitude_deg = 39.1;
  bool estimate_latitude = false;
  bool estimate_drift = false;
  double dwell_s = 60.0;
  double settle_s = 2.0;
  double rate_hz = 1000.0;
  std::string gyro = "f120h-m";
  double gyro_on_s = sim::kDefaultGyroOnS;  // how long the gyro has been on when the run starts (0: cold)
  bool white_noise = false;
  std::string axes = "y";
  double sway_deg = 0.0;
  double sway_hz = 0.5;
  double inclinometer_noise_deg = 0.001;
  double inclinometer_bias_deg = 0.0;
  double compass_noise_deg = 0.5;
  std::uint64_t seed = 1;
  // Talker of the firmware's heading sentence ($HEHDT); the simulated host asks for another with
  // $PNSKCMD,TALKER (runs of the firmware only).
  std::string heading_talker = std::string(dsp::protocol::kDefaultHeadingTalker);
};

void add_scenario_flags(CLI::App& app, ScenarioFlags& flags);

// Builds and validates the scenario; throws InputError naming the flag.
Scenario build_scenario(const ScenarioFlags& flags);

}  // namespace nf::app
