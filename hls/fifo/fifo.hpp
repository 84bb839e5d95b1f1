#pragma once
// HLS kernel of the receive FIFO: the same block as rtl/serial/nf_fifo.sv (as nf_serial_port uses
// it: 44-bit words, 16 deep) and the refmodel nf::ref::serial::Fifo (refmodel/serial/fifo.hpp, the
// specification), for Vitis HLS (xc7a35t, 10 ns): free-running (ap_ctrl_none, PIPELINE II=1), one
// call per clock, the memory with one write and one read a clock (a word written into an empty
// FIFO is readable from the second call on, as the model says). Overrun flag and counter, the gap
// bit on the word after a loss. C simulation: fifo_test.cpp, against the refmodel.

#include "nf_hls/int.hpp"

namespace nf::hls::serial {

inline constexpr int kFifoWidth = 44;
inline constexpr int kFifoDepthLog2 = 4;

struct FifoOut {
  bool rd_valid;
  uint_t<kFifoWidth> rd_data;
  bool rd_gap;
  bool full;
  uint_t<kFifoDepthLog2 + 1> count;
  bool overrun;
  uint_t<16> overrun_count;
};

}  // namespace nf::hls::serial

void fifo(bool wr_valid, nf::hls::uint_t<nf::hls::serial::kFifoWidth> wr_data, bool rd_ready, bool clear_overrun,
          nf::hls::serial::FifoOut& m);
