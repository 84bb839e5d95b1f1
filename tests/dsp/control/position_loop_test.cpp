// The position loop's logic on a small ideal plant of this test's own (inertia and viscous
// friction driven through the nominal motor constants, the encoder a plain quantizer): the turn's
// states, settling, the passive and active hold, the commands, every named fault with the gates
// off in the same update, fault clearing, anti-windup, the output limits and the dead-time
// compensation. The loop on the full plant model (friction, cable, H-bridge, encoder signals) is
// tested in tests/sim/motor_drive_test.cpp.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "dsp/control/position_loop.hpp"

namespace nf::dsp {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kArcsec = kDeg / 3600.0;

// J w' = Kt / R (V - Ke w) - b w, V from the duty with the dead time taken off (what nf_pwm does
// for current flowing the way the duty drives it); position quantized to encoder counts.
class IdealPlant {
 public:
  explicit IdealPlant(const PositionLoopSpec& s) : s_(s) {}
  LoopInput input() const {
    LoopInput in;
    in.encoder_position = static_cast<std::int32_t>(std::llround(angle / encoder_.count_rad()));
    in.encoder_fault = encoder_fault;
    in.pwm_fault = pwm_fault;
    in.pwm_watchdog = pwm_watchdog;
    return in;
  }
  void apply(const LoopOutput& out) {
    const double dt = 1.0 / s_.rate_hz;
    double volts = 0;
    if (out.enable && out.duty != 0) {
      const double eff = std::max(0.0, std::abs(out.duty) - 0.5 * s_.deadtime_clocks) * (out.duty > 0 ? 1 : -1);
      volts = s_.supply_v * eff / s_.pwm_top;
    }
    last_enable = out.enable;
    if (frozen) return;
    const double torque = s_.torque_constant_nm_per_a / s_.resistance_ohm * (volts - s_.back_emf_v_per_radps * rate) -
                          s_.viscous_nm_per_radps * rate;
    rate += dt * torque / s_.inertia_kgm2;
    angle += dt * rate;
  }
  double angle = 0, rate = 0;
  bool frozen = false, encoder_fault = false, pwm_fault = false, pwm_watchdog = false, last_enable = false;

