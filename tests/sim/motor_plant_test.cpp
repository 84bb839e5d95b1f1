// The drive's plant against closed forms: the winding's step response, the steady speed of the
// motor against friction, stiction, the cable, the H-bridge's average with the dead-time effect
// (on nf_pwm's own period patterns), the open bridge's diode decay, and the over-current crossing.

#include <gtest/gtest.h>

#include <cmath>

#include "refmodel/motor/pwm.hpp"
#include "sim/motor_plant.hpp"

namespace nf::sim {
namespace {

namespace pwm = nf::ref::pwm;

constexpr double kPeriod = 50e-6;

// A window with leg A high for fraction `f` of N clocks (low otherwise) and leg B low: v = f Vs.
BridgeWindow forward(double f, std::uint32_t n = 5000) {
  BridgeWindow w;
  w.clocks = n;
  w.a.high = static_cast<std::uint32_t>(std::lround(f * n));
  w.a.low = n - w.a.high;
  w.b.low = n;
  return w;
}

BridgeWindow all_off(std::uint32_t n = 5000) {
  BridgeWindow w;
  w.clocks = n;
  w.a.off = w.b.off = n;
  return w;
}

MotorPlantSpec frictionless() {
  MotorPlantSpec s;
  s.mechanics.coulomb_nm = 0;
  s.mechanics.viscous_nm_per_radps = 0;
  s.mechanics.cable_nm_per_rad = 0;
  s.mechanics.cable_offset_nm = 0;
  return s;
}

TEST(MotorPlant, WindingStepResponseIsExact) {
  MotorPlant p(frictionless());
  p.set_jammed(true);
  const DcMotorSpec& m = p.spec().motor;
  const double vs = p.spec().stage.supply_v;
  for (int k = 1; k <= 40; ++k) {
    p.advance(forward(0.25), kPeriod, 10);
    const double t = k * kPeriod;
    const double want = 0.25 * vs / m.resistance_ohm * (1 - std::exp(-t * m.resistance_ohm / m.inductance_h));
    ASSERT_NEAR(p.current_a(), want, 1e-12) << k;
  }
  EXPECT_EQ(p.dial_rad(), 0.0);
}

TEST(MotorPlant, SteadySpeedBalancesTheFriction) {
  MotorPlantSpec s;
  s.mechanics.cable_nm_per_rad = 0;
  s.mechanics.cable_offset_nm = 0;
  MotorPlant p(s);
  const double f = 0.3;
  for (int k = 0; k < 10000; ++k) p.advance(forward(f), 1e-3, 20);  // 10 s: 18 mechanical time constants
  // V = R i + Ke w, Kt i = Tc + b w.
  const DcMotorSpec& m = s.motor;
  const double v = f * s.stage.supply_v;
  const double w =
      (m.torque_constant_nm_per_a * v / m.resistance_ohm - s.mechanics.coulomb_nm) /
      (s.mechanics.viscous_nm_per_radps + m.torque_constant_nm_per_a * m.back_emf_v_per_radps / m.resistance_ohm);
  EXPECT_NEAR(p.rate_radps(), w, 1e-6 * w);
  EXPECT_NEAR(p.current_a(), (v - m.back_emf_v_per_radps * w) / m.resistance_ohm, 1e-6);
}

TEST(MotorPlant, StictionHoldsBelowTheCoulombLevelAndBreaksAwayAbove) {
  MotorPlantSpec s;
  s.mechanics.cable_nm_per_rad = 0;
  s.mechanics.cable_offset_nm = 0;
  const DcMotorSpec& m = s.motor;
  // Steady current i = V / R (at rest): torque 0.9 and 1.1 of Coulomb.
  for (const double ratio : {0.9, 1.1}) {
    MotorPlant p(s);
    const double f = ratio * s.mechanics.coulomb_nm / m.torque_constant_nm_per_a * m.resistance_ohm / s.stage.supply_v;
    for (int k = 0; k < 0.05 / kPeriod; ++k) p.advance(forward(f, 1000000), kPeriod, 10);
    if (ratio < 1) {
      EXPECT_EQ(p.dial_rad(), 0.0);
      EXPECT_TRUE(p.at_rest());
    } else {
      EXPECT_GT(p.rate_radps(), 0.0);
      // After 50 ms (>> L/R) the net torque is ~0.1 Tc minus what the speed costs: rate ~ 0.1 Tc t / J.
      EXPECT_NEAR(p.rate_radps(), 0.1 * s.mechanics.coulomb_nm * 0.05 / s.mechanics.inertia_kgm2, 0.2);
    }
  }
}

TEST(MotorPlant, TheCableTurnsTheDialOnlyWhereItBeatsTheFriction) {
  MotorPlantSpec s;
  s.mechanics.coulomb_nm = 0.01;
  s.mechanics.cable_nm_per_rad = 0.01;
  s.mechanics.cable_offset_nm = 0;
  // At 0.5 rad the cable's 0.005 N m is below the friction: the dial stays.
  MotorPlant held(s, 0.5);
  for (int k = 0; k < 0.2 / kPeriod; ++k) held.advance(all_off(), kPeriod, 10);
  EXPECT_EQ(held.dial_rad(), 0.5);
  // At 3 rad (0.03 N m) it turns back toward the cable's zero and sticks where |k eta| <= Tc.
  MotorPlant pulled(s, 3.0);
  for (int k = 0; k < 5.0 / kPeriod; ++k) pulled.advance(all_off(), kPeriod, 10);
  EXPECT_TRUE(pulled.at_rest());
  EXPECT_LT(pulled.dial_rad(), 3.0 - 0.5);
  EXPECT_LE(std::abs(pulled.cable_torque_nm()), s.mechanics.coulomb_nm + 1e-12);
}

TEST(MotorPlant, BridgeAverageHasTheDeadTimeEffect) {
  const int top = 2500, dead = 50;
  for (const int duty : {400, -400, 1200, -2000}) {
    pwm::PwmPeriod per;
    per.run(static_cast<std::int16_t>(duty), top, dead);
    const pwm::PeriodPattern pat = per.run(static_cast<std::int16_t>(duty), top, dead);
    BridgeWindow w{pwm::counts(pat.a, 0, pat.clocks), pwm::counts(pat.b, 0, pat.clocks), pat.clocks};
    MotorPlantSpec s = frictionless();
    MotorPlant p(s);
    p.set_jammed(true);
    // Drive the current the way the duty pushes (i has the sign of the duty) ...
    for (int k = 0; k < 100; ++k) p.advance(forward(duty > 0 ? 0.1 : 0.0), kPeriod, 1);
    if (duty < 0) {
      BridgeWindow rev;
      rev.clocks = 5000;
      rev.a.low = 5000;
      rev.b.high = 500;
      rev.b.low = 4500;
      for (int k = 0; k < 100; ++k) p.advance(rev, kPeriod, 1);
    }
    const double vs = s.stage.supply_v;
    const double sgn = duty > 0 ? 1.0 : -1.0;
    ASSERT_EQ(p.current_a() > 0, duty > 0);
    // ... then the dead time costs D / (2 top) of the supply.
    EXPECT_NEAR(p.bridge_voltage(w), vs * (2.0 * duty - sgn * dead) / (2.0 * top), 1e-12) << duty;
  }
  // Against the duty (regeneration), the dead time adds instead.
  pwm::PwmPeriod per;
  per.run(800, top, dead);
  const pwm::PeriodPattern pat = per.run(800, top, dead);
  BridgeWindow w{pwm::counts(pat.a, 0, pat.clocks), pwm::counts(pat.b, 0, pat.clocks), pat.clocks};
  MotorPlant p(frictionless());
  p.set_jammed(true);
  BridgeWindow rev;
  rev.clocks = 5000;
  rev.a.low = 5000;
  rev.b.high = 500;
  rev.b.low = 4500;
  for (int k = 0; k < 100; ++k) p.advance(rev, kPeriod, 1);
  ASSERT_LT(p.current_a(), 0.0);
  EXPECT_NEAR(p.bridge_voltage(w), 24.0 * (2.0 * 800 + dead) / (2.0 * top), 1e-12);
}

TEST(MotorPlant, OpenBridgeReturnsTheCurrentToZeroAndKeepsItThere) {
  MotorPlant p(frictionless());
  p.set_jammed(true);
  for (int k = 0; k < 200; ++k) p.advance(forward(0.5), kPeriod, 10);
  const double i0 = p.current_a();
  ASSERT_GT(i0, 2.0);
  const DcMotorSpec& m = p.spec().motor;
  // L di/dt = -Vs - R i: zero after tau ln(1 + R i0 / Vs).
  const double tau = m.inductance_h / m.resistance_ohm;
  const double t_zero = tau * std::log(1 + m.resistance_ohm * i0 / p.spec().stage.supply_v);
  double t = 0;
  while (p.current_a() > 0 && t < 0.01) {
    p.advance(all_off(50), 0.5e-6, 1);
    t += 0.5e-6;
  }
  EXPECT_NEAR(t, t_zero, 0.6e-6);
  for (int k = 0; k < 100; ++k) p.advance(all_off(), kPeriod, 10);
  EXPECT_EQ(p.current_a(), 0.0);
}

TEST(MotorPlant, OverCurrentCrossingIsSolvedInsideTheSubstep) {
  MotorPlantSpec s = frictionless();
  s.stage.trip_current_a = 3.0;
  MotorPlant p(s);
  p.set_jammed(true);
  const DcMotorSpec& m = s.motor;
  // Full supply: i = Vs / R (1 - exp(-t / tau)) reaches 3 A at -tau ln(1 - 3 R / Vs).
  const double tau = m.inductance_h / m.resistance_ohm;
  const double want = -tau * std::log(1 - 3.0 * m.resistance_ohm / s.stage.supply_v);
  double t = 0, crossed = -1;
  while (crossed < 0 && t < 0.1) {
    const double c = p.advance(forward(1.0), kPeriod, 10);
    if (c >= 0) crossed = t + c;
    t += kPeriod;
  }
  EXPECT_NEAR(crossed, want, 1e-9);
  EXPECT_TRUE(p.over_current());
}

}  // namespace
}  // namespace nf::sim
