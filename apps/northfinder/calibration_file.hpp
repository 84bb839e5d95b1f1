#pragma once
// The installation calibration as a file (docs/calibration.md), what `northfinder calibrate` writes
// and `simulate --calibration FILE` (or a scenario's "calibration") loads into the firmware:
//   {"calibration": "factory", "index_offset_deg": 41.72661, "scale_factor_ppm": 57.9,
//    "sigma": {"index_offset_arcsec": 3.1, "scale_factor_ppm": 14.2, "correlation": 0.02},
//    "estimated_from": {"runs": 4, "positions": 16, "dof": 10, "chi2": 11.3, "sigma_scale": 1.06,
//                       "residual_rms_dph": 0.0011, "reference_headings_deg": [0, 90, 180, 270],
//                       "source": "..."}}
// Only "calibration", "index_offset_deg" and "scale_factor_ppm" are read back; "sigma" and
// "estimated_from" say how good it is and where it came from.
//
// Where a calibration is asked for by name: "factory" is the default unit's file
// sim/calibration/factory.json (built into the program, for the README's main job and every
// scenario that says nothing), "none" none at all, anything else a file's path.

#include <string>

#include <nlohmann/json.hpp>

#include "apps/northfinder/json_file.hpp"
#include "dsp/northfinding/installation_calibration.hpp"

namespace nf::app {

inline constexpr const char* kFactoryCalibration = "factory";
inline constexpr const char* kNoCalibration = "none";

// Throws InputError naming file, line and field.
dsp::InstallationCalibration read_calibration_file(const JsonFile& file);
// "factory", "none" or a path (relative paths from `base_dir` when it is not empty).
dsp::InstallationCalibration resolve_calibration(const std::string& spec, const std::string& base_dir = "");

nlohmann::json calibration_json(const dsp::InstallationCalibration& c,
                                const dsp::CalibrationEstimate* estimate = nullptr);

}  // namespace nf::app
