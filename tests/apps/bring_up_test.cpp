// What the bench will not hand the firmware (issue 10), through the real firmware on the model
// fidelity's plant: the dial rests anywhere, and the unit's mounting is not perfect.
//   - the same scenario from 8 resting angles over the circle gives headings that agree within
//     3 sigma of each pair's difference (the home makes the dial's frame the index mark's);
//   - without a calibration a level four-position run is off by the unit's offset (the index mark
//     plus the FOG's in-plane axis); with the factory calibration it is not.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "apps/northfinder/calibration_file.hpp"
#include "apps/northfinder/firmware_sim.hpp"
#include "apps/northfinder/scenario_file.hpp"
#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

ScenarioFile shipped(const std::string& name) { return load_scenario_file(std::string(NF_SCENARIO_DIR) + "/" + name); }

void expect_independent_of_the_resting_angle(ScenarioFile s, Fidelity timing) {
  std::vector<FirmwareRun> runs;
  for (int k = 0; k < 8; ++k) {
    s.flags.initial_dial_deg = 45.0 * k + 10.0;
    runs.push_back(run_model_fidelity(s, {}, timing));
    const FirmwareRun& r = runs.back();
    ASSERT_TRUE(r.heading_rad && r.sigma_rad) << s.flags.initial_dial_deg << ": " << r.verdict;
    EXPECT_TRUE(r.as_expected) << s.flags.initial_dial_deg << ": " << r.verdict;
  }
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = i + 1; j < runs.size(); ++j) {
      const double d = dsp::wrap_pi(*runs[i].heading_rad - *runs[j].heading_rad);
      const double sd = std::hypot(*runs[i].sigma_rad, *runs[j].sigma_rad);
      EXPECT_LT(std::abs(d), 3.0 * sd) << "resting at " << 45 * i + 10 << " and " << 45 * j + 10
                                       << " deg: " << dsp::rad_to_arcsec(d) << "\" apart";
    }
}

TEST(BringUp, HeadingsDoNotDependOnWhereTheDialRested) {
  expect_independent_of_the_resting_angle(shipped("paper_table2_heading45_1min.json"), Fidelity::kModel);
}

TEST(BringUp, HeadingsDoNotDependOnWhereTheDialRestedWithTheRtlTiming) {
  expect_independent_of_the_resting_angle(shipped("paper_table2_heading45_1min.json"), Fidelity::kRtl);
}

TEST(BringUp, WithoutACalibrationALevelRunIsOffByTheUnitsOffset) {
  ScenarioFile s = shipped("four_position_level.json");
  const double offset = s.mounting.index_offset_rad + s.mounting.fog.in_plane_rad;
  s.calibration = resolve_calibration("none");
  FirmwareRun r = run_model_fidelity(s);
  ASSERT_TRUE(r.error_rad && r.sigma_rad) << r.verdict;
  EXPECT_FALSE(r.as_expected);  // 41.7 deg off: far beyond 3 sigma
  EXPECT_NEAR(*r.error_rad, -offset, 3.0 * *r.sigma_rad) << dsp::rad_to_deg(*r.error_rad) << " deg";
  s.calibration = resolve_calibration("factory");
  r = run_model_fidelity(s);
  ASSERT_TRUE(r.error_rad && r.sigma_rad) << r.verdict;
  EXPECT_TRUE(r.as_expected) << r.verdict;
  EXPECT_LT(std::abs(*r.error_rad), 3.0 * *r.sigma_rad);
  EXPECT_EQ(r.calibration_reported, "factory");
}

}  // namespace
}  // namespace nf::app
