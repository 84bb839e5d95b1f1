// northfinder simulate: one simulated north-finding run (the README's main job).

#include <fstream>
#include <iostream>
#include <memory>

#include "apps/northfinder/commands.hpp"
#include "apps/northfinder/csv_log.hpp"
#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/report.hpp"
#include "apps/northfinder/scenario_flags.hpp"
#include "apps/northfinder/simulated_run.hpp"
#include "apps/northfinder/summary_file.hpp"

namespace nf::app {
namespace {

struct SimulateFlags {
  ScenarioFlags scenario;
  bool json = false;
  std::string log_path;
  std::string summary_path;
};

std::ofstream open_output(const std::string& path, const char* flag) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, flag, "cannot write the file");
  return out;
}

void run(const SimulateFlags& f) {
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
  cmd->add_flag("--json", flags->json, "print one JSON object");
  cmd->add_option("--log", flags->log_path, "write the sample-level log (CSV, the `solve` input format)");
  cmd->add_option("--summary", flags->summary_path, "write the position summaries (JSON, the `solve` input format)");
  cmd->callback([flags] { run(*flags); });
}

}  // namespace nf::app
