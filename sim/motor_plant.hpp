#pragma once
// The turntable drive's physics: a brushed DC motor on the dial shaft (direct drive), the dial's
// inertia, Coulomb and viscous friction, the cable's torque, and the H-bridge that nf_pwm's gates
// switch, with its over-current comparator.
//
//   L di/dt = v - R i - Ke w                  motor winding (v: bridge output, w: dial rate)
//   J dw/dt = Kt i - Tc sgn(w) - b w - Tcable  dial; at rest (w = 0) it stays at rest while
//   Tcable  = k (eta - eta0) + T0             |Kt i - Tcable| <= Tc (stiction = Coulomb level)
//
// H-bridge, averaged over a window of the gate pattern (a PWM period, or the part of one before
// and after a turn-off): a leg's output is the supply while its high side is on, 0 while its low
// side is on, and while both are off (dead time, or turned off) whatever its diode conducts: the
// low-side diode (0 V) for current flowing out of the leg, the high-side one (supply) for current
// flowing in. With current i > 0 from leg A through the motor into leg B:
//   v = Vs (fA_high + fA_off [i < 0]) - Vs (fB_high + fB_off [i > 0]),
// f the fractions of the window. So dead time lowers |v| on the switching leg by D / (2 top) of the
// supply when the current flows the way the duty drives it (the usual dead-time effect), raises it
// when the current is driven backwards. Both legs off for the whole window (the bridge turned
// off): v = -Vs sgn(i), the current returns to the supply through the diodes until it is zero and
// stays zero (the dial's back-EMF is far below the supply).
// Integration: the window in substeps; the current exactly (exponential) for the substep's
// constant v and w, the dial by the trapezoid rule on w with the stick test at each substep.
// Over-current comparator: |i| >= trip_current_a pulls nf_pwm's fault_ni low; the crossing time
// inside a substep is solved from the exponential.

#include <cstdint>

#include "refmodel/motor/pwm.hpp"

namespace nf::sim {

struct DcMotorSpec {
  double resistance_ohm = 4.0;
  double inductance_h = 2.5e-3;
  double torque_constant_nm_per_a = 0.1;
  double back_emf_v_per_radps = 0.1;  // equal to Kt in SI for an ideal motor; spread separately
};

struct DialMechanicsSpec {
  double inertia_kgm2 = 2.5e-3;  // dial, gyro, slip ring
  double coulomb_nm = 0.03;      // bearings, brushes, slip ring: also the stiction level
  double viscous_nm_per_radps = 2e-3;
  // The cable's spring: a clock-spring cable soft enough for the passive hold over +-3.5 turns (the
  // dial rests anywhere in its first turn; the home may add 1.2 turns, a plan one more).
  double cable_nm_per_rad = 1e-3;
  double cable_zero_rad = 0.0;    // dial angle where the spring is relaxed
  double cable_offset_nm = 2e-3;  // T0: a constant twist of the cable
};

struct PowerStageSpec {
  double supply_v = 24.0;
  double trip_current_a = 5.0;  // over-current comparator threshold on |i|
};

struct MotorPlantSpec {
  DcMotorSpec motor;
  DialMechanicsSpec mechanics;
  PowerStageSpec stage;
};

// The gate pattern's averages over a window.
struct BridgeWindow {
  nf::ref::pwm::LegCounts a, b;
  std::uint32_t clocks = 0;
};

class MotorPlant {
 public:
  explicit MotorPlant(const MotorPlantSpec& spec, double dial_rad = 0.0);

  // Integrates `seconds` under the window's average bridge voltage, in `substeps` steps. Returns
  // the time into the interval at which |i| first reached the trip level (the comparator's output
  // falling), or a negative value when it did not.
  double advance(const BridgeWindow& w, double seconds, int substeps);

  // The bridge voltage of a window for the present current.
  double bridge_voltage(const BridgeWindow& w) const;

  double dial_rad() const { return eta_; }
  double rate_radps() const { return w_; }
  double current_a() const { return i_; }
  bool at_rest() const { return w_ == 0.0; }
  bool over_current() const { return i_ >= spec_.stage.trip_current_a || -i_ >= spec_.stage.trip_current_a; }
  // Torques now (N m): motor, cable.
  double motor_torque_nm() const { return spec_.motor.torque_constant_nm_per_a * i_; }
  double cable_torque_nm() const;

  // Fault injection: a jammed dial (held at rest, whatever the torque); a winding short (the
  // resistance and inductance scaled by `factor`, e.g. 0.05).
  void set_jammed(bool jammed) { jammed_ = jammed; }
  void short_winding(double factor) { r_scale_ = factor; }
  // A dragging bearing: viscous torque added to the dial's own (N m per rad/s).
  void add_drag(double nm_per_radps) { extra_viscous_ += nm_per_radps; }

  const MotorPlantSpec& spec() const { return spec_; }

 private:
  void substep(double v, bool open_bridge, double h);

  MotorPlantSpec spec_;
  double eta_ = 0, w_ = 0, i_ = 0;
  bool jammed_ = false;
  double r_scale_ = 1.0;
  double extra_viscous_ = 0.0;
};

}  // namespace nf::sim
