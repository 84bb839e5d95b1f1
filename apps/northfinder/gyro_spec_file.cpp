#include "apps/northfinder/gyro_spec_file.hpp"

#include <fstream>

#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

struct Field {
  const char* key;
  double sim::GyroSpec::*member;
  bool non_negative;
};

constexpr Field kFields[] = {
    {"arw_dprh", &sim::GyroSpec::arw_dprh, true},
    {"bias_instability_dph", &sim::GyroSpec::bias_instability_dph, true},
    {"rrw_dphprh", &sim::GyroSpec::rrw_dphprh, true},
    {"bias_dph", &sim::GyroSpec::bias_dph, false},
    {"bias_repeatability_dph", &sim::GyroSpec::bias_repeatability_dph, true},
    {"scale_factor_ppm", &sim::GyroSpec::scale_factor_ppm, false},
    {"quantization_dph", &sim::GyroSpec::quantization_dph, true},
    {"temp_coeff_dph_per_c", &sim::GyroSpec::temp_coeff_dph_per_c, false},
    {"warmup_dph", &sim::GyroSpec::warmup_dph, false},
    {"warmup_tau_s", &sim::GyroSpec::warmup_tau_s, true},
};

std::string preset_list() {
  std::string list;
  for (const std::string& n : sim::gyro_preset_names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

}  // namespace

sim::GyroSpec read_gyro_spec(const JsonFile& f) {
  f.only_keys("",
              {"base", "name", "arw_dprh", "bias_instability_dph", "rrw_dphprh", "bias_dph", "bias_repeatability_dph",
               "scale_factor_ppm", "quantization_dph", "temp_coeff_dph_per_c", "warmup_dph", "warmup_tau_s"});
  sim::GyroSpec spec;
  spec.name = f.name();
  if (f.has("/base")) {
    const std::string base = f.string("/base");
    auto preset = sim::gyro_preset(base);
    if (!preset) f.fail("/base", "unknown preset '" + base + "' (expected one of: " + preset_list() + ")");
    spec = *preset;
    spec.name = base + "+" + f.name();
  }
  if (f.has("/name")) spec.name = f.string("/name");
  for (const Field& field : kFields) {
    const std::string pointer = std::string("/") + field.key;
    if (auto v = f.optional_number(pointer)) {
      if (field.non_negative && *v < 0.0) f.fail(pointer, "expected a value >= 0");
      spec.*field.member = *v;
    }
  }
  if (spec.warmup_dph != 0.0 && !(spec.warmup_tau_s > 0.0))
    f.fail(f.has("/warmup_tau_s") ? "/warmup_tau_s" : "/warmup_dph",
           "a warm-up needs a time constant warmup_tau_s > 0");
  return spec;
}

sim::GyroSpec resolve_gyro(const std::string& preset_or_file) {
  if (auto preset = sim::gyro_preset(preset_or_file)) return *preset;
  if (!std::ifstream(preset_or_file))
    throw InputError("", 0, "--gyro",
                     "'" + preset_or_file + "' is neither a preset (" + preset_list() + ") nor a readable file");
  return read_gyro_spec(JsonFile::load(preset_or_file));
}

sim::GyroSpec white_noise_only(const sim::GyroSpec& spec) {
  sim::GyroSpec white;
  white.name = spec.name + " (white noise only)";
  white.arw_dprh = spec.arw_dprh;
  return white;
}

nlohmann::json gyro_spec_to_json(const sim::GyroSpec& spec) {
  nlohmann::json j;
  j["name"] = spec.name;
  for (const Field& field : kFields) j[field.key] = spec.*field.member;
  return j;
}

std::optional<dsp::DriftNoise> drift_noise_of(const sim::GyroSpec& spec) {
  if (!(spec.bias_instability_dph > 0.0 || spec.rrw_dphprh > 0.0)) return std::nullopt;
  return dsp::DriftNoise{dsp::dph_to_radps(spec.bias_instability_dph),
                         dsp::rrw_dphprh_to_radps_per_rts(spec.rrw_dphprh)};
}

}  // namespace nf::app
