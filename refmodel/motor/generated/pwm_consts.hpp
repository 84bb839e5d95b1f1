#pragma once
// Generated from refmodel/motor/pwm_consts.json by scripts/gen_consts.py: do not edit
// (change the json, then cmake --build --preset ci --target consts_files).
// The constants of the motor PWM generator nf_pwm (docs/motor.md explains them): the refmodel and,
// through it, the HLS kernel take them from here, and the RTL reads the same numbers from the
// package nf_pwm_pkg (rtl/motor/generated/nf_pwm_pkg.sv).

#include <cstdint>

namespace nf::ref::pwm {

struct Consts {
  // cfg_top_i: half the period in clocks
  static constexpr int kTopBits = 16;
  // duty_i: signed, -top..+top (clamped beyond)
  static constexpr int kDutyBits = 16;
  // cfg_deadtime_i: clocks with both switches of a leg off
  static constexpr int kDeadtimeBits = 8;
  // cfg_watchdog_i: periods without a duty write (0: off)
  static constexpr int kWatchdogBits = 8;
  // cfg_top_i below this is taken as this (a period of 2 clocks): the counter needs top >= 1.
  static constexpr std::uint16_t kMinTop = 1;
  // Dead time actually enforced: max(cfg_deadtime_i, min_deadtime). One clock with both switches
  // off is the least the gate driver can be given; 0 would switch high to low in one edge.
  static constexpr int kMinDeadtime = 1;
  // One leg's switch state as the gate registers hold it (bit 0 the high-side gate, bit 1 the low
  // side): both off.
  static constexpr std::uint8_t kLegOff = 0;
  // High side on.
  static constexpr std::uint8_t kLegHigh = 1;
  // Low side on.
  static constexpr std::uint8_t kLegLow = 2;
};

}  // namespace nf::ref::pwm
