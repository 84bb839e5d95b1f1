#pragma once
// The position-summary JSON format of `northfinder solve` (and what `simulate --summary` writes):
//   {"latitude_deg": 39.1, "coarse_heading_deg": 1.5,
//    "positions": [{"dial_deg": 0, "pitch_deg": 4, "roll_deg": -3, "duration_s": 60,
//                   "rate_dph": {"y": 12.28, "x": 0.45}, "sigma_dph": {"y": 0.004}}, ...]}
// latitude_deg, coarse_heading_deg, sigma_dph and mid_time_s are optional; rate_dph holds any
// subset of x, y, z. A run for the installation calibration (`northfinder calibrate --summaries`)
// also carries "reference_heading_deg" (the heading a turntable or theodolite gave) and the
// calibration the firmware applied while it ran:
//   "calibration": {"calibration": "factory", "index_offset_deg": 41.7, "scale_factor_ppm": 58}

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/northfinder/json_file.hpp"
#include "dsp/northfinding/installation_calibration.hpp"
#include "dsp/northfinding/measurement.hpp"

namespace nf::app {

struct PositionSummary {
  std::optional<double> latitude_rad;
  std::optional<double> coarse_heading_rad;
  std::vector<dsp::PositionMeasurement> positions;
  std::optional<double> reference_heading_rad;
  std::optional<dsp::InstallationCalibration> calibration;  // applied while the run was made
};

// Throws InputError naming file, line and field for anything malformed or out of range.
PositionSummary read_position_summary(const JsonFile& file);

nlohmann::json position_summary_to_json(const PositionSummary& summary);

}  // namespace nf::app
