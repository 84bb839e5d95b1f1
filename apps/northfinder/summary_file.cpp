#include "apps/northfinder/summary_file.hpp"

#include <cmath>

#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

using dsp::axis_index;
using dsp::axis_name;
using dsp::kAllGyroAxes;

std::string ptr(std::size_t i, const std::string& key) { return "/positions/" + std::to_string(i) + "/" + key; }

void check_angle_range(const JsonFile& f, const std::string& pointer, double deg, double limit) {
  if (std::abs(deg) > limit)
    f.fail(pointer, "expected an angle within +-" + std::to_string(static_cast<int>(limit)) + " deg");
}

}  // namespace

PositionSummary read_position_summary(const JsonFile& f) {
  f.only_keys("", {"latitude_deg", "coarse_heading_deg", "positions", "reference_heading_deg", "calibration"});
  PositionSummary s;
  if (auto ref = f.optional_number("/reference_heading_deg")) s.reference_heading_rad = dsp::deg_to_rad(*ref);
  if (f.has("/calibration")) {
    f.only_keys("/calibration", {"calibration", "index_offset_deg", "scale_factor_ppm"});
    dsp::InstallationCalibration c;
    c.id = f.string("/calibration/calibration");
    if (!dsp::valid_calibration_id(c.id)) f.fail("/calibration/calibration", "expected a calibration name");
    const double offset = f.number("/calibration/index_offset_deg");
    if (!dsp::valid_index_offset_deg(offset)) f.fail("/calibration/index_offset_deg", "expected 0 <= offset < 360 deg");
    c.index_offset_rad = dsp::deg_to_rad(offset);
    c.scale_factor_ppm = f.number("/calibration/scale_factor_ppm");
    if (!dsp::valid_scale_factor_ppm(c.scale_factor_ppm))
      f.fail("/calibration/scale_factor_ppm", "expected -5000..5000 ppm");
    s.calibration = c;
  }
  if (auto lat = f.optional_number("/latitude_deg")) {
    check_angle_range(f, "/latitude_deg", *lat, 90.0);
    s.latitude_rad = dsp::deg_to_rad(*lat);
  }
  if (auto coarse = f.optional_number("/coarse_heading_deg")) s.coarse_heading_rad = dsp::deg_to_rad(*coarse);

  const nlohmann::json& positions = f.array("/positions");
  if (positions.empty()) f.fail("/positions", "expected at least one position");
  for (std::size_t i = 0; i < positions.size(); ++i) {
    f.only_keys("/positions/" + std::to_string(i),
                {"dial_deg", "pitch_deg", "roll_deg", "duration_s", "mid_time_s", "rate_dph", "sigma_dph"});
    dsp::PositionMeasurement m;
    m.dial_rad = dsp::deg_to_rad(f.number(ptr(i, "dial_deg")));
    const double pitch = f.number(ptr(i, "pitch_deg"));
    const double roll = f.number(ptr(i, "roll_deg"));
    check_angle_range(f, ptr(i, "pitch_deg"), pitch, 90.0);
    check_angle_range(f, ptr(i, "roll_deg"), roll, 90.0);
    m.pitch_rad = dsp::deg_to_rad(pitch);
    m.roll_rad = dsp::deg_to_rad(roll);
    m.duration_s = f.number(ptr(i, "duration_s"));
    if (!(m.duration_s > 0.0)) f.fail(ptr(i, "duration_s"), "expected a duration > 0 s");
    m.mid_time_s = f.optional_number(ptr(i, "mid_time_s")).value_or(0.0);

    f.only_keys(ptr(i, "rate_dph"), {"x", "y", "z"});
    if (f.object(ptr(i, "rate_dph")).empty()) f.fail(ptr(i, "rate_dph"), "expected at least one of x, y, z");
    for (dsp::GyroAxis a : kAllGyroAxes) {
      const std::string key = std::string(1, axis_name(a));
      if (auto r = f.optional_number(ptr(i, "rate_dph/" + key))) m.rate_radps[axis_index(a)] = dsp::dph_to_radps(*r);
    }
    if (f.has(ptr(i, "sigma_dph"))) {
      f.only_keys(ptr(i, "sigma_dph"), {"x", "y", "z"});
      for (dsp::GyroAxis a : kAllGyroAxes) {
        const std::string key = std::string(1, axis_name(a));
        auto sigma = f.optional_number(ptr(i, "sigma_dph/" + key));
        if (!sigma) continue;
        if (!m.has(a)) f.fail(ptr(i, "sigma_dph/" + key), "a sigma for an axis with no rate_dph." + key);
        if (!(*sigma > 0.0)) f.fail(ptr(i, "sigma_dph/" + key), "expected a sigma > 0 deg/h");
        m.sigma_radps[axis_index(a)] = dsp::dph_to_radps(*sigma);
      }
    }
    s.positions.push_back(m);
  }
  return s;
}

nlohmann::json position_summary_to_json(const PositionSummary& s) {
  nlohmann::json j;
  if (s.latitude_rad) j["latitude_deg"] = dsp::rad_to_deg(*s.latitude_rad);
  if (s.coarse_heading_rad) j["coarse_heading_deg"] = dsp::rad_to_deg(*s.coarse_heading_rad);
  if (s.reference_heading_rad) j["reference_heading_deg"] = dsp::rad_to_deg(*s.reference_heading_rad);
  if (s.calibration)
    j["calibration"] = {{"calibration", s.calibration->id},
                        {"index_offset_deg", dsp::rad_to_deg(s.calibration->index_offset_rad)},
                        {"scale_factor_ppm", s.calibration->scale_factor_ppm}};
  j["positions"] = nlohmann::json::array();
  for (const dsp::PositionMeasurement& m : s.positions) {
    nlohmann::json p;
    p["dial_deg"] = dsp::rad_to_deg(m.dial_rad);
    p["pitch_deg"] = dsp::rad_to_deg(m.pitch_rad);
    p["roll_deg"] = dsp::rad_to_deg(m.roll_rad);
    p["duration_s"] = m.duration_s;
    p["mid_time_s"] = m.mid_time_s;
    nlohmann::json rate = nlohmann::json::object(), sigma = nlohmann::json::object();
    for (dsp::GyroAxis a : kAllGyroAxes) {
      const std::string key(1, axis_name(a));
      if (m.rate_radps[axis_index(a)]) rate[key] = dsp::radps_to_dph(*m.rate_radps[axis_index(a)]);
      if (m.sigma_radps[axis_index(a)]) sigma[key] = dsp::radps_to_dph(*m.sigma_radps[axis_index(a)]);
    }
    p["rate_dph"] = rate;
    if (!sigma.empty()) p["sigma_dph"] = sigma;
    j["positions"].push_back(p);
  }
  return j;
}

}  // namespace nf::app
