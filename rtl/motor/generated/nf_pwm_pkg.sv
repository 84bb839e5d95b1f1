`default_nettype none
// Generated from refmodel/motor/pwm_consts.json by scripts/gen_consts.py: do not edit
// (change the json, then cmake --build --preset ci --target consts_files).
// The constants of the motor PWM generator nf_pwm (docs/motor.md explains them): the same numbers
// as the refmodel's refmodel/motor/generated/pwm_consts.hpp. Read it before the block's files
// (every tool); use the names qualified (nf_pwm_pkg::Name).
package nf_pwm_pkg;
  // Every constant of the block is here and each module uses some: Verilator would call the others
  // unused in that module's lint.
  /* verilator lint_off UNUSEDPARAM */

  // cfg_top_i: half the period in clocks
  localparam int TopBits = 16;

  // duty_i: signed, -top..+top (clamped beyond)
  localparam int DutyBits = 16;

  // cfg_deadtime_i: clocks with both switches of a leg off
  localparam int DeadtimeBits = 8;

  // cfg_watchdog_i: periods without a duty write (0: off)
  localparam int WatchdogBits = 8;

  // cfg_top_i below this is taken as this (a period of 2 clocks): the counter needs top >= 1.
  localparam logic [15:0] MinTop = 16'd1;

  // Dead time actually enforced: max(cfg_deadtime_i, min_deadtime). One clock with both switches
  // off is the least the gate driver can be given; 0 would switch high to low in one edge.
  localparam logic [7:0] MinDeadtime = 8'd1;

  // One leg's switch state as the gate registers hold it (bit 0 the high-side gate, bit 1 the low
  // side): both off.
  localparam logic [1:0] LegOff = 2'd0;

  // High side on.
  localparam logic [1:0] LegHigh = 2'd1;

  // Low side on.
  localparam logic [1:0] LegLow = 2'd2;

  /* verilator lint_on UNUSEDPARAM */
endpackage
`default_nettype wire
