// The home to the encoder's index mark (docs/firmware.md "HOMING"): from any resting angle the
// firmware finds the mark and counts the dial from it; without a mark it ends in index_missing;
// counts lost on the way show at the next crossing as encoder_slip, and a new SEEK homes again;
// without the home the heading is off by the angle the dial rested at.

#include <gtest/gtest.h>

#include <cmath>

#include "dsp/math/units.hpp"
#include "tests/dsp/app/firmware_rig.hpp"

namespace nf::dsp::app {
namespace {

using namespace nf::dsp::app::test_rig;

TEST(FirmwareHome, FindsTheIndexFromAnyRestingAngle) {
  const double index = FakeScenario{}.index_dial_rad;
  // Before the mark, just before it, inside it (the power-on latch is not an edge), past it.
  for (double start : {0.0, 1.7, index - 1e-4, index + 1e-5, 2.5, 4.0, 6.2}) {
    FakeScenario sc;
    sc.initial_dial_rad = start;
    Rig r(sc);
    ASSERT_EQ(r.fw.state(), State::kHoming);
    ASSERT_TRUE(r.run_until_state(State::kReady, 20.0))
        << "start " << start << ": " << to_string(r.fw.state()) << " " << to_string(r.fw.fault());
    ASSERT_TRUE(r.fw.index_edges()) << "start " << start;
    // The firmware's dial is the fake's (the calibration says where the mark is), to a few counts,
    // modulo the turns the search made.
    ASSERT_TRUE(r.fw.loop());
    EXPECT_NEAR(wrap_pi(r.fw.loop()->status().angle_rad - r.fake.dial_rad()), 0.0, arcsec_to_rad(1.0))
        << "start " << start;
    // The cw edge came from the back-off, about half a signal period (32768 counts) from the ccw one.
    const IndexEdges& e = *r.fw.index_edges();
    ASSERT_TRUE(e.cw);
    EXPECT_NEAR(static_cast<double>(*e.cw - e.ccw), 32768.0, e.cw_scatter_counts + e.ccw_scatter_counts + 2.0);
    // The slow approach: a sample's travel at 2 deg/s (37 counts), not the search's.
    EXPECT_LT(e.ccw_scatter_counts,
              1.5 * test_config().homing.approach_rate_radps * 50e-6 / EncoderAngle().count_rad() + 2.0);
  }
}

TEST(FirmwareHome, NoIndexMarkEndsInIndexMissingAfterATurnAndAFifth) {
  FakeScenario sc;
  sc.index_missing = true;
  Rig r(sc);
  const double start = r.fake.dial_rad();
  ASSERT_TRUE(r.run_until_finished(20.0));
  expect_fault_reported(r, FaultCode::kIndexMissing);
  EXPECT_EQ(state_before_fault(r), "HOMING");
  EXPECT_NEAR(r.fake.dial_rad() - start, 1.2 * kTwoPi, deg_to_rad(1.0));
}

TEST(FirmwareHome, CrossingsOfTheMarkAreCheckedAndPassWhenNoCountIsLost) {
  Rig r;
  ASSERT_TRUE(r.run_until_state(State::kReady, 10.0));
  EXPECT_GE(r.fw.counters().index_crossings, 1u);  // the BIT's turn back enters the mark clockwise
  r.fake.host_line_at(r.fake.time_s() + 0.1, cmd("PNSKCMD,SEEK,2POS,5"));
  ASSERT_TRUE(r.run_until_finished(40.0));
  ASSERT_EQ(r.fw.state(), State::kDone) << to_string(r.fw.fault());
  EXPECT_GE(r.fw.counters().index_crossings, 2u);  // and the turn from dial 0 to 180 counter-clockwise
}

// The turn from the first position to the second (clockwise, 0 to -180 deg) never crosses the mark:
// the index check after the last dwell does, and finds the lost period before any heading.
TEST(FirmwareHome, CountsLostShowAtTheIndexCheckAndANewSeekHomesAgain) {
  FakeScenario sc;
  sc.slip_s = 8.0;  // in the first dwell: the turn to the second position slips a period
  Rig r(sc);
  seek_into_fault(r, FaultCode::kEncoderSlip, "INDEX_CHECK");
  EXPECT_FALSE(r.fw.index_edges());
  r.fake.host_line_at(r.fake.time_s() + 0.5, cmd("PNSKCMD,SEEK,2POS,5"));
  ASSERT_TRUE(r.run_until_state(State::kHoming, r.fake.time_s() + 2.0));
  ASSERT_TRUE(
      r.run([&] { return r.fw.state() == State::kDone || r.fw.state() == State::kFault; }, r.fake.time_s() + 60.0));
  r.drain_tx();
  expect_heading_found(r);
}

TEST(FirmwareHome, WithoutTheHomeTheHeadingIsOffByTheRestingAngle) {
  FakeScenario sc;
  sc.initial_dial_rad = 1.2;
  sc.pitch_rad = sc.roll_rad = 0.0;  // level: a dial offset is then exactly a heading offset
  FirmwareConfig cfg = test_config();
  cfg.home_to_index = false;  // the dial counted from where it rested, as before the home existed
  Rig r(sc, cfg);
  EXPECT_EQ(r.fw.state(), State::kBuiltInTest);
  r.fake.host_line_at(0.2, cmd("PNSKCMD,SEEK,4POS,5"));
  ASSERT_TRUE(r.run_until_finished(60.0));
  ASSERT_EQ(r.fw.state(), State::kDone) << to_string(r.fw.fault());
  const Result& res = *r.fw.result();
  const double err = wrap_pi(res.heading_rad - sc.heading_rad);
  // The firmware's dial is the true one less the resting angle: the heading is off by that angle.
  EXPECT_NEAR(err, -sc.initial_dial_rad, 5.0 * res.sigma_rad) << "error " << rad_to_deg(err) << " deg";
}

}  // namespace
}  // namespace nf::dsp::app

