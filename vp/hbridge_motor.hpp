#pragma once
// The H-bridge, the turntable motor and the dial (the shared plant's motor, sim/plant.hpp), with
// the over-current comparator and the encoder's index mark.
//
// The gates are watched edge by edge (an SC_METHOD on their changes counts the time each leg spends
// high side on, low side on, or off); the plant is integrated on a fixed grid of `step_s` (50 us by
// default: one PWM period at 20 kHz, not aligned to it) under that window's averaged bridge voltage
// (sim::MotorPlant's model), so the drive is exact to the gate pattern's duty and dead time
// within each window. After each step the comparator's line (motor_fault_n, low while |i| is at or
// above the trip level; a trip inside a window shows at its end: at most one step late) and the
// index mark (a function of the dial angle) are updated. Between grid points catch_up() integrates
// the plant to the present (the sensors and the ADC call it before they read the plant), so the
// plant's motor time is the SystemC time whenever anything looks at the dial.

#include <cstdint>

#include <systemc>

#include "sim/plant.hpp"

namespace nf::vp {

class HBridgeMotor : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> ah{"ah"}, al{"al"}, bh{"bh"}, bl{"bl"};
  sc_core::sc_out<bool> fault_n{"fault_n"};
  sc_core::sc_out<bool> index{"index"};

  HBridgeMotor(sc_core::sc_module_name name, sim::Plant& plant, double step_s = 50e-6);
  SC_HAS_PROCESS(HBridgeMotor);

  std::uint64_t shoot_through_clocks() const { return shoot_through_; }
  std::uint64_t gate_edges() const { return gate_edges_; }
  // Fault injection: the comparator's line held low (a short) from now on, or released.
  void force_fault(bool on) { forced_ = on; }
  // The gates' window so far drives the plant up to the present.
  void catch_up();

 private:
  void on_gates();
  void step();
  void account(double until_s);

  sim::Plant& plant_;
  double step_s_;
  double last_s_ = 0;  // gates unchanged since
  bool a_h_ = false, a_l_ = false, b_h_ = false, b_l_ = false;
  sim::BridgeWindow window_{};
  std::uint64_t shoot_through_ = 0, gate_edges_ = 0;
  bool forced_ = false;
};

}  // namespace nf::vp
