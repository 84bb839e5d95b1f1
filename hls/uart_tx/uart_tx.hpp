#pragma once
// HLS kernel of the UART transmitter: the same block as rtl/serial/nf_uart_tx.sv and the refmodel
// nf::ref::serial::UartTx (refmodel/serial/uart_tx.hpp, the specification), for Vitis HLS
// (xc7a35t, 10 ns): free-running (ap_ctrl_none, PIPELINE II=1), one call per clock; the outputs
// after a call are the registers after that edge. C simulation: uart_tx_test.cpp.

#include "nf_hls/int.hpp"
#include "refmodel/serial/generated/serial_consts.hpp"

namespace nf::hls::serial {

// cfg_baud_inc: the baud accumulator's width, refmodel/serial/serial_consts.json.
using baud_inc_t = uint_t<nf::ref::serial::Consts::kBaudAccBits>;

struct UartTxOut {
  bool ready;
  bool txd;
  bool busy;
};

}  // namespace nf::hls::serial

void uart_tx(nf::hls::serial::baud_inc_t cfg_baud_inc, nf::hls::uint_t<2> cfg_parity, bool cfg_stop2, bool s_valid,
             nf::hls::uint_t<8> s_data, nf::hls::serial::UartTxOut& m);
