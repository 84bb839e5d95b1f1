// northfinder calibrate: the installation calibration of a unit (docs/calibration.md) from runs at
// known headings: the firmware run on a scenario at each reference heading, or recorded position
// summaries with their reference_heading_deg. Writes the calibration file that `simulate
// --calibration` (or $PNSKCAL on the board) loads.

#include <fstream>
#include <iostream>
#include <memory>
#include <regex>

#include <unistd.h>

#include <fmt/format.h>

#include "apps/northfinder/calibration_file.hpp"
#include "apps/northfinder/calibration_runs.hpp"
#include "apps/northfinder/commands.hpp"
#include "apps/northfinder/input_error.hpp"
#include "apps/northfinder/simulated_run.hpp"
#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

struct CalibrateFlags {
  std::string scenario;
  std::vector<double> headings_deg{0, 90, 180, 270};
  std::vector<std::string> summaries;
  std::string output;
  std::string id = "calibrated";
  bool json = false;
  bool quiet = false;
};

// An estimator refusal ("runs[1].positions[2]") named the way of its input.
[[noreturn]] void fail_on_input(const CalibrateFlags& f, const CalibrationInput& in, const dsp::Error& e) {
  static const std::regex run_field(R"(runs\[(\d+)\](?:\.positions\[(\d+)\])?(.*))");
  std::smatch m;
  if (std::regex_match(e.field, m, run_field)) {
    const std::size_t i = std::stoul(m[1].str());
    if (!f.summaries.empty() && i < f.summaries.size()) {
      const JsonFile file = JsonFile::load(f.summaries[i]);
      file.fail(m[2].matched ? "/positions/" + m[2].str() : "", e.message);
    }
    if (i < in.sources.size()) throw RunFailure("calibration run at " + in.sources[i] + ": " + e.message);
  }
  throw InputError("", 0, e.field, e.message);
}

void run(const CalibrateFlags& f) {
  if (f.scenario.empty() == f.summaries.empty())
    throw InputError("", 0, "--scenario",
                     "give either --scenario FILE.json (with --headings-deg) or --summaries FILES");
  if (!dsp::valid_calibration_id(f.id))
    throw InputError("", 0, "--id", "'" + f.id + "': expected 1 to 16 letters, digits, '.', '_' or '-'");
  if (f.output.empty() && !f.json) throw InputError("", 0, "--output", "expected a file to write (or --json)");
  const bool show_progress = !f.quiet && isatty(STDERR_FILENO);
  const ProgressLine progress = [&](const std::string& line) {
    if (show_progress) std::cerr << line << "\n";
  };
  const CalibrationInput in =
      f.scenario.empty() ? calibration_runs_from_summaries(f.summaries)
                         : calibration_runs_from_scenario(load_scenario_file(f.scenario), f.headings_deg, progress);
  const dsp::Expected<dsp::CalibrationEstimate> e = dsp::estimate_installation_calibration(in.runs);
  if (!e) fail_on_input(f, in, e.error());
  dsp::InstallationCalibration cal = e->calibration;
  cal.id = f.id;

  nlohmann::json j = calibration_json(cal, &*e);
  nlohmann::json refs = nlohmann::json::array();
  for (const dsp::CalibrationRun& r : in.runs) refs.push_back(dsp::rad_to_deg(r.reference_heading_rad));
  j["estimated_from"]["reference_headings_deg"] = refs;
  j["estimated_from"]["source"] =
      f.scenario.empty()
          ? fmt::format("calibrate --summaries ({} files)", f.summaries.size())
          : fmt::format("calibrate --scenario {} (firmware at model fidelity, no calibration)", f.scenario);
  if (!f.output.empty()) {
    std::ofstream out(f.output);
    if (!out) throw InputError(f.output, 0, "--output", "cannot write the file");
    out << j.dump(2) << "\n";
  }
  if (f.json) {
    nlohmann::json runs = nlohmann::json::array();
    for (std::size_t i = 0; i < in.runs.size(); ++i)
      runs.push_back({{"source", in.sources[i]},
                      {"reference_heading_deg", dsp::rad_to_deg(in.runs[i].reference_heading_rad)},
                      {"bias_dph", dsp::radps_to_dph(e->bias_radps[i])},
                      {"uncalibrated_error_arcsec", in.heading_error_rad[i]
                                                        ? nlohmann::json(dsp::rad_to_arcsec(*in.heading_error_rad[i]))
                                                        : nlohmann::json()}});
    j["runs"] = runs;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::cout << fmt::format("installation calibration '{}' from {} runs, {} positions{}\n", cal.id, e->runs,
                           e->positions, f.output.empty() ? "" : " -> " + f.output);
  std::cout << fmt::format(
      "  index offset {:.5f} deg +- {:.1f}\"  (index mark to reference, FOG in-plane axis included)\n",
      dsp::rad_to_deg(cal.index_offset_rad), dsp::rad_to_arcsec(e->sigma_index_offset_rad));
  std::cout << fmt::format("  FOG scale factor {:+.1f} ppm +- {:.1f} ppm (correlation {:+.2f})\n", cal.scale_factor_ppm,
                           e->sigma_scale_factor_ppm, e->correlation);
  std::cout << fmt::format("  residuals {:.5f} deg/h RMS, chi2 {:.1f} for {} degrees of freedom (sigmas x {:.2f})\n",
                           dsp::radps_to_dph(e->residual_rms_radps), e->chi2, e->dof, e->sigma_scale);
  for (std::size_t i = 0; i < in.runs.size(); ++i) {
    std::cout << fmt::format("  run {}: reference {:.4f} deg, bias {:+.4f} deg/h", in.sources[i],
                             dsp::rad_to_deg(in.runs[i].reference_heading_rad), dsp::radps_to_dph(e->bias_radps[i]));
    if (in.heading_error_rad[i])
      std::cout << fmt::format(", heading without calibration off by {:+.1f}\"",
                               dsp::rad_to_arcsec(*in.heading_error_rad[i]));
    std::cout << "\n";
  }
}

}  // namespace

void add_calibrate_command(CLI::App& app) {
  auto flags = std::make_shared<CalibrateFlags>();
  CLI::App* cmd =
      app.add_subcommand("calibrate", "estimate a unit's installation calibration from runs at known headings");
  cmd->add_option("--scenario", flags->scenario,
                  "run the firmware on this scenario at each reference heading (no calibration loaded)");
  cmd->add_option("--headings-deg", flags->headings_deg, "the reference headings, comma separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--summaries", flags->summaries,
                  "recorded position summaries (simulate --summary) with their reference_heading_deg");
  cmd->add_option("--output", flags->output, "the calibration file to write (CAL.json)");
  cmd->add_option("--id", flags->id, "the calibration's name, reported by the firmware in $PNSKPRG")
      ->capture_default_str();
  cmd->add_flag("--json", flags->json, "print the calibration and its runs as one JSON object");
  cmd->add_flag("--quiet", flags->quiet, "no progress lines on stderr");
  cmd->callback([flags] { run(*flags); });
}

}  // namespace nf::app
