#include "vp/hbridge_motor.hpp"

#include <cmath>

#include "vp/top_pins.hpp"

namespace nf::vp {

HBridgeMotor::HBridgeMotor(sc_core::sc_module_name name, sim::Plant& plant, double step_s)
    : sc_module(name), plant_(plant), step_s_(step_s) {
  SC_METHOD(on_gates);
  sensitive << ah << al << bh << bl;
  dont_initialize();
  SC_THREAD(step);
}

void HBridgeMotor::account(double until_s) {
  const auto clocks = static_cast<std::uint32_t>(std::llround((until_s - last_s_) * kClockHz));
  auto leg = [&](nf::ref::pwm::LegCounts& c, bool h, bool l) {
    if (h && l) {
      shoot_through_ += clocks;  // never allowed (nf_pwm's contract); counted, taken as off
      c.off += clocks;
    } else if (h) {
      c.high += clocks;
    } else if (l) {
      c.low += clocks;
    } else {
      c.off += clocks;
    }
  };
  leg(window_.a, a_h_, a_l_);
  leg(window_.b, b_h_, b_l_);
  window_.clocks += clocks;
  last_s_ = until_s;
}

void HBridgeMotor::on_gates() {
  account(sc_core::sc_time_stamp().to_seconds());
  a_h_ = ah.read();
  a_l_ = al.read();
  b_h_ = bh.read();
  b_l_ = bl.read();
  ++gate_edges_;
}

void HBridgeMotor::catch_up() {
  const double now = sc_core::sc_time_stamp().to_seconds();
  if (now <= plant_.motor_time_s()) return;
  account(now);
  plant_.drive(window_, now);
  window_ = {};
}

void HBridgeMotor::step() {
  fault_n.write(true);
  index.write(plant_.encoder_index(0.0));
  for (std::uint64_t k = 1;; ++k) {
    const double at = static_cast<double>(k) * step_s_;
    sc_core::wait(sc_core::sc_time(at - sc_core::sc_time_stamp().to_seconds(), sc_core::SC_SEC));
    catch_up();
    fault_n.write(!(forced_ || plant_.over_current()));
    index.write(plant_.encoder_index(plant_.motor_time_s()));
  }
}

}  // namespace nf::vp
