#pragma once
// `--gyro FILE.json`: a gyro specification in data-sheet units, optionally starting from a preset:
//   {"base": "f120h-m", "arw_dprh": 0.001, "bias_instability_dph": 0.004}
// Fields: base, name, arw_dprh, bias_instability_dph, rrw_dphprh, bias_dph, bias_repeatability_dph,
// scale_factor_ppm, quantization_dph, temp_coeff_dph_per_c, warmup_dph, warmup_tau_s (the bias
// settling after switch-on, warmup_dph * exp(-t / warmup_tau_s)). Unspecified fields are 0 (or the
// base's).

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/northfinder/json_file.hpp"
#include "dsp/northfinding/drift_noise.hpp"
#include "sim/gyro_model.hpp"

namespace nf::app {

sim::GyroSpec read_gyro_spec(const JsonFile& file);

// A preset name or a file name: the preset when one has that name, else the file.
sim::GyroSpec resolve_gyro(const std::string& preset_or_file);

// Only the white noise (ARW) of a spec: the model the Cramer-Rao comparison assumes.
sim::GyroSpec white_noise_only(const sim::GyroSpec& spec);

nlohmann::json gyro_spec_to_json(const sim::GyroSpec& spec);

// The spec's Allan figures beyond white noise, as the solver counts them in its 1-sigma
// (dsp/northfinding/drift_noise.hpp); nullopt for a white-noise gyro.
std::optional<dsp::DriftNoise> drift_noise_of(const sim::GyroSpec& spec);

}  // namespace nf::app
