#pragma once
// The installation calibration's runs (docs/calibration.md): a scenario run by the firmware at each
// reference heading (the scenario's base heading replaced by each, no calibration loaded, a seed of
// its own per heading), or recorded position summaries that carry their reference heading.

#include <functional>
#include <string>
#include <vector>

#include "apps/northfinder/firmware_sim.hpp"
#include "apps/northfinder/scenario_file.hpp"
#include "apps/northfinder/summary_file.hpp"
#include "dsp/northfinding/installation_calibration.hpp"

namespace nf::app {

struct CalibrationInput {
  std::vector<dsp::CalibrationRun> runs;
  // Per run: the heading the firmware (or the summary's positions) gave against the reference,
  // with the calibration the run applied (absent when the run gave none).
  std::vector<std::optional<double>> heading_error_rad;
  std::vector<std::string> sources;  // "heading 90 (seed 8)", or the summary file
};

// Throws InputError for a heading list the run cannot use, RunFailure when a run ends without a
// heading (which heading, and the firmware's verdict).
CalibrationInput calibration_runs_from_scenario(const ScenarioFile& scenario, const std::vector<double>& headings_deg,
                                                const ProgressLine& progress = {});

// Throws InputError (file, line, field) for a summary without reference_heading_deg or latitude_deg.
CalibrationInput calibration_runs_from_summaries(const std::vector<std::string>& paths);

}  // namespace nf::app
