#include "uart_tx.hpp"

void uart_tx(nf::hls::serial::baud_inc_t cfg_baud_inc, nf::hls::uint_t<2> cfg_parity, bool cfg_stop2, bool s_valid,
             nf::hls::uint_t<8> s_data, nf::hls::serial::UartTxOut& m) {
// The vendor tool's pragma syntax (no spaces around =): not clang-format's.
// clang-format off
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS INTERFACE mode=ap_stable port=cfg_baud_inc
#pragma HLS INTERFACE mode=ap_stable port=cfg_parity
#pragma HLS INTERFACE mode=ap_stable port=cfg_stop2
#pragma HLS INTERFACE mode=ap_none port=s_valid
#pragma HLS INTERFACE mode=ap_none port=s_data
#pragma HLS INTERFACE mode=ap_none port=m
#pragma HLS DISAGGREGATE variable=m
#pragma HLS PIPELINE II=1
  // clang-format on
  using nf::hls::uint_t;
  constexpr int kAcc = nf::ref::serial::Consts::kBaudAccBits;  // the baud accumulator

  static uint_t<kAcc> acc = 0;  // baud accumulator, held at inc while idle
  static bool tick = false;     // its carry, registered
  static bool busy = false, txd = true;
  static uint_t<4> phase = 0, bit = 0;
  static uint_t<11> shift = 0;  // the bits after the current one, next in bit 0

  const uint_t<kAcc + 1> sum = uint_t<kAcc + 1>(acc) + cfg_baud_inc;
  const bool pe = cfg_parity == 1 || cfg_parity == 2;
  const uint_t<4> last_bit = uint_t<4>(9 + (pe ? 1 : 0) + (cfg_stop2 ? 1 : 0));

  bool busy_n = busy, txd_n = txd;
  uint_t<4> phase_n = phase, bit_n = bit;
  uint_t<11> shift_n = shift;
  if (!busy) {
    if (s_valid) {
      const bool parity_bit = (s_data.xor_reduce() != 0) != (cfg_parity == 2);
      busy_n = true;
      phase_n = 0;
      bit_n = 0;
      shift_n = uint_t<11>(0x600 | ((pe ? parity_bit : true) ? 0x100 : 0) | s_data.to_uint());
      txd_n = false;  // the start bit
    }
  } else if (tick) {
    phase_n = phase + 1;
    if (phase == 15) {
      if (bit == last_bit) {
        busy_n = false;
        txd_n = true;
      } else {
        bit_n = bit + 1;
        txd_n = shift[0];
        shift_n = (shift >> 1) | uint_t<11>(0x400);
      }
    }
  }

  acc = busy ? uint_t<kAcc>(sum) : cfg_baud_inc;  // held one step ahead while idle
  tick = busy && sum[kAcc];
  busy = busy_n;
  txd = txd_n;
  phase = phase_n;
  bit = bit_n;
  shift = shift_n;
  m.ready = !busy;
  m.txd = txd;
  m.busy = busy;
}
