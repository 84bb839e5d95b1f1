#pragma once
// Widths and constants of the motor PWM generator nf_pwm. The numbers the RTL uses too are in
// refmodel/motor/pwm_consts.json, from which scripts/gen_consts.py writes Consts
// (generated/pwm_consts.hpp, inherited here) and the RTL's package nf_pwm_pkg
// (rtl/motor/generated/nf_pwm_pkg.sv); the refmodel and the HLS kernel (hls/pwm) take them from
// Traits. docs/motor.md explains them.

#include <cstdint>

#include "refmodel/motor/generated/pwm_consts.hpp"

namespace nf::ref::pwm {

struct Traits : Consts {
  // f_pwm = f_clk / (2 top): 20 kHz at 100 MHz.
  static constexpr double kClockHz = 100e6;
  static constexpr std::uint16_t kDefaultTop = 2500;

  // fault_ni passes nf_sync2 (two flops); the gate registers are the third. fault_ni low at the
  // input of clock edge k: every gate is off after edge k + 2, i.e. within 3 clocks of the first
  // edge that samples the line low, within 4 clocks of the line falling.
  static constexpr int kFaultSyncStages = 2;
  static constexpr int kFaultToGatesOff = kFaultSyncStages + 1;
};

// One leg's switch state, as the gate registers hold it: bit 0 the high-side gate, bit 1 the low
// side. The only transitions are to and from kOff, so one gate changes per edge.
enum class LegState : std::uint8_t { kOff = Consts::kLegOff, kHigh = Consts::kLegHigh, kLow = Consts::kLegLow };

}  // namespace nf::ref::pwm
