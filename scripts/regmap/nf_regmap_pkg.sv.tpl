// Generated from ${source} by ${script}: do not edit.
// Register map constants: block bases and strides, word offsets and full word addresses,
// field LSB/width/mask and reset values. A 32-bit register X has X_LO (bits 15:0) and X_HI.
// nf_regs' per-block port vectors: <B>_<R>[_<F>]_WIDTH bits per instance, instance k (<B>_<I>_IDX)
// at [k * WIDTH +: WIDTH]; <B>_<R>_BITS: a register's highest field bit + 1 (an interrupt vector's width).

`default_nettype none

package nf_regmap_pkg;

  // A constants package: every user takes a few of them.
  /* verilator lint_off UNUSEDPARAM */

  localparam int REG_ADDR_WIDTH = ${aw};
  localparam int REG_DATA_WIDTH = 16;
${blocks}

  /* verilator lint_on UNUSEDPARAM */

endpackage

`default_nettype wire
