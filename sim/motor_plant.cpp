#include "sim/motor_plant.hpp"

#include <cassert>
#include <cmath>

namespace nf::sim {

namespace {
double sgn(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }
}  // namespace

MotorPlant::MotorPlant(const MotorPlantSpec& spec, double dial_rad) : spec_(spec), eta_(dial_rad) {
  assert(spec.motor.resistance_ohm > 0 && spec.motor.inductance_h > 0 && spec.mechanics.inertia_kgm2 > 0);
  assert(spec.mechanics.coulomb_nm >= 0 && spec.mechanics.viscous_nm_per_radps >= 0 && spec.stage.supply_v > 0);
}

double MotorPlant::cable_torque_nm() const {
  const DialMechanicsSpec& m = spec_.mechanics;
  return m.cable_nm_per_rad * (eta_ - m.cable_zero_rad) + m.cable_offset_nm;
}

double MotorPlant::bridge_voltage(const BridgeWindow& w) const {
  const double n = static_cast<double>(w.clocks);
  const double vs = spec_.stage.supply_v;
  double dir = sgn(i_);
  if (dir == 0.0) {
    // No current yet: the diodes conduct the way the switched states drive it.
    const double driven = vs * (static_cast<double>(w.a.high) - static_cast<double>(w.b.high)) / n -
                          spec_.motor.back_emf_v_per_radps * w_;
    dir = sgn(driven);
  }
  const double va = vs * (static_cast<double>(w.a.high) + (dir < 0 ? static_cast<double>(w.a.off) : 0.0)) / n;
  const double vb = vs * (static_cast<double>(w.b.high) + (dir > 0 ? static_cast<double>(w.b.off) : 0.0)) / n;
  return va - vb;
}

void MotorPlant::substep(double v, bool open_bridge, double h) {
  const DcMotorSpec& m = spec_.motor;
  const DialMechanicsSpec& k = spec_.mechanics;
  const double r = m.resistance_ohm * r_scale_, l = m.inductance_h * r_scale_;
  const double emf = m.back_emf_v_per_radps * w_;
  // Current: exact for constant v and w over the substep; its mean over the substep drives the dial.
  const double tau = l / r;
  const double i0 = i_;
  double i1, i_mean;
  if (open_bridge && i0 == 0.0) {
    i1 = i_mean = 0.0;  // no path: the current stays zero
  } else {
    const double i_inf = (v - emf) / r;
    const double e = std::exp(-h / tau);
    i1 = i_inf + (i0 - i_inf) * e;
    i_mean = i_inf + (i0 - i_inf) * (1.0 - e) * tau / h;
    if (open_bridge && sgn(i1) != sgn(i0)) {
      // Through the diodes the current decays to zero and stops there (within this substep).
      const double t0 = tau * std::log((i0 - i_inf) / (0.0 - i_inf));
      i_mean = (i_inf * t0 + (i0 - i_inf) * (1.0 - std::exp(-t0 / tau)) * tau) / h;
      i1 = 0.0;
    }
  }
  i_ = i1;

  // Dial.
  if (jammed_) {
    w_ = 0.0;
    return;
  }
  const double drive = m.torque_constant_nm_per_a * i_mean - cable_torque_nm();
  const double w0 = w_;
  double w1;
  if (w0 == 0.0) {
    if (std::abs(drive) <= k.coulomb_nm) {
      w1 = 0.0;  // stuck
    } else {
      w1 = h * (drive - k.coulomb_nm * sgn(drive)) / k.inertia_kgm2;
    }
  } else {
    w1 = w0 + h * (drive - k.coulomb_nm * sgn(w0) - (k.viscous_nm_per_radps + extra_viscous_) * w0) / k.inertia_kgm2;
    if (sgn(w1) != sgn(w0))
      w1 = 0.0;  // the rate reached zero inside the substep: stop; the next
                 // substep decides whether the dial breaks away again
  }
  eta_ += 0.5 * h * (w0 + w1);
  w_ = w1;
}

double MotorPlant::advance(const BridgeWindow& w, double seconds, int substeps) {
  assert(substeps > 0 && seconds > 0 && w.clocks > 0);
  const bool open_bridge = w.a.off == w.clocks && w.b.off == w.clocks;
  const double h = seconds / substeps;
  const double trip = spec_.stage.trip_current_a;
  double crossed = -1.0;
  for (int s = 0; s < substeps; ++s) {
    const double v = open_bridge ? -spec_.stage.supply_v * sgn(i_) : bridge_voltage(w);
    const double i0 = i_;
    substep(v, open_bridge, h);
    if (crossed < 0 && std::abs(i0) < trip && std::abs(i_) >= trip) {
      // Solve |i(t)| = trip on the exponential of this substep.
      const DcMotorSpec& m = spec_.motor;
      const double r = m.resistance_ohm * r_scale_, tau = m.inductance_h / m.resistance_ohm;
      const double i_inf = (v - m.back_emf_v_per_radps * w_) / r;
      const double target = sgn(i_) * trip;
      double t = h;
      const double ratio = (target - i_inf) / (i0 - i_inf);
      if (ratio > 0.0 && ratio <= 1.0) t = std::min(h, -tau * std::log(ratio));
      crossed = s * h + t;
    } else if (crossed < 0 && std::abs(i0) >= trip) {
      crossed = s * h;
    }
  }
  return crossed;
}

}  // namespace nf::sim
