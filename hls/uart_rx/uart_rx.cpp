#include "uart_rx.hpp"

void uart_rx(bool rxd, nf::hls::serial::baud_inc_t cfg_baud_inc, nf::hls::uint_t<2> cfg_parity, bool cfg_stop2,
             nf::hls::uint_t<32> time, nf::hls::serial::UartRxOut& m) {
// The vendor tool's pragma syntax (no spaces around =): not clang-format's.
// clang-format off
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS INTERFACE mode=ap_none port=rxd
#pragma HLS INTERFACE mode=ap_stable port=cfg_baud_inc
#pragma HLS INTERFACE mode=ap_stable port=cfg_parity
#pragma HLS INTERFACE mode=ap_stable port=cfg_stop2
#pragma HLS INTERFACE mode=ap_none port=time
#pragma HLS INTERFACE mode=ap_none port=m
#pragma HLS DISAGGREGATE variable=m
#pragma HLS PIPELINE II=1
  // clang-format on
  using nf::hls::uint_t;
  constexpr int kAcc = nf::ref::serial::Consts::kBaudAccBits;  // the baud accumulator
  constexpr unsigned kIdle = 0, kReceive = 1, kWaitHigh = 2;   // states

  // Registers.
  static bool meta = true, line = true;  // the 2-flop synchronizer (reset value: idle line)
  static uint_t<kAcc> acc = 0;           // baud phase accumulator
  static bool tick = false;              // its carry, registered: the 16x tick
  static uint_t<2> state = kIdle;
  static uint_t<4> phase = 0, bit = 0;
  static bool s7 = false, s8 = false, parity_acc = false, stop_low = false, any_high = false, noise = false;
  static nf::hls::serial::UartRxOut out = {false, 0, false, false, false, false, 0};

  const uint_t<kAcc + 1> sum = uint_t<kAcc + 1>(acc) + cfg_baud_inc;
  const bool pe = cfg_parity == 1 || cfg_parity == 2;
  const bool odd = cfg_parity == 2;
  const uint_t<4> last_bit = uint_t<4>(9 + (pe ? 1 : 0) + (cfg_stop2 ? 1 : 0));
  const bool value = (s7 && s8) || (s7 && line) || (s8 && line);
  const bool disagree = !(s7 == s8 && s8 == line);

  uint_t<2> state_n = state;
  uint_t<4> phase_n = phase, bit_n = bit;
  bool s7_n = s7, s8_n = s8, parity_n = parity_acc, stop_low_n = stop_low, any_high_n = any_high, noise_n = noise;
  nf::hls::serial::UartRxOut out_n = out;
  out_n.valid = false;

  if (tick) {
    if (state == kIdle) {
      if (!line) {  // tick 1 of a start bit
        state_n = kReceive;
        phase_n = 0;
        bit_n = 0;
        parity_n = false;
        stop_low_n = false;
        any_high_n = false;
        noise_n = false;
        out_n.time = time;
      }
    } else if (state == kWaitHigh) {
      if (line) state_n = kIdle;
    } else if (state == kReceive) {
      phase_n = phase + 1;
      if (phase_n == 0) bit_n = bit + 1;
      if (phase_n == 6) s7_n = line;
      if (phase_n == 7) s8_n = line;
      if (phase_n == 8) {  // tick 9: the bit's value
        noise_n = noise || disagree;
        if (bit == 0) {
          if (value) state_n = kIdle;  // false start
        } else if (bit <= 8) {
          out_n.data = (out.data >> 1) | uint_t<8>(value ? 0x80 : 0);
          parity_n = parity_acc != value;
          any_high_n = any_high || value;
        } else if (pe && bit == 9) {
          parity_n = parity_acc != value;
          any_high_n = any_high || value;
        } else {  // a stop bit
          stop_low_n = stop_low || !value;
          any_high_n = any_high || value;
          if (bit == last_bit) {
            out_n.valid = true;
            out_n.frame_err = stop_low_n;
            out_n.parity_err = pe && parity_acc != odd;
            out_n.brk = !any_high_n;
            out_n.noise = noise_n;
            state_n = value ? kIdle : kWaitHigh;
          }
        }
      }
    } else {
      state_n = kIdle;
    }
  }

  // The clock edge.
  line = meta;
  meta = rxd;
  acc = sum;  // the low 24 bits
  tick = sum[kAcc];
  state = state_n;
  phase = phase_n;
  bit = bit_n;
  s7 = s7_n;
  s8 = s8_n;
  parity_acc = parity_n;
  stop_low = stop_low_n;
  any_high = any_high_n;
  noise = noise_n;
  out = out_n;
  m = out;
}
