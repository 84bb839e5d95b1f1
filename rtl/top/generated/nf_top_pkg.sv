`default_nettype none
// Generated from refmodel/top/top_consts.json by scripts/gen_consts.py: do not edit
// (change the json, then cmake --build --preset ci --target consts_files).
// The constants of the FPGA top nf_top and its own blocks (docs/fpga-flow.md "The top"): the same
// numbers as the refmodel's refmodel/top/generated/top_consts.hpp. Read it before the block's files
// (every tool); use the names qualified (nf_top_pkg::Name).
package nf_top_pkg;
  // Every constant of the block is here and each module uses some: Verilator would call the others
  // unused in that module's lint.
  /* verilator lint_off UNUSEDPARAM */

  // nf_timebase ClkPerUs: clocks per microsecond of sys.time (100 MHz).
  localparam int ClkPerUs = 100;

  // nf_watchdog UsPerMs: microseconds per millisecond of wdog_timeout.
  localparam int UsPerMs = 1000;

  // The value a write to sys.wdog_kick must carry to restart the watchdog; any other is ignored.
  localparam logic [15:0] WdogKick = 16'hA5C3;

  // log2 of nf_frame_fifo Depth.
  localparam int FrameFifoWordsLog2 = 6;

  // nf_frame_fifo Depth: frame words each receive port holds for the DSP.
  localparam int FrameFifoWords = 1 << FrameFifoWordsLog2;

  // log2 of nf_frame_fifo TimeDepth.
  localparam int FrameFifoFramesLog2 = 3;

  // nf_frame_fifo TimeDepth: frames whose start times it holds.
  localparam int FrameFifoFrames = 1 << FrameFifoFramesLog2;

  // nf_tx_port Depth: the output UART's transmit FIFO.
  localparam int TxFifoBytes = 128;

  // nf_adc_dual MinPeriod: the shortest conversion period in clocks (one SPI transfer); a shorter
  // enc.adc_period is taken as this.
  localparam int AdcMinPeriod = 68;

  /* verilator lint_on UNUSEDPARAM */
endpackage
`default_nettype wire