namespace nf::dsp::app {
namespace {

using namespace nf::dsp::app::test_rig;

// The cable: every run keeps the dial clockwise of the mark it homed to and ends beside it, so
// the next power-on's home finds the same mark and the dial never winds a turn further.
TEST(FirmwareHome, PowerCyclesDoNotWindTheCable) {
  FakeScenario sc;
  sc.initial_dial_rad = 1.7;  // 16 deg clockwise of the mark at 2.0 rad
  FakeFpga fake(sc, test_config().loop);
  double lowest = fake.dial_rad(), highest = fake.dial_rad();
  for (int cycle = 0; cycle < 3; ++cycle) {
    if (cycle > 0) fake.power_cycle(1000 * cycle);
    const double t0 = fake.time_s();
    Firmware fw(fake, test_config());
    fake.host_line_at(t0 + 0.2, cmd(cycle == 1 ? "PNSKCMD,SEEK,4POS,5" : "PNSKCMD,SEEK,2POS,5"));
    while (fake.time_s() < t0 + 80.0 && fw.state() != State::kDone && fw.state() != State::kFault) {
      fw.poll();
      lowest = std::min(lowest, fake.dial_rad());
      highest = std::max(highest, fake.dial_rad());
      fake.wait_for_interrupt(fw.next_timeout_us());
    }
    ASSERT_EQ(fw.state(), State::kDone) << "cycle " << cycle << ": " << to_string(fw.fault());
    // At rest beside the mark, on the clockwise side, on the same turn.
    EXPECT_NEAR(fake.dial_rad(), sc.index_dial_rad - test_config().homing.backoff_rad, deg_to_rad(0.05))
        << "cycle " << cycle;
  }
  // Never more than a turn clockwise of the mark, nor more than the BIT's 5 deg (and the
  // check's half degree) counter-clockwise of it.
  EXPECT_GT(lowest, sc.index_dial_rad - kTwoPi);
  EXPECT_LT(highest, sc.index_dial_rad + deg_to_rad(5.6));
}

TEST(FirmwareHome, ASeekDuringTheHomeWaitsForTheHomeAndTheBit) {
  Rig r;
  r.fake.host_line_at(0.05, cmd("PNSKCMD,SEEK,2POS,5"));  // the home is still searching
  ASSERT_TRUE(r.run_until_finished(60.0));
  r.drain_tx();
  expect_heading_found(r);
}

TEST(FirmwareHome, AbortDuringTheHomeDropsTheWaitingSeekNotTheHome) {
  Rig r;
  r.fake.host_line_at(0.05, cmd("PNSKCMD,SEEK,2POS,5"));
  r.fake.host_line_at(0.1, cmd("PNSKCMD,ABORT"));
  ASSERT_TRUE(r.run_until_state(State::kReady, 10.0));
  EXPECT_TRUE(r.fw.index_edges());
  r.run([] { return false; }, r.fake.time_s() + 2.0);
  EXPECT_EQ(r.fw.state(), State::kReady);  // the SEEK did not come back
}

TEST(FirmwareHome, CalibrationDuringTheHomeIsRefused) {
  Rig r;
  r.fake.host_line_at(0.05, cmd("PNSKCAL,other,10,0"));
  ASSERT_TRUE(r.run_until_state(State::kReady, 10.0));
  r.drain_tx();
  const auto nak = r.sent("PNSKNAK");
  ASSERT_EQ(nak.size(), 1u);
  EXPECT_EQ(nak[0][0], "PNSKCAL");
  EXPECT_NE(nak[0][1].find("HOMING"), std::string::npos) << nak[0][1];
  EXPECT_EQ(r.fw.calibration().id, "FAKE");
}

TEST(FirmwareHome, AJammedDialEndsTheHomeInItsMotorFaultAndASeekHomesAgain) {
  FakeScenario sc;
  sc.jam_s = 0.0;
  Rig r(sc);
  ASSERT_TRUE(r.run_until_finished(10.0));
  expect_fault_reported(r, FaultCode::kMotorStall);
  EXPECT_EQ(state_before_fault(r), "HOMING");
  r.fake.scenario().jam_s = -1;  // freed
  r.fake.host_line_at(r.fake.time_s() + 0.1, cmd("PNSKCMD,SEEK,2POS,5"));
  ASSERT_TRUE(r.run_until_state(State::kHoming, r.fake.time_s() + 1.0));
  ASSERT_TRUE(
      r.run([&] { return r.fw.state() == State::kDone || r.fw.state() == State::kFault; }, r.fake.time_s() + 60.0));
  r.drain_tx();
  expect_heading_found(r);
}

}  // namespace
}  // namespace nf::dsp::app
