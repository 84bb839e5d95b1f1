#include "apps/northfinder/calibration_file.hpp"

#include <cmath>

#include "dsp/math/units.hpp"

// sim/calibration/factory.json, built in (apps/northfinder/CMakeLists.txt, factory_calibration.cpp.in).
extern "C" const char nf_factory_calibration_json[];

namespace nf::app {

dsp::InstallationCalibration read_calibration_file(const JsonFile& f) {
  f.only_keys("", {"calibration", "index_offset_deg", "scale_factor_ppm", "sigma", "estimated_from"});
  dsp::InstallationCalibration c;
  c.id = f.string("/calibration");
  if (!dsp::valid_calibration_id(c.id))
    f.fail("/calibration", "'" + c.id + "': expected a name of 1 to 16 letters, digits, '.', '_' or '-'");
  const double offset = f.number("/index_offset_deg");
  if (!dsp::valid_index_offset_deg(offset)) f.fail("/index_offset_deg", "expected 0 <= offset < 360 deg");
  c.index_offset_rad = dsp::deg_to_rad(offset);
  c.scale_factor_ppm = f.number("/scale_factor_ppm");
  if (!dsp::valid_scale_factor_ppm(c.scale_factor_ppm)) f.fail("/scale_factor_ppm", "expected -5000..5000 ppm");
  if (f.has("/sigma")) {
    f.only_keys("/sigma", {"index_offset_arcsec", "scale_factor_ppm", "correlation"});
    if (auto so = f.optional_number("/sigma/index_offset_arcsec")) {
      if (!(*so >= 0.0)) f.fail("/sigma/index_offset_arcsec", "expected a sigma >= 0");
      c.sigma_index_offset_rad = dsp::arcsec_to_rad(*so);
    }
    if (auto sk = f.optional_number("/sigma/scale_factor_ppm")) {
      if (!(*sk >= 0.0)) f.fail("/sigma/scale_factor_ppm", "expected a sigma >= 0");
      c.sigma_scale_factor_ppm = *sk;
    }
  }
  if (f.has("/estimated_from")) f.object("/estimated_from");
  return c;
}

dsp::InstallationCalibration resolve_calibration(const std::string& spec, const std::string& base_dir) {
  if (spec == kNoCalibration) return dsp::InstallationCalibration{};
  if (spec == kFactoryCalibration)
    return read_calibration_file(
        JsonFile::parse("sim/calibration/factory.json (built in)", nf_factory_calibration_json));
  const bool relative = !spec.empty() && spec[0] != '/' && !base_dir.empty();
  return read_calibration_file(JsonFile::load(relative ? base_dir + "/" + spec : spec));
}

nlohmann::json calibration_json(const dsp::InstallationCalibration& c, const dsp::CalibrationEstimate* e) {
  nlohmann::json j;
  j["calibration"] = c.id;
  j["index_offset_deg"] = dsp::rad_to_deg(c.index_offset_rad);
  j["scale_factor_ppm"] = c.scale_factor_ppm;
  if (c.sigma_index_offset_rad > 0.0 || c.sigma_scale_factor_ppm > 0.0)
    j["sigma"] = {{"index_offset_arcsec", dsp::rad_to_arcsec(c.sigma_index_offset_rad)},
                  {"scale_factor_ppm", c.sigma_scale_factor_ppm}};
  if (e != nullptr) {
    j["sigma"] = {{"index_offset_arcsec", dsp::rad_to_arcsec(e->sigma_index_offset_rad)},
                  {"scale_factor_ppm", e->sigma_scale_factor_ppm},
                  {"correlation", e->correlation}};
    j["estimated_from"] = {{"runs", e->runs},
                           {"positions", e->positions},
                           {"dof", e->dof},
                           {"chi2", e->chi2},
                           {"sigma_scale", e->sigma_scale},
                           {"residual_rms_dph", dsp::radps_to_dph(e->residual_rms_radps)}};
  }
  return j;
}

}  // namespace nf::app
