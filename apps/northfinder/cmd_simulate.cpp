// northfinder simulate: one simulated north-finding run (the README's main job). By default the
// real firmware runs the workflow against the simulated FPGA and plant (model fidelity, or the
// Verilated FPGA with --fidelity rtl); --no-firmware runs the app's own orchestration of the same
// dsp math on the simulated instrument (what montecarlo uses).

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <unistd.h>

#include "apps/northfinder/calibration_file.hpp"
#include "apps/northfinder/commands.hpp"
#include "apps/northfinder/csv_log.hpp"
#include "apps/northfinder/firmware_sim.hpp"
#include "apps/northfinder/rtl_fidelity.hpp"
#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/report.hpp"
#include "apps/northfinder/scenario_flags.hpp"
#include "apps/northfinder/simulated_run.hpp"
#include "apps/northfinder/summary_file.hpp"

namespace nf::app {
namespace {

struct SimulateFlags {
  ScenarioFlags scenario;
  std::string scenario_file;
  std::string fidelity = "model";
  bool no_firmware = false;
  bool rtl_timing = false;
  bool quiet = false;
  std::string trace_path;
  bool json = false;
  std::string log_path;
  std::string summary_path;
  std::string calibration;
  std::string host_log_path;
  std::optional<double> rtl_dwell_s;
};

std::ofstream open_output(const std::string& path, const char* flag) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, flag, "cannot write the file");
  return out;
}

void run_firmware(const SimulateFlags& f, CLI::App& cmd) {
  if (!f.log_path.empty()) throw InputError("", 0, "--log", "the sample log comes from --no-firmware runs");
  ScenarioFile s;
  if (!f.scenario_file.empty()) {
    // The file says everything; a scenario flag beside it would be silently overridden.
    for (const CLI::Option* o : cmd.get_options())
      if (o->count() > 0 && o->get_group() == kScenarioGroup)
        throw InputError("", 0, o->get_name(), "give the scenario either as flags or as --scenario FILE, not both");
    s = load_scenario_file(f.scenario_file);
  } else {
    s.name = "command line";
    s.flags = f.scenario;
    (void)build_scenario(s.flags);  // the flags' own checks
    s.calibration = resolve_calibration(s.calibration_source);
  }
  if (!f.calibration.empty()) {  // beside a scenario file too: it says which calibration the unit loads
    try {
      s.calibration = resolve_calibration(f.calibration);
    } catch (const InputError& e) {
      throw InputError(e.file(), e.line(), e.field().empty() ? "--calibration" : e.field(), e.what());
    }
    s.calibration_source = f.calibration;
  }
  if (f.rtl_dwell_s) {  // beside a scenario too: the one way to a long rtl run from the command line
    if (!(*f.rtl_dwell_s > 0.0 && *f.rtl_dwell_s <= 60.0))
      throw InputError("", 0, "--rtl-dwell-s", "expected 0 < dwell <= 60 s");
    s.rtl_dwell_s = f.rtl_dwell_s;
  }
  const bool show_progress = !f.quiet && isatty(STDERR_FILENO);
  const ProgressLine progress = [&](const std::string& line) {
    if (show_progress) std::cerr << line << "\n";
  };
  FirmwareRun r;
  if (f.fidelity == "rtl") {
    if (f.rtl_timing)
      throw InputError("", 0, "--rtl-timing", "is model fidelity's preview (rtl fidelity has that timing)");
    RtlOptions o;
    o.trace_path = f.trace_path;
    r = run_rtl_fidelity(s, o, progress);
  } else {
    if (!f.trace_path.empty()) throw InputError("", 0, "--trace", "a waveform needs --fidelity rtl");
    r = run_model_fidelity(s, progress, f.rtl_timing ? Fidelity::kRtl : Fidelity::kModel);
  }
  if (!f.summary_path.empty()) {
    if (!r.result) throw InputError("", 0, "--summary", "the run gave no positions to summarise");
    PositionSummary summary;
    summary.latitude_rad = dsp::deg_to_rad(s.flags.latitude_deg);
    summary.coarse_heading_rad = r.result->coarse_heading_rad.value_or(0.0);
    summary.positions = r.result->positions;
    summary.reference_heading_rad = r.truth_rad;  // what a turntable would say: the calibration's input
    summary.calibration = s.calibration;
    open_output(f.summary_path, "--summary") << position_summary_to_json(summary).dump(2) << "\n";
  }
  if (!f.host_log_path.empty()) {
    // Every line the host received, as it came on the line (CR LF): a log for real clients
    // (gpsfake, Signal K's parser: tests/interop).
    std::ofstream out = open_output(f.host_log_path, "--host-log");
    for (const std::string& line : r.sentences) out << line << "\r\n";
  }
  if (f.json)
    std::cout << firmware_run_json(s, r).dump(2) << "\n";
  else
    std::cout << firmware_run_text(s, r);
  if (!r.as_expected) throw ScenarioMismatch(r.verdict);
}

