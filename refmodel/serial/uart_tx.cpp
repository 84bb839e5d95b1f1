#include "refmodel/serial/uart_tx.hpp"

namespace nf::ref::serial {

void UartTx::reset() {
  baud_.reset();
  busy_ = false;
  phase_ = 0;
  bit_ = 0;
  shift_ = 0;
  txd_ = true;
  out_ = UartTxOutput{};
}

const UartTxOutput& UartTx::tick(bool valid, std::uint8_t data, const UartConfig& cfg) {
  const bool t = baud_.tick();
  bool busy = busy_;
  std::uint8_t phase = phase_, bit = bit_;
  std::uint16_t shift = shift_;
  bool txd = txd_;

  if (!busy_) {
    if (valid) {
      // The bits after the start bit: data LSB first, the parity bit if any, then ones (the stop
      // bits, and the idle line).
      const bool pe = parity_enabled(cfg.parity);
      bool par = parity_odd(cfg.parity);
      for (int i = 0; i < 8; ++i) par = par != (((data >> i) & 1u) != 0);
      std::uint16_t bits = static_cast<std::uint16_t>(0x7FFu & ~0xFFu) | data;  // 11 bits: ones above the data
      if (pe && !par) bits = static_cast<std::uint16_t>(bits & ~0x100u);
      busy = true;
      phase = 0;
      bit = 0;
      shift = bits;
      txd = false;
    }
  } else if (t) {
    phase = static_cast<std::uint8_t>((phase_ + 1) & 15u);
    if (phase_ == 15) {
      const int last = char_bits(cfg) - 1;
      if (bit_ == last) {
        busy = false;
        txd = true;
      } else {
        bit = static_cast<std::uint8_t>((bit_ + 1) & 15u);
        txd = (shift_ & 1u) != 0;
        shift = static_cast<std::uint16_t>((shift_ >> 1) | 0x400u);
      }
    }
  }

  baud_.edge(cfg.baud_inc, !busy_);
  busy_ = busy;
  phase_ = phase;
  bit_ = bit;
  shift_ = shift;
  txd_ = txd;
  out_.ready = !busy_;
  out_.txd = txd_;
  out_.busy = busy_;
  return out_;
}

}  // namespace nf::ref::serial
