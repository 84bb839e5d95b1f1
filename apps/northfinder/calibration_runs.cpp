#include "apps/northfinder/calibration_runs.hpp"

#include <cmath>

#include <fmt/format.h>

#include "apps/northfinder/simulated_run.hpp"
#include "dsp/math/units.hpp"

namespace nf::app {

CalibrationInput calibration_runs_from_scenario(const ScenarioFile& scenario, const std::vector<double>& headings_deg,
                                                const ProgressLine& progress) {
  if (headings_deg.size() < 2) throw InputError("", 0, "--headings-deg", "expected at least 2 reference headings");
  for (double h : headings_deg)
    if (!std::isfinite(h)) throw InputError("", 0, "--headings-deg", "expected finite angles in degrees");
  CalibrationInput in;
  for (std::size_t i = 0; i < headings_deg.size(); ++i) {
    ScenarioFile s = scenario;
    s.flags.heading_deg = headings_deg[i];
    s.flags.seed = scenario.flags.seed + i;          // each run its own noise, turn-on bias and resting angle
    s.calibration = dsp::InstallationCalibration{};  // raw: the estimate needs no prior
    s.calibration_source = "none";
    const std::string source = fmt::format("heading {:g} (seed {})", headings_deg[i], s.flags.seed);
    if (progress) progress(fmt::format("calibration run {} of {}: {}", i + 1, headings_deg.size(), source));
    const FirmwareRun r = run_model_fidelity(s);
    if (!r.result || !r.heading_rad)
      throw RunFailure(fmt::format("the calibration run at {} gave no heading: {}", source, r.verdict));
    dsp::CalibrationRun run;
    run.reference_heading_rad = r.truth_rad;
    run.latitude_rad = dsp::deg_to_rad(s.flags.latitude_deg);
    run.positions = r.result->positions;
    in.runs.push_back(run);
    in.heading_error_rad.push_back(r.error_rad);
    in.sources.push_back(source);
  }
  return in;
}

CalibrationInput calibration_runs_from_summaries(const std::vector<std::string>& paths) {
  if (paths.size() < 2) throw InputError("", 0, "--summaries", "expected at least 2 summary files");
  CalibrationInput in;
  for (const std::string& path : paths) {
    const JsonFile f = JsonFile::load(path);
    const PositionSummary s = read_position_summary(f);
    if (!s.reference_heading_rad)
      f.fail("/reference_heading_deg",
             "a calibration run needs the reference heading (a turntable or theodolite value)");
    if (!s.latitude_rad) f.fail("/latitude_deg", "a calibration run needs the site latitude");
    dsp::CalibrationRun run;
    run.reference_heading_rad = *s.reference_heading_rad;
    run.latitude_rad = *s.latitude_rad;
    run.positions = s.positions;
    run.applied = s.calibration.value_or(dsp::InstallationCalibration{});
    in.runs.push_back(run);
    in.heading_error_rad.push_back(std::nullopt);
    in.sources.push_back(path);
  }
  return in;
}

}  // namespace nf::app
