// The instrument with motor-driven turns (InstrumentConfig::motor): the gyro sees the closed-loop
// drive's true motion, the turn ends where the loop settled (within 5" of the target), the dwell
// segmentation finds the dwells of a log whose turns come from the real drive, and a three-position
// solution on a nearly noise-free gyro recovers the heading.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dsp/math/earth.hpp"
#include "dsp/math/units.hpp"
#include "dsp/northfinding/dwell.hpp"
#include "dsp/northfinding/general_solver.hpp"
#include "sim/instrument.hpp"

namespace nf::sim {
namespace {

using dsp::deg_to_rad;
using dsp::GyroAxis;

constexpr int kY = dsp::axis_index(GyroAxis::Y);
constexpr int kZ = dsp::axis_index(GyroAxis::Z);
const double kArcsec = dsp::arcsec_to_rad(1.0);

InstrumentConfig motor_driven(double heading_deg) {
  InstrumentConfig c;
  c.latitude_rad = deg_to_rad(39.1);
  c.base.heading_rad = deg_to_rad(heading_deg);
  c.base.pitch_rad = deg_to_rad(4.0);
  c.base.roll_rad = deg_to_rad(-3.0);
  c.gyro[kY] = GyroSpec{};  // noise-free
  c.gyro[kZ] = GyroSpec{};
  c.inclinometer.resolution_rad = 0.0;
  c.rate_hz = 1000.0;
  c.motor = MotorDriveSpec{};
  return c;
}

TEST(InstrumentMotor, TurnsComeFromTheDriveAndTheGyroSeesThem) {
  const InstrumentConfig cfg = motor_driven(30.0);
  SimulatedInstrument inst(cfg);
  ASSERT_NE(inst.motor_drive(), nullptr);
  const double earth_z =
      dsp::model_rate(GyroAxis::Z, cfg.base.heading_rad, cfg.latitude_rad, 0.0, cfg.base.pitch_rad, cfg.base.roll_rad);
  double dial = 0.0;
  for (const double target_deg : {180.0, 90.0, -45.0}) {
    SCOPED_TRACE(target_deg);
    const double target = deg_to_rad(target_deg);
    dsp::SampleLog log;
    inst.turn_to(target, log);
    const MotorDrive& d = *inst.motor_drive();
    ASSERT_EQ(d.loop().status().state, dsp::LoopState::kHolding);
    EXPECT_NEAR(inst.true_dial_rad(), target, 5 * kArcsec);
    EXPECT_EQ(inst.true_dial_rad(), d.plant().dial_rad());
    // As many samples as the drive took to settle (one more for the part of a sample).
    const double n = static_cast<double>(log.size());
    EXPECT_NEAR(n / cfg.rate_hz, d.loop().status().turn_s, 2.0 / cfg.rate_hz);
    // g_z's integral is the angle the dial really turned; its peak the drive's rate.
    double angle = 0.0, peak = 0.0;
    for (double w : log.rate_radps[kZ]) {
      angle += (w - earth_z) / cfg.rate_hz;
      peak = std::max(peak, std::abs(w - earth_z));
    }
    EXPECT_NEAR(angle, inst.true_dial_rad() - dial, 1e-12);
    EXPECT_NEAR(peak, d.spec().loop.limits.max_rate_radps, deg_to_rad(2.0));
    dial = inst.true_dial_rad();
  }
}

TEST(InstrumentMotor, SegmentationFindsTheDwellsAndTheSolverTheHeading) {
  const double heading_deg = 123.4;
  InstrumentConfig cfg = motor_driven(heading_deg);
  GyroSpec quiet;
  quiet.arw_dprh = 1e-5;  // a little white noise, so that the dwell means carry a sigma
  cfg.gyro[kY] = quiet;
  SimulatedInstrument inst(cfg);
  dsp::SampleLog log;
  inst.dwell(10.0, log);
  inst.turn_to(deg_to_rad(180.0), log);
  inst.dwell(10.0, log);
  inst.turn_to(deg_to_rad(90.0), log);
  inst.dwell(10.0, log);
  const dsp::DwellOptions opt;
  const auto spans = dsp::segment_dwells(log, opt);
  ASSERT_EQ(spans.size(), 3u);
  const double dials[] = {0.0, 180.0, 90.0};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(spans[k].dial_rad, deg_to_rad(dials[k]), 5 * kArcsec) << k;
    EXPECT_GE(static_cast<double>(spans[k].end - spans[k].begin) / cfg.rate_hz, 10.0 - opt.settle_s - 0.01) << k;
  }
  const auto positions = dsp::reduce_log(log, opt);
  ASSERT_TRUE(positions) << positions.error().message;
  dsp::SolverOptions so;
  so.latitude_rad = cfg.latitude_rad;
  so.use_axes = {false, true, false};
  so.coarse_heading_rad = deg_to_rad(heading_deg + 3.0);
  const auto sol = dsp::solve_heading(*positions, so);
  ASSERT_TRUE(sol) << sol.error().message;
  // White noise only, and the logged dial is the true one: the heading within its own sigma.
  EXPECT_LT(sol->sigma_heading_rad, deg_to_rad(0.01));
  EXPECT_NEAR(sol->heading_rad, deg_to_rad(heading_deg), 4 * sol->sigma_heading_rad);
}

TEST(InstrumentMotor, TheKinematicTurnStaysTheDefault) {
  InstrumentConfig c;
  c.gyro[kY] = GyroSpec{};
  SimulatedInstrument inst(c);
  EXPECT_EQ(inst.motor_drive(), nullptr);
  dsp::SampleLog log;
  inst.turn_to(1.0, log);
  EXPECT_EQ(inst.true_dial_rad(), 1.0);
}

}  // namespace
}  // namespace nf::sim
