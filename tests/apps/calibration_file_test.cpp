// The calibration file (apps/northfinder/calibration_file.hpp): read back what calibrate writes, the
// built-in factory file, refusals with file, line and field; the factory calibration is the
// default unit's within its sigmas (sim/unit_mounting.hpp), as `calibrate` made it.

#include "apps/northfinder/calibration_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dsp/math/units.hpp"
#include "sim/unit_mounting.hpp"

namespace nf::app {
namespace {

std::string error_of(const std::string& text) {
  try {
    (void)read_calibration_file(JsonFile::parse("c.json", text));
  } catch (const InputError& e) {
    return e.one_line();
  }
  return "accepted";
}

TEST(CalibrationFile, RoundTripsWhatCalibrateWrites) {
  dsp::InstallationCalibration c;
  c.id = "unit-7";
  c.index_offset_rad = dsp::deg_to_rad(123.456789);
  c.scale_factor_ppm = -42.5;
  dsp::CalibrationEstimate e;
  e.sigma_index_offset_rad = dsp::arcsec_to_rad(3.0);
  const dsp::InstallationCalibration back =
      read_calibration_file(JsonFile::parse("c.json", calibration_json(c, &e).dump(2)));
  EXPECT_EQ(back.id, c.id);
  EXPECT_NEAR(back.index_offset_rad, c.index_offset_rad, 1e-15);
  EXPECT_EQ(back.scale_factor_ppm, c.scale_factor_ppm);
}

TEST(CalibrationFile, RefusesWhatTheFirmwareCannotLoad) {
  EXPECT_EQ(error_of("{\"calibration\": \"x\",\n \"index_offset_deg\": 400, \"scale_factor_ppm\": 0}"),
            "c.json:2: index_offset_deg: expected 0 <= offset < 360 deg");
  EXPECT_EQ(error_of("{\"calibration\": \"has space\", \"index_offset_deg\": 1, \"scale_factor_ppm\": 0}"),
            "c.json:1: calibration: 'has space': expected a name of 1 to 16 letters, digits, '.', '_' or '-'");
  EXPECT_EQ(error_of("{\"calibration\": \"x\", \"index_offset_deg\": 1,\n \"scale_factor_ppm\": 9000}"),
            "c.json:2: scale_factor_ppm: expected -5000..5000 ppm");
  EXPECT_EQ(error_of("{\"calibration\": \"x\", \"index_offset_deg\": 1}"),
            "c.json:1: scale_factor_ppm: missing (required)");
  EXPECT_EQ(error_of("{\"calibration\": \"x\", \"index_offset_deg\": 1, \"scale_factor_ppm\": 0,\n \"offset\": 2}"),
            "c.json:2: offset: unknown field (expected one of: calibration, index_offset_deg, scale_factor_ppm, sigma, "
            "estimated_from)");
}

TEST(CalibrationFile, NamesResolve) {
  EXPECT_EQ(resolve_calibration("none").id, "NONE");
  EXPECT_EQ(resolve_calibration("none").index_offset_rad, 0.0);
  EXPECT_EQ(resolve_calibration("factory").id, "factory");
  EXPECT_THROW(resolve_calibration("/no/such/calibration.json"), InputError);
}

// The built-in factory file came from `calibrate` on the default unit (docs/calibration.md): its
// estimate lies within 4 of its own sigmas of the unit's truth.
TEST(CalibrationFile, TheFactoryCalibrationIsTheDefaultUnitsWithinItsSigmas) {
  const JsonFile f = JsonFile::load(std::string(NF_SOURCE_DIR) + "/sim/calibration/factory.json");
  const dsp::InstallationCalibration c = read_calibration_file(f);
  const sim::UnitMounting unit = sim::UnitMounting::default_unit();
  const double sigma_offset = dsp::arcsec_to_rad(f.number("/sigma/index_offset_arcsec"));
  const double sigma_ppm = f.number("/sigma/scale_factor_ppm");
  EXPECT_NEAR(dsp::wrap_pi(c.index_offset_rad - unit.index_offset_rad - unit.fog.in_plane_rad), 0.0, 4 * sigma_offset);
  EXPECT_NEAR(c.scale_factor_ppm, unit.fog_scale_factor_ppm, 4 * sigma_ppm);
}

}  // namespace
}  // namespace nf::app
