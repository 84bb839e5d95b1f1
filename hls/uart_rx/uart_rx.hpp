#pragma once
// HLS kernel of the UART receiver: the same block as rtl/serial/nf_uart_rx.sv and the refmodel
// nf::ref::serial::UartRx (refmodel/serial/uart_rx.hpp, the specification), written for Vitis HLS
// (xc7a35t, 10 ns): a free-running kernel (ap_ctrl_none, PIPELINE II=1) for which one call is one
// clock: it samples the line, and the outputs after the call are the block's registers after that
// clock edge. Static variables are the registers (their initial values the reset values).
// C simulation: uart_rx_test.cpp, against the refmodel, every output of every call.

#include "nf_hls/int.hpp"
#include "refmodel/serial/generated/serial_consts.hpp"

namespace nf::hls::serial {

// cfg_baud_inc: the baud accumulator's width, refmodel/serial/serial_consts.json.
using baud_inc_t = uint_t<nf::ref::serial::Consts::kBaudAccBits>;

struct UartRxOut {
  bool valid;
  uint_t<8> data;
  bool frame_err;
  bool parity_err;
  bool brk;
  bool noise;
  uint_t<32> time;
};

}  // namespace nf::hls::serial

// Top function (global name for the vendor flow).
void uart_rx(bool rxd, nf::hls::serial::baud_inc_t cfg_baud_inc, nf::hls::uint_t<2> cfg_parity, bool cfg_stop2,
             nf::hls::uint_t<32> time, nf::hls::serial::UartRxOut& m);
