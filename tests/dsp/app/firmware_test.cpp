// The firmware end to end over the fake FPGA (tests/dsp/hal/fake_fpga.hpp) with the platform's
// main loop: the built-in test, the wait for a position, the two-, four- and N-position seeks
// (heading within its predicted sigma of the truth, the output sentences, progress at least every
// second, the PWM interrupt only while turning), every fault path ending in its named fault with
// the code in $PNSKHDG, recovery on a new SEEK, ABORT and STATUS.

#include "dsp/app/firmware.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "dsp/math/units.hpp"
#include "dsp/protocol/nmea.hpp"
#include "tests/dsp/app/firmware_rig.hpp"
#include "tests/dsp/hal/fake_fpga.hpp"

namespace nf::dsp::app {
namespace {

using namespace nf::dsp::app::test_rig;

// ---- built-in test and position --------------------------------------------------------------

TEST(Firmware, BuiltInTestPassesAndTheMotorReturns) {
  Rig r;
  EXPECT_EQ(r.fw.state(), State::kHoming);
  ASSERT_TRUE(r.run_until_state(State::kBuiltInTest, 5.0));
  const double home = r.fake.dial_rad();
  double max_dial = 0;
  ASSERT_TRUE(r.run([&] { return r.fw.state() == State::kReady; }, 8.0,
                    [&] { max_dial = std::max(max_dial, r.fake.dial_rad()); }));
  EXPECT_NEAR(max_dial - home, deg_to_rad(5.0), deg_to_rad(0.1));  // out by the BIT turn ...
  EXPECT_NEAR(r.fake.dial_rad(), home, arcsec_to_rad(5.0));        // ... and back
  EXPECT_FALSE(r.fake.pwm_enabled());
  EXPECT_EQ(r.fake.reg(0x006) & (1u << 6), 0u);  // no PWM interrupt while nothing turns
  ASSERT_TRUE(r.fw.workflow().latitude_rad());
  EXPECT_NEAR(*r.fw.workflow().latitude_rad(), r.fake.scenario().latitude_rad, 1e-6);
}

TEST(Firmware, WaitsForAPositionFromTheHost) {
  FakeScenario sc;
  sc.gps = false;
  Rig r(sc);
  ASSERT_TRUE(r.run_until_state(State::kWaitPosition, 5.0));
  r.fake.host_line_at(r.fake.time_s() + 0.5, cmd("PNSKCMD,POS,39.1,N,116.3,E"));
  ASSERT_TRUE(r.run_until_state(State::kReady, r.fake.time_s() + 2.0));
  EXPECT_NEAR(*r.fw.workflow().latitude_rad(), deg_to_rad(39.1), 1e-9);
}

// ---- happy paths ------------------------------------------------------------------------------

struct SeekOutcome {
  std::vector<std::string> states;  // the state field of each $PNSKPRG, deduplicated in order
  double max_progress_gap_s = 0;
  bool pwm_irq_in_dwell = false;
};

SeekOutcome seek_to_done(Rig& r, const std::string& seek, double max_s) {
  SeekOutcome o;
  r.fake.host_line_at(0.2, cmd(seek));  // arrives during the BIT: it waits for it
  const bool finished =
      r.run([&] { return r.fw.state() == State::kDone || r.fw.state() == State::kFault; }, max_s,
            [&] {
              if (r.fw.state() == State::kDwell && ((r.fake.reg(0x006) & (1u << 6)) != 0 || r.fake.pwm_enabled()))
                o.pwm_irq_in_dwell = true;
            });
  EXPECT_TRUE(finished);
  r.drain_tx();
  double last = -1;
  for (const auto& l : r.fake.tx_lines()) {
    auto s = protocol::split_nmea(l.text);
    if (!s || s->address != "PNSKPRG") continue;
    const std::string st(s->fields[0]);
    if (o.states.empty() || o.states.back() != st) o.states.push_back(st);
    if (last >= 0 && st != "DONE") o.max_progress_gap_s = std::max(o.max_progress_gap_s, l.t_s - last);
    last = l.t_s;
  }
  return o;
}

TEST(Firmware, TwoPositionSeekFindsNorth) {
  Rig r;
  const SeekOutcome o = seek_to_done(r, "PNSKCMD,SEEK,2POS,5", 40.0);
  expect_heading_found(r);
  ASSERT_NE(r.fw.result(), nullptr);
  const std::vector<std::string> want{"HOMING",  "BIT",   "READY",       "COARSE",  "TURNING", "DWELL",
                                      "TURNING", "DWELL", "INDEX_CHECK", "SOLVING", "DONE"};
  EXPECT_EQ(o.states, want);
  EXPECT_LE(o.max_progress_gap_s, 1.05);
  EXPECT_FALSE(o.pwm_irq_in_dwell);
  ASSERT_EQ(r.fw.result()->positions.size(), 2u);
  // Heading 40 deg: no first turn; positions at dial 0 and 180.
  EXPECT_NEAR(r.fw.result()->positions[0].dial_rad, 0.0, deg_to_rad(0.01));
  EXPECT_NEAR(r.fw.result()->positions[1].dial_rad, kPi, deg_to_rad(0.01));
  EXPECT_NEAR(r.fw.result()->positions[0].pitch_rad, r.fake.scenario().pitch_rad, 1e-6);
  // The loop ran only for the home, the turns and the index check (about 8.4 s of 20 kHz), not the
  // dwells.
  EXPECT_LT(r.fake.pwm_periods_while_irq_enabled(), 10.0 * 20000);
  EXPECT_GT(r.fake.wdog_kicks(), 100u);
  EXPECT_FALSE(r.fake.wdog_expired());
  // No busy polling: about one poll per interrupt (FOG frames, PWM periods of the turns, the
  // slower sensors and the output UART).
  const FirmwareCounters& c = r.fw.counters();
  EXPECT_LT(c.polls, 1.3 * static_cast<double>(c.fog_frames + c.loop_updates) + 2000.0);
}

TEST(Firmware, SeeksAcrossTheWrapOfTheFpgaTimeCounter) {
  FakeScenario sc;
  sc.time_origin_us = 0xFFFFFFFFull - 9'000'000;  // the 32-bit microsecond counter wraps 9 s in
  Rig r(sc);
  seek_to_done(r, "PNSKCMD,SEEK,2POS,5", 40.0);
  expect_heading_found(r);
  ASSERT_NE(r.fw.result(), nullptr);
  EXPECT_GT(r.fw.result()->finished_s, r.fw.result()->positions[0].mid_time_s);
}

TEST(Firmware, TwoPositionNearNorthTurnsFortyFiveFirst) {
  FakeScenario sc;
  sc.heading_rad = deg_to_rad(5.0);
  Rig r(sc);
  seek_to_done(r, "PNSKCMD,SEEK,2POS,5", 40.0);
  expect_heading_found(r);
  ASSERT_NE(r.fw.result(), nullptr);
  ASSERT_EQ(r.fw.result()->positions.size(), 2u);
  EXPECT_NEAR(r.fw.result()->positions[0].dial_rad, deg_to_rad(45.0), deg_to_rad(0.01));
  EXPECT_NEAR(r.fw.result()->positions[1].dial_rad, deg_to_rad(225.0), deg_to_rad(0.01));
}

// The dials measured at each position, in the order visited, to the nearest 0.01 deg (and, as
// whole degrees, what the plan asked for).
std::vector<long> measured_dials_deg(const Rig& r) {
  std::vector<long> v;
  for (const PositionMeasurement& p : r.fw.result()->positions) {
    const double deg = rad_to_deg(p.dial_rad);
    EXPECT_NEAR(deg, std::round(deg), 0.01);
    v.push_back(std::lround(deg) % 360);
  }
  return v;
}

TEST(Firmware, FourPositionSeekFindsNorth) {
  FakeScenario sc;
  sc.heading_rad = deg_to_rad(250.0);
  Rig r(sc);
  const SeekOutcome o = seek_to_done(r, "PNSKCMD,SEEK,4POS,5", 60.0);
  expect_heading_found(r);
  ASSERT_NE(r.fw.result(), nullptr);
  EXPECT_EQ(std::count(o.states.begin(), o.states.end(), "DWELL"), 4);
  EXPECT_EQ(std::count(o.states.begin(), o.states.end(), "COARSE"), 0);
  EXPECT_LE(o.max_progress_gap_s, 1.05);
  // The four dials, visited clockwise from the index mark: 90, 0, 270, 180 deg.
  EXPECT_EQ(measured_dials_deg(r), (std::vector<long>{90, 0, 270, 180}));
}

TEST(Firmware, NPositionSeekFindsNorth) {
  FakeScenario sc;
  sc.heading_rad = deg_to_rad(123.0);
  Rig r(sc);
  seek_to_done(r, "PNSKCMD,SEEK,NPOS,6,5", 80.0);
  expect_heading_found(r);
  ASSERT_NE(r.fw.result(), nullptr);
  // Every 60 deg, clockwise from the index mark (at 114.6 deg).
  EXPECT_EQ(measured_dials_deg(r), (std::vector<long>{60, 0, 300, 240, 180, 120}));
}

TEST(Firmware, FourPositionOnALevelBaseNeedsNoPosition) {
  FakeScenario sc;
  sc.gps = false;
  sc.pitch_rad = sc.roll_rad = 0.0;
  Rig r(sc);
  seek_to_done(r, "PNSKCMD,SEEK,4POS,5", 70.0);
  expect_heading_found(r);
  ASSERT_NE(r.fw.result(), nullptr);
  EXPECT_TRUE(r.fw.result()->solution.latitude_estimated);
}

TEST(Firmware, FourPositionOnATiltedBaseWithoutPositionUsesTheCompassForTheMirror) {
  // Latitude estimated on a tilted base: the mirror solution in the table plane fits as well; the
  // compass's heading picks the truth (docs/solver.md section 5).
  FakeScenario sc;
  sc.gps = false;
  sc.heading_rad = deg_to_rad(123.4);
  Rig r(sc);
  seek_to_done(r, "PNSKCMD,SEEK,4POS,5", 70.0);
  expect_heading_found(r);
}

// ---- faults -----------------------------------------------------------------------------------

TEST(FirmwareFault, NoGyroFrames) {
  FakeScenario sc;
  sc.fog_stop_s = 6.0;  // during the first dwell
  Rig r(sc);
  seek_into_fault(r, FaultCode::kNoGyroFrames, "DWELL");
}

TEST(FirmwareFault, NoGyroFramesAtPowerOn) {
  FakeScenario sc;
  sc.fog_stop_s = 0.0;
  Rig r(sc);
  r.run_until_finished(10.0);
  expect_fault_reported(r, FaultCode::kNoGyroFrames);
  EXPECT_EQ(state_before_fault(r), "BIT");
}

TEST(FirmwareFault, GyroStatus) {
  FakeScenario sc;
  sc.fog_bad_status_s = 6.0;
  Rig r(sc);
  seek_into_fault(r, FaultCode::kGyroStatus, "DWELL");
}

TEST(FirmwareFault, GyroFramesLost) {
  FakeScenario sc;
  sc.fog_skip_every = 20;  // 5 % lost, limit 1 %
  sc.fog_skip_s = 4.0;
  Rig r(sc);
  seek_into_fault(r, FaultCode::kGyroFramesLost, "DWELL");
}

TEST(FirmwareFault, GyroFramesRefusedByTheFpga) {
  FakeScenario sc;
  sc.fog_refuse_every = 20;  // 5 % refused by the checksum, seen only in the FPGA's counter
  sc.fog_refuse_s = 4.0;
  Rig r(sc);
  seek_into_fault(r, FaultCode::kGyroFramesLost, "DWELL");
  EXPECT_EQ(r.fw.counters().fog_lost, 0u);
  EXPECT_GT(r.fw.counters().fog_refused, 0u);
}

TEST(FirmwareFault, InclinometerMissing) {
  FakeScenario sc;
  sc.incl_stop_s = 6.0;
  Rig r(sc);
  seek_into_fault(r, FaultCode::kInclinometerMissing, "DWELL");
}

TEST(FirmwareFault, TiltRange) {
  FakeScenario sc;
  sc.pitch_rad = deg_to_rad(20.0);
  Rig r(sc);
  seek_into_fault(r, FaultCode::kTiltRange, "READY");
}

TEST(FirmwareFault, EncoderSignal) {
  FakeScenario sc;
  sc.encoder_fault_s = 7.0;
  Rig r(sc);
  seek_into_fault(r, FaultCode::kEncoderSignal, "DWELL");
}

TEST(FirmwareFault, MotorStall) {
  FakeScenario sc;
  sc.heading_rad = deg_to_rad(5.0);  // the 45 deg first turn
  sc.jam_s = 3.5;                    // after the home and the BIT
  Rig r(sc);
  seek_into_fault(r, FaultCode::kMotorStall, "TURNING");
}

TEST(FirmwareFault, MotorTimeout) {
  FirmwareConfig cfg = test_config();
  cfg.limits.turn_timeout_s = 0.5;  // a 180 deg turn takes longer
  Rig r(FakeScenario{}, cfg);
  seek_into_fault(r, FaultCode::kMotorTimeout, "TURNING");
}

TEST(FirmwareFault, MotorOverCurrent) {
  FakeScenario sc;
  sc.overcurrent_s = 3.0;  // the first turn of the seek
  sc.heading_rad = deg_to_rad(5.0);
  Rig r(sc);
  seek_into_fault(r, FaultCode::kMotorOverCurrent, "TURNING");
}

TEST(FirmwareFault, BaseDisturbed) {
  FakeScenario sc;
  sc.tilt_step_s = 6.5;
  sc.tilt_step_rad = deg_to_rad(0.1);
  Rig r(sc);
  seek_into_fault(r, FaultCode::kBaseDisturbed, "DWELL");
}

TEST(FirmwareFault, PositionUnknown) {
  FakeScenario sc;
  sc.gps = false;
  Rig r(sc);
  seek_into_fault(r, FaultCode::kPositionUnknown, "WAIT_POSITION");
}

TEST(FirmwareFault, CompassMissing) {
  FakeScenario sc;
  sc.compass = false;
  Rig r(sc);
  seek_into_fault(r, FaultCode::kCompassMissing, "COARSE");
}

TEST(FirmwareFault, Solver) {
  // Near the pole the horizontal Earth rate vanishes: the solver refuses the latitude.
  FakeScenario sc;
  sc.latitude_rad = deg_to_rad(89.5);
  Rig r(sc);
  seek_into_fault(r, FaultCode::kSolver, "SOLVING", "PNSKCMD,SEEK,4POS,5", 70.0);
}

TEST(FirmwareFault, Bus) {
  FakeScenario sc;
  sc.id = 0x1234;
  Rig r(sc);
  EXPECT_EQ(r.fw.state(), State::kFault);
  expect_fault_reported(r, FaultCode::kBus);
  EXPECT_EQ(state_before_fault(r), "");  // found at power-on, before any other state was reported
}

TEST(FirmwareFault, Watchdog) {
  FakeScenario sc;
  sc.watchdog_s = 7.0;
  Rig r(sc);
  seek_into_fault(r, FaultCode::kWatchdog, "DWELL");
}

// ---- recovery, abort, status --------------------------------------------------------------------

TEST(Firmware, RecoversOnANewSeek) {
  FakeScenario sc;
  sc.fog_stop_s = 6.0;
  Rig r(sc);
  r.fake.host_line_at(0.2, cmd("PNSKCMD,SEEK,2POS,5"));
  r.run_until_finished(40.0);
  ASSERT_EQ(r.fw.fault(), FaultCode::kNoGyroFrames);
  r.fake.scenario().fog_stop_s = -1;  // the gyro is back
  r.fake.host_line_at(r.fake.time_s() + 0.5, cmd("PNSKCMD,SEEK,2POS,5"));
  ASSERT_TRUE(r.run([&] { return r.fw.state() == State::kDone; }, r.fake.time_s() + 40.0));
  EXPECT_EQ(r.fw.fault(), FaultCode::kNone);
  r.drain_tx();
  expect_heading_found(r);
  ASSERT_NE(r.fw.result(), nullptr);
}

TEST(Firmware, RecoversFromAnEncoderFault) {
  FakeScenario sc;
  sc.encoder_fault_s = 7.0;
  Rig r(sc);
  r.fake.host_line_at(0.2, cmd("PNSKCMD,SEEK,2POS,5"));
  r.run_until_finished(40.0);
  ASSERT_EQ(r.fw.fault(), FaultCode::kEncoderSignal);
  r.fake.host_line_at(r.fake.time_s() + 0.5, cmd("PNSKCMD,SEEK,2POS,5"));  // the SEEK clears the sticky flags
  ASSERT_TRUE(
      r.run([&] { return r.fw.state() == State::kDone || (r.fw.state() == State::kFault && r.fake.time_s() > 30); },
            r.fake.time_s() + 40.0));
  r.drain_tx();
  expect_heading_found(r);
  ASSERT_NE(r.fw.result(), nullptr);
}

TEST(Firmware, ANewSeekDuringATurnRestarts) {
  Rig r;
  r.fake.host_line_at(0.2, cmd("PNSKCMD,SEEK,2POS,5"));
  // Into the 180 deg turn to the second position (clockwise, from dial 0 to -180), then a
  // four-position seek.
  ASSERT_TRUE(r.run(
      [&] {
        return r.fw.state() == State::kTurning && r.fw.workflow().position_index() == 1 && r.fake.dial_rad() < -1.0;
      },
      30.0));
  r.fake.host_line_at(r.fake.time_s(), cmd("PNSKCMD,SEEK,4POS,5"));
  ASSERT_TRUE(
      r.run([&] { return r.fw.state() == State::kDone || r.fw.state() == State::kFault; }, r.fake.time_s() + 60));
  r.drain_tx();
  expect_heading_found(r);
  ASSERT_NE(r.fw.result(), nullptr);
  EXPECT_EQ(r.fw.result()->positions.size(), 4u);
}

TEST(Firmware, AbortReleasesTheTurntable) {
  Rig r;
  r.fake.host_line_at(0.2, cmd("PNSKCMD,SEEK,2POS,5"));
  // In the middle of the 180 deg turn.
  ASSERT_TRUE(r.run([&] { return r.fw.state() == State::kTurning && r.fake.dial_rad() > 1.0; }, 20.0));
  r.fake.host_line_at(r.fake.time_s(), cmd("PNSKCMD,ABORT"));
  ASSERT_TRUE(r.run_until_state(State::kReady, r.fake.time_s() + 2.0));
  r.drain_tx();
  EXPECT_FALSE(r.fake.pwm_enabled());
  EXPECT_EQ(r.fake.reg(0x006) & (1u << 6), 0u);
  ASSERT_TRUE(r.fw.loop());
  EXPECT_EQ(r.fw.loop()->status().state, LoopState::kReleased);
  const auto hdg = r.sent("PNSKHDG");
  ASSERT_FALSE(hdg.empty());
  EXPECT_EQ(hdg.back()[0], "");
  EXPECT_EQ(hdg.back()[2], "READY");
  EXPECT_EQ(hdg.back()[3], "0");
}

TEST(Firmware, StatusReportsTheStateNow) {
  Rig r;
  ASSERT_TRUE(r.run_until_state(State::kReady, 5.0));
  r.fake.host_line_at(r.fake.time_s() + 0.1, cmd("PNSKCMD,STATUS"));
  r.drain_tx();
  const auto hdg = r.sent("PNSKHDG");
  ASSERT_EQ(hdg.size(), 1u);
  EXPECT_EQ(hdg[0][2], "READY");
  EXPECT_EQ(hdg[0][3], "0");
}

TEST(Firmware, TheHeadingTalkerComesFromTheConfigOrTheHost) {
  FirmwareConfig cfg = test_config();
  cfg.heading_talker = "GN";
  Rig r({}, cfg);
  ASSERT_TRUE(r.run_until_state(State::kReady, 5.0));
  r.fake.host_line_at(r.fake.time_s() + 0.1, cmd("PNSKCMD,STATUS"));
  r.fake.host_line_at(r.fake.time_s() + 0.2, cmd("PNSKCMD,TALKER,HC"));  // answered at once
  r.fake.host_line_at(r.fake.time_s() + 0.3, cmd("PNSKCMD,TALKER,PN"));  // refused: a proprietary address
  r.fake.host_line_at(r.fake.time_s() + 0.4, cmd("PNSKCMD,SEEK,2POS,5"));
  ASSERT_TRUE(r.run_until_finished(r.fake.time_s() + 40.0));
  r.drain_tx();
  EXPECT_EQ(r.sent("GNHDT").size(), 1u);  // the STATUS answer, under the configured talker
  const auto nak = r.sent("PNSKNAK");
  ASSERT_EQ(nak.size(), 1u);
  EXPECT_EQ(nak[0][0], "TALKER.talker");
  const auto hdt = r.sent("HCHDT");  // the TALKER answer, then the heading at DONE
  ASSERT_EQ(hdt.size(), 2u);
  EXPECT_EQ(hdt[0][0], "");
  expect_heading_found(r, "HCHDT");
  EXPECT_TRUE(r.sent("HEHDT").empty());
}

TEST(Firmware, RefusedCommandsAreAnsweredAndChangeNothing) {
  Rig r;
  ASSERT_TRUE(r.run_until_state(State::kReady, 5.0));
  r.fake.host_line_at(r.fake.time_s() + 0.1, cmd("PNSKCMD,SEEK,2POS,0.2"));  // dwell below 1 s
  r.fake.host_line_at(r.fake.time_s() + 0.2, "$PNSKCMD,SEEK,2POS*00\r\n");   // bad checksum
  r.fake.host_line_at(r.fake.time_s() + 0.3, cmd("PNSKCMD,FLY"));
  const double until = r.fake.time_s() + 1.0;
  r.run([] { return false; }, until);
  r.drain_tx();
  const auto nak = r.sent("PNSKNAK");
  ASSERT_EQ(nak.size(), 3u);
  EXPECT_EQ(nak[0][0], "SEEK.dwell_s");
  EXPECT_FALSE(nak[0][1].empty());
  EXPECT_EQ(nak[2][0], "command");
  EXPECT_EQ(r.fw.state(), State::kReady);  // none of them started a seek
  EXPECT_EQ(r.fw.counters().bad_lines, 3u);
}

}  // namespace
}  // namespace nf::dsp::app
