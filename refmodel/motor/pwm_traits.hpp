#pragma once
// Widths and constants of the motor PWM generator nf_pwm, in one place. The refmodel, the HLS
// kernel (hls/pwm) and the RTL (rtl/motor, as localparams) use exactly these numbers;
// docs/motor.md explains them.

#include <cstdint>

namespace nf::ref::pwm {

struct Traits {
  // Ports.
  static constexpr int kTopBits = 16;       // cfg_top_i: half the period in clocks
  static constexpr int kDutyBits = 16;      // duty_i: signed, -top..+top (clamped beyond)
  static constexpr int kDeadtimeBits = 8;   // cfg_deadtime_i: clocks with both switches of a leg off
  static constexpr int kWatchdogBits = 8;   // cfg_watchdog_i: periods without a duty write (0: off)

  // f_pwm = f_clk / (2 top): 20 kHz at 100 MHz.
  static constexpr double kClockHz = 100e6;
  static constexpr std::uint16_t kDefaultTop = 2500;

  // cfg_top_i below this is taken as this (a period of 2 clocks): the counter needs top >= 1.
  static constexpr std::uint16_t kMinTop = 1;
  // Dead time actually enforced: max(cfg_deadtime_i, kMinDeadtime). One clock with both switches
  // off is the least the gate driver can be given; 0 would switch high to low in one edge.
  static constexpr int kMinDeadtime = 1;

  // fault_ni passes nf_sync2 (two flops); the gate registers are the third. fault_ni low at the
  // input of clock edge k: every gate is off after edge k + 2, i.e. within 3 clocks of the first
  // edge that samples the line low, within 4 clocks of the line falling.
  static constexpr int kFaultSyncStages = 2;
  static constexpr int kFaultToGatesOff = kFaultSyncStages + 1;
};

// One leg's switch state, as the gate registers hold it: bit 0 the high-side gate, bit 1 the low
// side. The only transitions are to and from kOff, so one gate changes per edge.
enum class LegState : std::uint8_t { kOff = 0, kHigh = 1, kLow = 2 };

}  // namespace nf::ref::pwm
