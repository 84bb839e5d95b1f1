// sim::Plant::drive(): the motor driven by a gate window a platform counted (the virtual
// platform's H-bridge on the RTL's gates) is the motor the FPGA model drives by nf_pwm periods
// (pwm_period()): the same plant at both fidelities. Plus: a window of gates off at rest only moves
// the time, a sensor's transmission can be taken once the motor time has reached its start, the
// index mark follows the dial.

#include <gtest/gtest.h>

#include <cmath>

#include "refmodel/motor/pwm.hpp"
#include "sim/plant.hpp"

namespace nf::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr std::uint16_t kTop = 2500;  // 20 kHz at 100 MHz
constexpr std::uint8_t kDeadtime = 50;

PlantConfig still_plant() {
  PlantConfig c;
  c.latitude_rad = 39.1 * kDeg;
  c.base.heading_rad = 30 * kDeg;
  c.seed = 3;
  return c;
}

BridgeWindow window_of(const nf::ref::pwm::PeriodPattern& p) {
  BridgeWindow w;
  w.clocks = p.clocks;
  w.a = nf::ref::pwm::counts(p.a, 0, p.clocks);
  w.b = nf::ref::pwm::counts(p.b, 0, p.clocks);
  return w;
}

TEST(PlantDrive, GateWindowsTurnTheDialAsPwmPeriodsDo) {
  Plant by_period(still_plant()), by_window(still_plant());
  nf::ref::pwm::PwmPeriod pwm;
  const BridgeTiming timing;
  // 0.2 s of a positive duty, then 0.1 s of a negative one (braking through zero speed).
  for (int k = 0; k < 6000; ++k) {
    const std::int16_t duty = k < 4000 ? 300 : -400;
    const BridgePeriod r =
        by_period.pwm_period(pwm, duty, kTop, kDeadtime, nf::ref::pwm::PwmPeriod::kNoTurnOff, false, timing);
    ASSERT_LT(r.trip_offset_s, 0.0) << "period " << k << ": the comparison needs no over-current turn-off";
    by_window.drive(window_of(r.pattern), by_period.motor_time_s());
    ASSERT_DOUBLE_EQ(by_window.motor_time_s(), by_period.motor_time_s());
  }
  EXPECT_GT(std::abs(by_period.dial_rad() - still_plant().initial_dial_rad), 5 * kDeg);  // it turned
  // The same integration; only rounding differs (a window's seconds are a difference of absolute
  // times, a period's a multiple of the clock): 1e-6 rad is 0.2 arcsec after 0.3 s of turning.
  EXPECT_NEAR(by_window.dial_rad(), by_period.dial_rad(), 1e-6);
  EXPECT_NEAR(by_window.dial_rate_radps(), by_period.dial_rate_radps(), 1e-6);
  EXPECT_NEAR(by_window.current_a(), by_period.current_a(), 1e-6);
  // The recorded dial agrees inside the last period too.
  const double t = by_period.motor_time_s() - 20e-6;
  EXPECT_NEAR(by_window.dial_at(t), by_period.dial_at(t), 1e-6);
}

TEST(PlantDrive, GatesOffAtRestOnlyMoveTheTime) {
  Plant p(still_plant());
  BridgeWindow off;
  off.clocks = 5000;
  off.a.off = off.b.off = 5000;
  p.drive(off, 50e-6);
  EXPECT_DOUBLE_EQ(p.motor_time_s(), 50e-6);
  EXPECT_EQ(p.dial_rad(), still_plant().initial_dial_rad);
  EXPECT_TRUE(p.motor_at_rest());
  // A window of no whole clock only moves the time; an earlier end changes nothing.
  p.drive(BridgeWindow{}, 50.004e-6);
  EXPECT_DOUBLE_EQ(p.motor_time_s(), 50.004e-6);
  p.drive(off, 10e-6);
  EXPECT_DOUBLE_EQ(p.motor_time_s(), 50.004e-6);
}

TEST(PlantDrive, TransmissionsAreTakenOnceTheMotorTimeReachesTheirStart) {
  Plant p(still_plant());
  BridgeWindow off;
  for (int k = 0; k < 3; ++k) {
    const double start = p.next_start_s(SensorPort::kFog);
    off.clocks = 1;
    off.a.off = off.b.off = 1;
    p.drive(off, start);
    const Transmission tr = p.take(SensorPort::kFog);
    EXPECT_DOUBLE_EQ(tr.start_s, start);
    EXPECT_TRUE(tr.sent);
    EXPECT_FALSE(tr.bytes.empty());
    EXPECT_GT(p.next_start_s(SensorPort::kFog), start);
  }
}

TEST(PlantDrive, IndexMarkFollowsTheDial) {
  // The mark is on for half a signal period (0.09 deg at 2048 lines) from index_dial_rad.
  PlantConfig c = still_plant();
  c.encoder.index_dial_rad = 10 * kDeg;
  c.initial_dial_rad = 10.01 * kDeg;
  EXPECT_TRUE(Plant(c).encoder_index(0.0));
  c.initial_dial_rad = 11 * kDeg;
  EXPECT_FALSE(Plant(c).encoder_index(0.0));
  c.initial_dial_rad = 9.99 * kDeg;
  EXPECT_FALSE(Plant(c).encoder_index(0.0));
}

}  // namespace
}  // namespace nf::sim
