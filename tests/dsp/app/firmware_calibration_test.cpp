// The installation calibration in the firmware (docs/calibration.md): loaded at start-up and
// reported in every $PNSKPRG; the index offset moves the dial's frame and the scale factor the
// FOG's rates; $PNSKCAL replaces it between runs and is refused during one.

#include <gtest/gtest.h>

#include <cmath>

#include "dsp/math/units.hpp"
#include "tests/dsp/app/firmware_rig.hpp"

namespace nf::dsp::app {
namespace {

using namespace nf::dsp::app::test_rig;

TEST(FirmwareCalibration, ItsNameIsInEveryProgressSentence) {
  Rig r;
  ASSERT_TRUE(r.run_until_state(State::kReady, 10.0));
  r.drain_tx();
  const auto prg = r.sent("PNSKPRG");
  ASSERT_FALSE(prg.empty());
  for (const auto& f : prg) {
    ASSERT_EQ(f.size(), 5u);
    EXPECT_EQ(f[4], "FAKE");
  }
}

TEST(FirmwareCalibration, PnskcalMovesTheDialFrameBetweenRuns) {
  Rig r;
  ASSERT_TRUE(r.run_until_state(State::kReady, 10.0));
  const double before = r.fw.loop()->status().angle_rad;
  const double offset = r.fw.calibration().index_offset_rad;
  r.fake.host_line_at(r.fake.time_s() + 0.1, cmd("PNSKCAL,unit-7,123.5,250"));
  r.run([] { return false; }, r.fake.time_s() + 1.0);
  EXPECT_EQ(r.fw.calibration().id, "unit-7");
  EXPECT_NEAR(r.fw.calibration().index_offset_rad, deg_to_rad(123.5), 1e-12);
  EXPECT_DOUBLE_EQ(r.fw.calibration().scale_factor_ppm, 250.0);
  // The dial has not moved; its angle in the firmware's frame has, by the change of the offset.
  r.fake.host_line_at(r.fake.time_s() + 0.1, cmd("PNSKCMD,SEEK,2POS,5"));
  ASSERT_TRUE(r.run([&] { return r.fw.state() == State::kTurning; }, r.fake.time_s() + 5.0));
  r.run([&] { return r.fw.loop()->status().updates > 2; }, r.fake.time_s() + 1.0);
  EXPECT_NEAR(r.fw.loop()->status().angle_rad - before, deg_to_rad(123.5) - offset, deg_to_rad(1.0));
  r.drain_tx();
  EXPECT_EQ(r.sent("PNSKPRG").back()[4], "unit-7");
}

TEST(FirmwareCalibration, PnskcalDuringASeekIsRefusedAndChangesNothing) {
  Rig r;
  r.fake.host_line_at(0.2, cmd("PNSKCMD,SEEK,2POS,5"));
  ASSERT_TRUE(r.run_until_state(State::kDwell, 20.0));
  r.fake.host_line_at(r.fake.time_s() + 0.1, cmd("PNSKCAL,other,10,0"));
  ASSERT_TRUE(r.run_until_finished(40.0));
  r.drain_tx();
  const auto nak = r.sent("PNSKNAK");
  ASSERT_EQ(nak.size(), 1u);
  EXPECT_EQ(nak[0][0], "PNSKCAL");
  EXPECT_EQ(r.fw.calibration().id, "FAKE");
  expect_heading_found(r);
}

// The FOG's scale factor 5000 ppm off: a two-position heading (axis 40 deg from east-west) moves by
// about 5000e-6 rad cot(...) (~1000"), about ten of its sigmas; the calibration takes it out.
TEST(FirmwareCalibration, TheScaleFactorIsTakenOutOfTheRates) {
  FakeScenario sc;
  sc.gyro_scale_factor_ppm = 5000.0;
  FirmwareConfig uncalibrated = test_config();
  Rig off(sc, uncalibrated);
  off.fake.host_line_at(0.2, cmd("PNSKCMD,SEEK,2POS,5"));
  ASSERT_TRUE(off.run_until_finished(40.0));
  ASSERT_EQ(off.fw.state(), State::kDone);
  const double err_off = wrap_pi(off.fw.result()->heading_rad - sc.heading_rad);
  EXPECT_GT(std::abs(err_off), 5.0 * off.fw.result()->sigma_rad) << rad_to_arcsec(err_off) << "\"";

  FirmwareConfig calibrated = test_config();
  calibrated.calibration.scale_factor_ppm = 5000.0;
  Rig on(sc, calibrated);
  on.fake.host_line_at(0.2, cmd("PNSKCMD,SEEK,2POS,5"));
  ASSERT_TRUE(on.run_until_finished(40.0));
  on.drain_tx();
  expect_heading_found(on);
}

}  // namespace
}  // namespace nf::dsp::app