 private:
  PositionLoopSpec s_;
  EncoderAngle encoder_;
};

struct Rig {
  explicit Rig(const PositionLoopSpec& s = {}) : spec(s), loop(s), plant(s) {}
  LoopOutput step() {
    const LoopOutput out = loop.update(plant.input());
    plant.apply(out);
    return out;
  }
  // Steps until `pred` or `max_s`; returns the time stepped.
  template <class Pred>
  double until(Pred pred, double max_s) {
    const int n = static_cast<int>(max_s * spec.rate_hz);
    for (int i = 0; i < n; ++i) {
      step();
      if (pred()) return (i + 1) / spec.rate_hz;
    }
    return -1;
  }
  double settle(double max_s = 5) {
    return until([&] { return loop.status().state == LoopState::kHolding || loop.status().state == LoopState::kFault; },
                 max_s);
  }
  PositionLoopSpec spec;
  PositionLoop loop;
  IdealPlant plant;
};

TEST(PositionLoop, StartsReleasedWithTheGatesOff) {
  Rig r;
  for (int i = 0; i < 100; ++i) {
    const LoopOutput out = r.step();
    ASSERT_FALSE(out.enable);
    ASSERT_EQ(out.duty, 0);
  }
  EXPECT_EQ(r.loop.status().state, LoopState::kReleased);
  EXPECT_EQ(r.loop.status().updates, 100u);
}

TEST(PositionLoop, TurnMovesSettlesAndHoldsWithTheGatesOff) {
  Rig r;
  r.step();
  ASSERT_TRUE(r.loop.turn_to(90 * kDeg));
  r.step();
  EXPECT_EQ(r.loop.status().state, LoopState::kMoving);
  EXPECT_TRUE(r.plant.last_enable);
  const double duration = r.loop.profile().duration_s();
  EXPECT_NEAR(duration, 2.0 / 3.0 + 50.0 / 120.0, 1e-9);
  const double t = r.settle();
  ASSERT_GT(t, 0);
  ASSERT_EQ(r.loop.status().state, LoopState::kHolding);
  EXPECT_EQ(r.loop.status().fault, MotorFault::kNone);
  // Settled means the band held for settle_hold_s, after the profile's end.
  EXPECT_GE(r.loop.status().turn_s, duration + r.spec.settle_hold_s - 1e-9);
  EXPECT_LT(r.loop.status().turn_s, duration + 0.3);
  EXPECT_LE(std::abs(r.plant.angle - 90 * kDeg), r.spec.settle_band_rad + 1 * kArcsec);
  // Passive hold: the gates are off from the settling update on, and stay off.
  EXPECT_FALSE(r.plant.last_enable);
  for (int i = 0; i < 2000; ++i) {
    const LoopOutput out = r.step();
    ASSERT_FALSE(out.enable);
    ASSERT_EQ(out.duty, 0);
  }
  EXPECT_TRUE(r.loop.settled());
}

TEST(PositionLoop, PassiveHoldReengagesWhenTheDialDrifts) {
  Rig r;
  r.step();
  r.loop.turn_to(10 * kDeg);
  ASSERT_GT(r.settle(), 0);
  r.plant.angle += 6 * kArcsec;  // pushed past the 4" hold band
  r.step();
  EXPECT_EQ(r.loop.status().state, LoopState::kSettling);
  EXPECT_EQ(r.loop.status().hold_corrections, 1u);
  EXPECT_TRUE(r.plant.last_enable);
  ASSERT_GT(r.settle(), 0);
  EXPECT_EQ(r.loop.status().state, LoopState::kHolding);
  EXPECT_NEAR(r.plant.angle, 10 * kDeg, r.spec.settle_band_rad + 0.5 * kArcsec);
  // Inside the band: no correction.
  r.plant.angle += 2 * kArcsec;
  for (int i = 0; i < 100; ++i) r.step();
  EXPECT_EQ(r.loop.status().hold_corrections, 1u);
  EXPECT_EQ(r.loop.status().state, LoopState::kHolding);
}

TEST(PositionLoop, ActiveHoldKeepsTheLoopOn) {
  PositionLoopSpec s;
  s.hold_mode = HoldMode::kActive;
  Rig r(s);
  r.step();
  r.loop.turn_to(-20 * kDeg);
  ASSERT_GT(r.settle(), 0);
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(r.step().enable);
  r.plant.angle += 30 * kArcsec;  // a push: the loop brings it back
  for (int i = 0; i < 10000; ++i) r.step();
  EXPECT_NEAR(r.plant.angle, -20 * kDeg, 2 * kArcsec);
  EXPECT_EQ(r.loop.status().state, LoopState::kHolding);
}

TEST(PositionLoop, TurnByIsRelativeToTheTargetAndHoldToWhereTheDialIs) {
  Rig r;
  r.step();
  r.loop.turn_by(45 * kDeg);  // released: from the measured angle (0)
  r.step();
  EXPECT_DOUBLE_EQ(r.loop.status().target_rad, 45 * kDeg);
  ASSERT_GT(r.settle(), 0);
  r.loop.turn_by(-15 * kDeg);  // from the target, not from where the dial stopped
  r.step();
  EXPECT_DOUBLE_EQ(r.loop.status().target_rad, 30 * kDeg);
  ASSERT_GT(r.settle(), 0);
  r.loop.release();
  r.step();
  EXPECT_EQ(r.loop.status().state, LoopState::kReleased);
  r.plant.angle = 33 * kDeg;
  r.loop.hold();
  r.step();
  EXPECT_EQ(r.loop.status().state, LoopState::kSettling);
  EXPECT_NEAR(r.loop.status().target_rad, 33 * kDeg, 1e-6);
  ASSERT_GT(r.settle(), 0);
}

TEST(PositionLoop, ReleaseTurnsTheGatesOffAtOnce) {
  Rig r;
  r.step();
  r.loop.turn_to(180 * kDeg);
  for (int i = 0; i < 5000; ++i) r.step();
  ASSERT_TRUE(r.plant.last_enable);
  r.loop.release();
  const LoopOutput out = r.step();
  EXPECT_FALSE(out.enable);
  EXPECT_EQ(out.duty, 0);
  EXPECT_EQ(r.loop.status().state, LoopState::kReleased);
}

TEST(PositionLoop, ANewTurnDuringATurnContinuesFromTheReference) {
  Rig r;
  r.step();
  r.loop.turn_to(180 * kDeg);
  for (int i = 0; i < 10000; ++i) r.step();  // 0.5 s: cruising at 120 deg/s
  const double ref_before = r.loop.status().reference_rad;
  r.loop.turn_to(-30 * kDeg);
  r.step();
  // The reference moves on by one step of the rate it had, no jump.
  EXPECT_NEAR(r.loop.status().reference_rad - ref_before, 120 * kDeg / r.spec.rate_hz, 1e-5);
  ASSERT_GT(r.settle(), 0);
  EXPECT_NEAR(r.plant.angle, -30 * kDeg, 3 * kArcsec);
}

TEST(PositionLoop, StallFaultWhenSaturatedWithoutMotion) {
  Rig r;
  r.step();
  r.plant.frozen = true;  // a jammed dial
  r.loop.turn_to(90 * kDeg);
  const double t = r.until([&] { return r.loop.status().state == LoopState::kFault; }, 2.0);
  EXPECT_EQ(r.loop.status().fault, MotorFault::kStall);
  // The following error saturates the output within a few ms; then stall_time_s.
  EXPECT_GE(t, r.spec.stall_time_s);
  EXPECT_LE(t, r.spec.stall_time_s + 0.05);
  EXPECT_FALSE(r.plant.last_enable);  // off in the update that declared it
  // Refused until cleared.
  EXPECT_FALSE(r.loop.turn_to(0.0));
  EXPECT_FALSE(r.loop.hold());
  for (int i = 0; i < 100; ++i) ASSERT_FALSE(r.step().enable);
  r.loop.clear_fault();
  const LoopOutput out = r.step();
  EXPECT_TRUE(out.fault_clear);
  EXPECT_TRUE(out.encoder_clear);
  EXPECT_FALSE(r.step().fault_clear);  // one update long
  EXPECT_EQ(r.loop.status().state, LoopState::kReleased);
  EXPECT_EQ(r.loop.status().fault, MotorFault::kNone);
  r.plant.frozen = false;
  EXPECT_TRUE(r.loop.turn_to(10 * kDeg));
  ASSERT_GT(r.settle(), 0);
  EXPECT_EQ(r.loop.status().state, LoopState::kHolding);
}

TEST(PositionLoop, TimeoutFaultWhenItCannotSettle) {
  PositionLoopSpec s;
  s.settle_band_rad = 0.0;  // nothing settles into an empty band
  Rig r(s);
  r.step();
  r.loop.turn_to(30 * kDeg);
  const double duration = MotionProfile(0, 0, 30 * kDeg, s.limits).duration_s();
  const double t = r.until([&] { return r.loop.status().state == LoopState::kFault; }, 5.0);
  EXPECT_EQ(r.loop.status().fault, MotorFault::kTimeout);
  EXPECT_NEAR(t, duration + s.settle_timeout_s, 2.0 / s.rate_hz);
  EXPECT_FALSE(r.plant.last_enable);
}

TEST(PositionLoop, FlagFaultsTurnTheGatesOffInTheSameUpdate) {
  struct Case {
    MotorFault fault;
    void (*set)(IdealPlant&);
  };
  const Case cases[] = {
      {MotorFault::kEncoder, [](IdealPlant& p) { p.encoder_fault = true; }},
      {MotorFault::kOverCurrent, [](IdealPlant& p) { p.pwm_fault = true; }},
      {MotorFault::kWatchdog, [](IdealPlant& p) { p.pwm_watchdog = true; }},
  };
  for (const Case& c : cases) {
    Rig r;
    r.step();
    r.loop.turn_to(90 * kDeg);
    for (int i = 0; i < 4000; ++i) ASSERT_TRUE(r.step().enable || i == 0);
    c.set(r.plant);
    const LoopOutput out = r.step();
    EXPECT_FALSE(out.enable) << to_string(c.fault);
    EXPECT_EQ(out.duty, 0);
    EXPECT_EQ(r.loop.status().state, LoopState::kFault);
    EXPECT_EQ(r.loop.status().fault, c.fault) << to_string(r.loop.status().fault);
  }
  // Also while released: a broken encoder is a fault whatever the loop does.
  Rig r;
  r.step();
  r.plant.encoder_fault = true;
  r.step();
  EXPECT_EQ(r.loop.status().fault, MotorFault::kEncoder);
}

TEST(PositionLoop, AClearIgnoresTheFlagsReadWithItOnly) {
  Rig r;
  r.step();
  r.plant.pwm_fault = true;
  r.step();
  ASSERT_EQ(r.loop.status().fault, MotorFault::kOverCurrent);
  r.loop.clear_fault();
  EXPECT_TRUE(r.step().fault_clear);  // the flag read now predates the clear
  EXPECT_EQ(r.loop.status().state, LoopState::kReleased);
  r.step();  // still set after the clear: the line is still low, a fault again
  EXPECT_EQ(r.loop.status().fault, MotorFault::kOverCurrent);
  r.loop.clear_fault();
  r.step();
  r.plant.pwm_fault = false;
  r.step();
  EXPECT_EQ(r.loop.status().state, LoopState::kReleased);
}

TEST(PositionLoop, AntiWindupBoundsTheIntegratorWhileSaturated) {
  Rig r;
  r.step();
  r.plant.frozen = true;
  r.loop.turn_to(20 * kDeg);
  double peak_integral = 0;
  for (int i = 0; i < static_cast<int>(0.15 * r.spec.rate_hz); ++i) {  // held, below the stall time
    const LoopOutput out = r.step();
    ASSERT_LE(std::abs(out.duty), r.spec.duty_limit * r.spec.pwm_top + 0.5);
    peak_integral = std::max(peak_integral, std::abs(r.loop.status().integral_nm));
  }
  EXPECT_LE(peak_integral, r.spec.integral_limit_nm + 1e-12);
  // Saturated toward the error: the integrator does not grow.
  const double held = r.loop.status().integral_nm;
  for (int i = 0; i < 200; ++i) r.step();
  EXPECT_EQ(r.loop.status().integral_nm, held);
  r.plant.frozen = false;
  ASSERT_GT(r.settle(), 0);
  EXPECT_EQ(r.loop.status().state, LoopState::kHolding);
}

TEST(PositionLoop, DeadTimeCompensationAndLimits) {
  PositionLoopSpec s;
  s.integral_hz = 0.0;
  s.bandwidth_hz = 1.0;  // a tiny torque from a tiny error
  Rig r(s);
  r.step();
  r.loop.hold();
  r.plant.frozen = true;
  r.plant.angle = -1 * kArcsec;  // the dial 1" below the target (0)
  r.step();
  const LoopOutput out = r.step();
  // The PID's few counts plus half the dead time.
  EXPECT_GE(out.duty, s.deadtime_clocks / 2);
  EXPECT_LE(out.duty, s.deadtime_clocks / 2 + 2);
  r.plant.angle = +1 * kArcsec;
  r.step();
  const LoopOutput neg = r.step();
  EXPECT_LE(neg.duty, -s.deadtime_clocks / 2);
  // A large error: the limit.
  r.plant.angle = 30 * kDeg;
  for (int i = 0; i < 3; ++i) r.step();
  EXPECT_EQ(r.step().duty, -static_cast<int>(s.duty_limit * s.pwm_top));
}

TEST(PositionLoop, CommandsBeforeTheFirstUpdateAreTakenByIt) {
  Rig r;
  r.loop.turn_to(5 * kDeg);
  r.step();
  EXPECT_EQ(r.loop.status().state, LoopState::kMoving);
  ASSERT_GT(r.settle(), 0);
}

TEST(PositionLoop, Names) {
  EXPECT_STREQ(to_string(MotorFault::kStall), "stall");
  EXPECT_STREQ(to_string(MotorFault::kTimeout), "timeout");
  EXPECT_STREQ(to_string(MotorFault::kEncoder), "encoder");
  EXPECT_STREQ(to_string(MotorFault::kOverCurrent), "over-current");
  EXPECT_STREQ(to_string(MotorFault::kWatchdog), "watchdog");
  EXPECT_STREQ(to_string(LoopState::kHolding), "holding");
}

}  // namespace
}  // namespace nf::dsp