void run(const SimulateFlags& f) {
  if (!f.host_log_path.empty())
    throw InputError("", 0, "--host-log", "the host's lines come from runs of the firmware");
  if (f.fidelity == "rtl" || !f.scenario_file.empty() || f.rtl_timing || !f.calibration.empty())
    throw InputError("", 0,
                     f.fidelity == "rtl"      ? "--fidelity"
                     : f.rtl_timing           ? "--rtl-timing"
                     : !f.calibration.empty() ? "--calibration"
                                              : "--scenario",
                     "needs the firmware (drop --no-firmware)");
  const Scenario s = build_scenario(f.scenario);
  const RunResult r = simulate_run(s, RunOptions{!f.log_path.empty(), true});
  if (!f.log_path.empty()) {
    std::ofstream out = open_output(f.log_path, "--log");
    write_csv_log(out, r.log);
  }
  if (!f.summary_path.empty()) {
    PositionSummary summary;
    summary.latitude_rad = s.latitude_rad;
    summary.coarse_heading_rad = r.coarse_heading_rad;
    summary.positions = r.positions;
    open_output(f.summary_path, "--summary") << position_summary_to_json(summary).dump(2) << "\n";
  }
  if (f.json)
    std::cout << run_json(s, r).dump(2) << "\n";
  else
    std::cout << run_text(s, r);
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto flags = std::make_shared<SimulateFlags>();
  CLI::App* cmd = app.add_subcommand("simulate", "run the north-finding workflow on simulated sensors");
  add_scenario_flags(*cmd, flags->scenario);
  cmd->add_option("--scenario", flags->scenario_file,
                  "the whole run as a JSON file (site, base, sensors, workflow, faults, expected end; sim/scenarios/)");
  cmd->add_option("--fidelity", flags->fidelity,
                  "model (transaction-level FPGA, the default) or rtl (the Verilated FPGA top in the SystemC "
                  "virtual platform; short dwells)")
      ->check(CLI::IsMember({"model", "rtl"}))
      ->capture_default_str();
  cmd->add_flag("--no-firmware", flags->no_firmware,
                "the app's own workflow on the simulated instrument instead of the firmware (kinematic turns; "
                "what montecarlo runs; gives --log)");
  cmd->add_flag("--rtl-timing", flags->rtl_timing,
                "model fidelity with the rtl fidelity's short-run timing: an rtl run's twin, in a fraction of a "
                "second (its timeline, where to put a fault's rtl_at_s)");
  cmd->add_option("--calibration", flags->calibration,
                  "the installation calibration the firmware loads: factory (the default unit's, the default), "
                  "none, or CAL.json (northfinder calibrate); beside --scenario it replaces the file's");
  cmd->add_option("--rtl-dwell-s", flags->rtl_dwell_s,
                  "the dwell per position at rtl fidelity and --rtl-timing (default: the scenario's rtl_dwell_s, "
                  "else 0.5 s; a second of instrument time costs about 70 s of CPU at rtl fidelity)");
  cmd->add_option("--trace", flags->trace_path, "rtl fidelity: write an FST waveform of the FPGA top (GTKWave)");
  cmd->add_flag("--quiet", flags->quiet, "no progress lines on stderr");
  cmd->add_flag("--json", flags->json, "print one JSON object");
  cmd->add_option("--log", flags->log_path, "write the sample-level log (CSV, the `solve` input format)");
  cmd->add_option("--summary", flags->summary_path, "write the position summaries (JSON, the `solve` input format)");
  cmd->add_option("--host-log", flags->host_log_path,
                  "write every line the host received on the output port, CR LF ended (an NMEA log for gpsfake)");
  cmd->callback([flags, cmd] {
    if (flags->no_firmware)
      run(*flags);
    else
      run_firmware(*flags, *cmd);
  });
}

}  // namespace nf::app
