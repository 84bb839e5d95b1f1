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
  const std::uint64_t updates = r.fw.loop()->status().updates;
  r.run([&] { return r.fw.loop()->status().updates > updates; }, r.fake.time_s() + 1.0);
  // The turn began where the dial rested: one update's travel (well under 0.01 deg) from it.
  EXPECT_NEAR(r.fw.loop()->status().angle_rad - before, deg_to_rad(123.5) - offset, deg_to_rad(0.01));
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

TEST(FirmwareCalibration, PnskcalAfterAHeadingDropsIt) {
  Rig r;
  r.fake.host_line_at(0.2, cmd("PNSKCMD,SEEK,2POS,5"));
  ASSERT_TRUE(r.run_until_finished(40.0));
  ASSERT_EQ(r.fw.state(), State::kDone);
  // The loop, disengaged at DONE, may still be settling from the last move: the new offset moves
  // its frame all the same (the dial's angle by the change of offset, to within its noise).
  ASSERT_TRUE(r.fw.loop().has_value());
  EXPECT_NE(r.fw.loop()->status().state, nf::dsp::LoopState::kMoving);
  const double before_rad = r.fw.loop()->status().angle_rad;
  const double offset_before_rad = r.fw.calibration().index_offset_rad;
  r.fake.host_line_at(r.fake.time_s() + 0.1, cmd("PNSKCAL,unit-8,2.0,0,3.0,20"));
  r.run([] { return false; }, r.fake.time_s() + 0.5);
  EXPECT_NEAR(r.fw.loop()->status().angle_rad - before_rad, deg_to_rad(2.0) - offset_before_rad, deg_to_rad(0.01));
  EXPECT_EQ(r.fw.state(), State::kReady);  // the heading was made with the old calibration
  EXPECT_EQ(r.fw.result(), nullptr);
  EXPECT_NEAR(r.fw.calibration().sigma_index_offset_rad, arcsec_to_rad(3.0), 1e-15);
  EXPECT_EQ(r.fw.calibration().sigma_scale_factor_ppm, 20.0);
}

// The calibration's own sigma goes into the heading's: on a level base a dial offset is a heading
// offset, so the offset's sigma adds 1:1 (on a tilted one the tilt compensation mixes in).
TEST(FirmwareCalibration, TheCalibrationsSigmaIsInTheHeadingsSigma) {
  FakeScenario level;
  level.pitch_rad = level.roll_rad = 0.0;
  FirmwareConfig exact = test_config(), loose = test_config();
  loose.calibration.sigma_index_offset_rad = arcsec_to_rad(300.0);
  Rig a(level, exact), b(level, loose);
  for (Rig* r : {&a, &b}) {
    r->fake.host_line_at(0.2, cmd("PNSKCMD,SEEK,2POS,5"));
    ASSERT_TRUE(r->run_until_finished(40.0));
    ASSERT_EQ(r->fw.state(), State::kDone);
  }
  const double s0 = a.fw.result()->sigma_rad, s1 = b.fw.result()->sigma_rad;
  EXPECT_EQ(a.fw.result()->sigma_rad, a.fw.result()->solution.sigma_heading_rad);
  EXPECT_NEAR(std::sqrt(s1 * s1 - s0 * s0), arcsec_to_rad(300.0), arcsec_to_rad(3.0));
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
