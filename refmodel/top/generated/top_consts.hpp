#pragma once
// Generated from refmodel/top/top_consts.json by scripts/gen_consts.py: do not edit
// (change the json, then cmake --build --preset ci --target consts_files).
// The constants of the FPGA top nf_top and its own blocks (docs/fpga-flow.md "The top"): the
// refmodel and, through it, the HLS kernel take them from here, and the RTL reads the same numbers
// from the package nf_top_pkg (rtl/top/generated/nf_top_pkg.sv).

#include <cstdint>

namespace nf::ref::top {

struct Consts {
  // nf_timebase ClkPerUs: clocks per microsecond of sys.time (100 MHz).
  static constexpr int kClkPerUs = 100;
  // nf_watchdog UsPerMs: microseconds per millisecond of wdog_timeout.
  static constexpr int kUsPerMs = 1000;
  // The value a write to sys.wdog_kick must carry to restart the watchdog; any other is ignored.
  static constexpr std::uint16_t kWdogKick = 0xA5C3u;
  // log2 of nf_frame_fifo Depth.
  static constexpr int kFrameFifoWordsLog2 = 6;
  // nf_frame_fifo Depth: frame words each receive port holds for the DSP.
  static constexpr int kFrameFifoWords = 1 << kFrameFifoWordsLog2;
  // log2 of nf_frame_fifo TimeDepth.
  static constexpr int kFrameFifoFramesLog2 = 3;
  // nf_frame_fifo TimeDepth: frames whose start times it holds.
  static constexpr int kFrameFifoFrames = 1 << kFrameFifoFramesLog2;
  // nf_tx_port Depth: the output UART's transmit FIFO.
  static constexpr int kTxFifoBytes = 128;
  // nf_adc_dual MinPeriod: the shortest conversion period in clocks (one SPI transfer); a shorter
  // enc.adc_period is taken as this.
  static constexpr int kAdcMinPeriod = 68;
};

}  // namespace nf::ref::top
