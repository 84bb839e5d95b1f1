// The turntable drive in closed loop (firmware position loop, nf_pwm at period level, H-bridge,
// motor, friction, cable, encoder signals through the encoder refmodel), judged on the truth:
//   - 180 and 90 deg turns settle within +-5" of the target within 3 s, overshoot <= 0.5 deg, at
//     the nominal plant and at the extreme corners of a +-20 % motor parameter spread (every corner
//     of R, L, Kt, Ke, J and Coulomb friction: bench/motor, CTest bench.motor.campaign);
//   - other turns (short, long against the cable, backwards), the passive hold (gates off, no
//     current, the dial still), a weak-friction plant (the hold re-engages) and the active hold;
//   - each fault ends in its named fault with the gates off within the stated time: a jammed dial
//     (stall, <= 0.25 s), a broken encoder wire during a turn (encoder, <= 1 ms), the encoder
//     connector off during a hold (encoder, <= 0.1 ms), a winding short (over-current: gates off
//     <= 40 ns after the comparator trips, by the FPGA alone; the firmware's fault <= 1 period
//     later), a hung firmware (nf_pwm's watchdog: gates off <= 5 periods after the last write),
//     a turn that cannot settle (timeout, before 3 s);
//   - recovery after clearing a fault, and determinism.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/motor_drive.hpp"

