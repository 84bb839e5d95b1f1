#pragma once
// A scenario run the way the instrument runs: the real firmware (nf::dsp::app::Firmware) on the
// simulated FPGA and plant, a host on the output port asking for the seek and reading the answer.
// Model fidelity: the transaction-level FPGA (sim/fpga_model). The same scenario, firmware and host
// run at rtl fidelity in the SystemC virtual platform (vp).

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/northfinder/scenario_file.hpp"
#include "dsp/app/config.hpp"
#include "dsp/app/workflow.hpp"
#include "sim/host_session.hpp"
#include "sim/plant.hpp"
#include "sim/run_setup.hpp"

namespace nf::app {

enum class Fidelity { kModel, kRtl };

// A run that did not end as its scenario expects (exit status 1, after the result is printed).
class ScenarioMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the scenario asks of each part (throws InputError for what the firmware cannot run).
// At rtl fidelity (cycle-accurate time is slow) the run has short-run timing (docs/vp.md): the
// firmware the scenario's rtl_dwell_s (kDefaultRtlDwellS without one), 0.1 s of settling, 0.4 s of compass averaging,
// turns (and the home's search) at 480 deg/s and 2880 deg/s^2, the home's approach at 10 deg/s; the plant the faults'
// rtl_at_s and a GPS fix from its first sentences.
sim::PlantConfig plant_config(const ScenarioFile& scenario, Fidelity timing = Fidelity::kModel);
dsp::app::FirmwareConfig firmware_config(const ScenarioFile& scenario, Fidelity timing = Fidelity::kModel);
sim::HostSessionConfig host_config(const ScenarioFile& scenario, Fidelity fidelity);
double dwell_s(const ScenarioFile& scenario, Fidelity fidelity);
// The plant, host and time limit of the scenario's run, for either FPGA back-end (sim/run_setup.hpp).
sim::RunSetup run_setup(const ScenarioFile& scenario, Fidelity timing);
// The dwell at rtl fidelity when the scenario names none (a run from flags): a longer one costs
// minutes of CPU per second (docs/vp.md) and is asked for (rtl_dwell_s, simulate --rtl-dwell-s).
inline constexpr double kDefaultRtlDwellS = 0.5;
// Instrument time after which a run that has not answered is stopped (a firmware hang is a failure).
double time_limit_s(const ScenarioFile& scenario, Fidelity fidelity);

// An rtl-fidelity run's twin: the same scenario, firmware and plant at model fidelity with the
// same short-run timing. The fidelities differ only in the FPGA (the model against the RTL), so the
// two must end alike: the same state and fault, headings apart by a small part of the sigma.
struct ModelTwin {
  std::string state;
  int fault_code = 0;
  std::optional<double> heading_rad, sigma_rad;
  std::optional<double> difference_rad;  // rtl heading - twin heading, wrapped to [-pi, pi)
};
inline constexpr double kTwinSigmas = 0.25;  // the largest difference that still counts as alike

struct FirmwareRun {
  Fidelity fidelity = Fidelity::kModel;
  bool answered = false;  // the host got a DONE or FAULT heading report after its seek
  std::string state;      // the report's state ("DONE", "FAULT")
  int fault_code = 0;
  std::string fault;                  // the fault's name ("none", "motor_stall", ...)
  std::optional<double> heading_rad;  // as the host received it (absent: no valid heading)
  std::optional<double> sigma_rad;
  double truth_rad = 0.0;
  double initial_dial_rad = 0.0;    // where the dial rested at power-on (the firmware homed it)
  std::optional<double> error_rad;  // heading - truth, wrapped to [-pi, pi)
  double sim_s = 0.0;               // instrument time at the end
  double wall_s = 0.0;
  double cycles_per_s = 0.0;               // simulated FPGA clocks per wall second (rtl fidelity)
  double cycles_per_cpu_s = 0.0;           // per CPU second of the process (the figure on a shared machine)
  std::vector<std::string> sentences;      // everything the host received
  std::string calibration_reported;        // the calibration's name in the last $PNSKPRG
  std::optional<sim::HostHdt> hdt;         // the heading sentence after the answer's $PNSKHDG
  bool hdt_agrees = false;                 // it has the scenario's talker and $PNSKHDG's heading
  std::optional<dsp::app::Result> result;  // the firmware's own result (positions, solution)
  std::optional<ModelTwin> model_twin;     // rtl fidelity: the run's model-fidelity twin
  // The scenario's "expect": met or not, and a sentence saying what happened against it.
  bool as_expected = false;
  std::string verdict;
};

// Progress while the run goes: each state change and once per instrument second while dwelling.
using ProgressLine = std::function<void(const std::string& line)>;

// `timing` kRtl: the FPGA model with the rtl fidelity's short-run timing and dwells, the model-side
// twin of an rtl-fidelity run (for the comparison of the two fidelities).
FirmwareRun run_model_fidelity(const ScenarioFile& scenario, const ProgressLine& progress = {},
                               Fidelity timing = Fidelity::kModel);

// Fills fault, error and the verdict of a run from what the host received: the answer's $PNSKHDG
// against the scenario's expect, and the heading sentence after it ($HEHDT, or the scenario's
// talker) against $PNSKHDG (the same heading to 4 decimals, none at FAULT): a missing or
// disagreeing one makes the run not as expected.
void judge(const ScenarioFile& scenario, FirmwareRun& run);

// The run for the command line: --json as one object, or a few readable lines.
nlohmann::json firmware_run_json(const ScenarioFile& scenario, const FirmwareRun& run);
std::string firmware_run_text(const ScenarioFile& scenario, const FirmwareRun& run);

}  // namespace nf::app