namespace nf::sim {
namespace {

using dsp::LoopState;
using dsp::MotorFault;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kArcsec = kDeg / 3600.0;

void expect_good_turn(const TurnMetrics& m, const char* what) {
  EXPECT_TRUE(m.settled) << what << ": fault " << dsp::to_string(m.fault);
  EXPECT_EQ(m.fault, MotorFault::kNone) << what;
  EXPECT_LE(m.settle_s, 3.0) << what;
  EXPECT_LE(std::abs(m.final_error_rad), 5 * kArcsec) << what << ": " << m.final_error_rad / kArcsec << "\"";
  EXPECT_LE(m.max_hold_error_rad, 5 * kArcsec) << what << ": " << m.max_hold_error_rad / kArcsec << "\"";
  EXPECT_LE(m.overshoot_rad, 0.5 * kDeg) << what;
}

TEST(MotorDrive, NominalTurnsSettleWithinFiveArcsecondsAndThreeSeconds) {
  for (const double turn : {180.0, 90.0}) {
    MotorDrive d{MotorDriveSpec{}};
    const TurnMetrics m = measure_turn(d, turn * kDeg, 5.0, 1.0);
    expect_good_turn(m, turn == 180 ? "180 deg" : "90 deg");
    // The profile takes 1.83 s (180) or 1.08 s (90); settling adds the hold time and little more.
    const double profile = dsp::MotionProfile(0, 0, turn * kDeg, d.spec().loop.limits).duration_s();
    EXPECT_LT(m.settle_s, profile + 0.3);
    EXPECT_NEAR(m.peak_rate_radps, 120 * kDeg, 2 * kDeg);
    EXPECT_EQ(m.hold_corrections, 0u);
    // The encoder and the truth agree to well under an arcsecond.
    EXPECT_NEAR(m.measured_error_rad, m.final_error_rad, 0.5 * kArcsec);
  }
}

MotorDriveSpec corner(int bits) {
  MotorDriveSpec s;
  auto f = [&](int bit) { return (bits >> bit) & 1 ? 1.2 : 0.8; };
  s.plant.motor.resistance_ohm *= f(0);
  s.plant.motor.inductance_h *= f(1);
  s.plant.motor.torque_constant_nm_per_a *= f(2);
  s.plant.motor.back_emf_v_per_radps *= f(3);
  s.plant.mechanics.inertia_kgm2 *= f(4);
  s.plant.mechanics.coulomb_nm *= f(5);
  return s;
}

TEST(MotorDrive, ExtremeCornersOfTheParameterSpread) {
  // The weakest motor on the heaviest, stiffest dial and the strongest on the lightest (every
  // corner runs in bench.motor.campaign).
  for (const int bits : {0b110001, 0b001110, 0b000000, 0b111111}) {
    for (const double turn : {180.0, 90.0}) {
      MotorDrive d(corner(bits));
      expect_good_turn(measure_turn(d, turn * kDeg, 5.0, 0.3), "corner");
    }
  }
}

TEST(MotorDrive, OtherTurns) {
  MotorDrive d{MotorDriveSpec{}};
  for (const double target : {1.0, 1.01, 46.0, 316.0, 226.0, -44.0, 0.0}) {  // 270 deg against the cable too
    const TurnMetrics m = measure_turn(d, target * kDeg, 6.0, 0.2);
    EXPECT_TRUE(m.settled) << target;
    EXPECT_LE(std::abs(m.final_error_rad), 5 * kArcsec) << target;
    EXPECT_LE(m.max_hold_error_rad, 5 * kArcsec) << target;
    EXPECT_LE(m.overshoot_rad, 0.5 * kDeg) << target;
  }
}

TEST(MotorDrive, PassiveHoldKeepsTheGatesOffAndTheDialStill) {
  MotorDrive d{MotorDriveSpec{}};
  const TurnMetrics m = measure_turn(d, 180 * kDeg, 5.0, 0.0);
  ASSERT_TRUE(m.settled);
  const double settled_at = d.time_s();
  const double dial = d.plant().dial_rad();
  std::vector<DriveSample> trace;
  d.set_trace(&trace);
  d.run_for(2.0);
  EXPECT_LE(d.last_gate_on_s(), settled_at);  // no gate on after the settling update
  for (const DriveSample& s : trace) {
    ASSERT_FALSE(s.gates_on);
    ASSERT_EQ(s.duty, 0);
    ASSERT_EQ(s.state, LoopState::kHolding);
  }
  EXPECT_EQ(d.plant().current_a(), 0.0);
  EXPECT_EQ(d.plant().dial_rad(), dial);
  EXPECT_EQ(d.loop().status().hold_corrections, 0u);
}

TEST(MotorDrive, WeakFrictionReengagesThePassiveHoldAndTheActiveHoldKeepsIt) {
  MotorDriveSpec s;
  s.plant.mechanics.coulomb_nm = 0.004;       // below the cable's torque at 90 deg (0.0067 N m) ...
  s.plant.mechanics.cable_nm_per_rad = 3e-3;  // ... of a stiffer cable than the default
  MotorDrive passive(s);
  const TurnMetrics m = measure_turn(passive, 90 * kDeg, 5.0, 0.0);
  ASSERT_TRUE(m.settled);
  // The cable pulls the dial out of the band when the gates go off; the loop brings it back, and
  // after passive_hold_retries tries holds actively.
  double worst = 0;
  for (int i = 0; i < 2.0 / passive.period_s(); ++i) {
    passive.step();
    worst = std::max(worst, std::abs(passive.plant().dial_rad() - 90 * kDeg));
  }
  const dsp::LoopStatus& st = passive.loop().status();
  EXPECT_EQ(st.hold_corrections, s.loop.passive_hold_retries);
  EXPECT_TRUE(st.hold_active);
  EXPECT_EQ(st.state, LoopState::kHolding);
  EXPECT_LE(worst, 15 * kArcsec);  // the drift before each re-engagement
  EXPECT_LE(std::abs(passive.plant().dial_rad() - 90 * kDeg), 5 * kArcsec);
  s.loop.hold_mode = dsp::HoldMode::kActive;
  MotorDrive active(s);
  const TurnMetrics a = measure_turn(active, 90 * kDeg, 5.0, 2.0);
  ASSERT_TRUE(a.settled);
  EXPECT_EQ(a.hold_corrections, 0u);
  EXPECT_LE(a.max_hold_error_rad, 5 * kArcsec);
}

// Runs a 180 deg turn, injects at 0.5 s, steps until the loop faults (or `max_s`).
struct Injected {
  MotorFault fault = MotorFault::kNone;
  double t0 = 0;            // the injection
  double detect_s = -1;     // firmware fault after the injection
  double gates_off_s = -1;  // last gate on after the injection
};

template <class Inject>
Injected inject(MotorDrive& d, Inject&& fn, double at_s = 0.5, double max_s = 3.0) {
  d.loop().turn_to(180 * kDeg);
  d.run_for(at_s);
  fn(d);
  const double t0 = d.time_s();
  Injected r;
  r.t0 = t0;
  const auto n = static_cast<int>(max_s / d.period_s());
  for (int i = 0; i < n && d.loop().status().state != LoopState::kFault; ++i) d.step();
  r.fault = d.loop().status().fault;
  r.detect_s = d.time_s() - d.period_s() - t0;  // the interrupt of the last period
  d.run_for(0.05);
  r.gates_off_s = d.last_gate_on_s() - t0;
  return r;
}

TEST(MotorDrive, JammedDialEndsInStall) {
  MotorDrive d{MotorDriveSpec{}};
  const Injected r = inject(d, [](MotorDrive& x) { x.plant().set_jammed(true); });
  EXPECT_EQ(r.fault, MotorFault::kStall);
  EXPECT_LE(r.gates_off_s, 0.25);
  EXPECT_GE(r.gates_off_s, d.spec().loop.stall_time_s);
  EXPECT_LT(d.trip_s(), 0.0);  // the duty limit keeps the stall current below the trip
  EXPECT_EQ(d.plant().current_a(), 0.0);
}

TEST(MotorDrive, BrokenEncoderWireDuringATurnEndsInEncoderFault) {
  MotorDrive d{MotorDriveSpec{}};
  const Injected r = inject(d, [](MotorDrive& x) { x.set_encoder_break(EncoderBreak::kSinOpen); });
  EXPECT_EQ(r.fault, MotorFault::kEncoder);
  EXPECT_LE(r.gates_off_s, 1e-3);
}

TEST(MotorDrive, EncoderConnectorOffDuringAHoldEndsInEncoderFault) {
  MotorDrive d{MotorDriveSpec{}};
  ASSERT_TRUE(measure_turn(d, 90 * kDeg, 5.0, 0.1).settled);
  d.set_encoder_break(EncoderBreak::kBothOpen);
  const double t0 = d.time_s();
  for (int i = 0; i < 10 && d.loop().status().state != LoopState::kFault; ++i) d.step();
  EXPECT_EQ(d.loop().status().fault, MotorFault::kEncoder);
  EXPECT_LE(d.time_s() - t0, 0.1e-3);  // the next conversion
  d.run_for(0.01);
  EXPECT_LT(d.last_gate_on_s(), t0);  // the gates were already off (passive hold) and stay off
}

TEST(MotorDrive, WindingShortEndsInOverCurrentWithTheGatesOffWithinFourClocks) {
  MotorDrive d{MotorDriveSpec{}};
  const Injected r = inject(d, [](MotorDrive& x) { x.plant().short_winding(0.05); });
  EXPECT_EQ(r.fault, MotorFault::kOverCurrent);
  ASSERT_GT(d.trip_s(), 0.0);
  const double off_after_trip = d.last_gate_on_s() - d.trip_s();
  EXPECT_GE(off_after_trip, 0.0);
  EXPECT_LE(off_after_trip, 4.0 / d.spec().clock_hz);
  EXPECT_TRUE(d.pwm_fault_latched());
  // The firmware sees the latched fault at its next interrupt.
  EXPECT_GE(r.t0 + r.detect_s, d.trip_s());
  EXPECT_LE(r.t0 + r.detect_s - d.trip_s(), d.period_s() + 1e-9);
}

TEST(MotorDrive, HungFirmwareIsCaughtByThePwmWatchdog) {
  MotorDrive d{MotorDriveSpec{}};
  d.loop().turn_to(180 * kDeg);
  d.run_for(0.5);
  const double last_write = d.time_s() - d.period_s();  // the last interrupt that ran
  d.set_firmware_halted(true);
  d.run_for(0.01);
  EXPECT_TRUE(d.pwm_watchdog());
  // cfg_watchdog = 4: four period starts without a write, the fifth trips and turns them off.
  EXPECT_LE(d.last_gate_on_s() - last_write, (d.spec().pwm_watchdog + 1) * d.period_s() + 1e-12);
  d.set_firmware_halted(false);  // it comes back: the first interrupt reports the watchdog
  d.step();
  EXPECT_EQ(d.loop().status().fault, MotorFault::kWatchdog);
}

TEST(MotorDrive, ATurnThatCannotSettleEndsInTimeoutBeforeThreeSeconds) {
  MotorDriveSpec s;
  s.loop.settle_band_rad = 0.0;
  MotorDrive d(s);
  const TurnMetrics m = measure_turn(d, 180 * kDeg, 5.0, 0.0);
  EXPECT_FALSE(m.settled);
  EXPECT_EQ(m.fault, MotorFault::kTimeout);
  EXPECT_LT(m.elapsed_s, 3.0);
  d.run_for(0.01);
  EXPECT_LE(d.last_gate_on_s(), d.time_s() - 0.01);
}

TEST(MotorDrive, RecoversAfterAFaultIsCleared) {
  MotorDrive d{MotorDriveSpec{}};
  const Injected r = inject(d, [](MotorDrive& x) { x.plant().set_jammed(true); });
  ASSERT_EQ(r.fault, MotorFault::kStall);
  d.plant().set_jammed(false);
  d.loop().clear_fault();
  d.run_for(0.01);
  ASSERT_EQ(d.loop().status().state, LoopState::kReleased);
  const TurnMetrics m = measure_turn(d, 180 * kDeg, 5.0, 0.2);
  EXPECT_TRUE(m.settled);
  EXPECT_LE(std::abs(m.final_error_rad), 5 * kArcsec);
}

TEST(MotorDrive, IsDeterministic) {
  std::vector<DriveSample> a, b;
  for (auto* t : {&a, &b}) {
    MotorDrive d{MotorDriveSpec{}};
    d.set_trace(t);
    measure_turn(d, 90 * kDeg, 5.0, 0.1);
  }
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].dial_rad, b[i].dial_rad) << i;
    ASSERT_EQ(a[i].duty, b[i].duty) << i;
  }
}

}  // namespace
}  // namespace nf::sim
