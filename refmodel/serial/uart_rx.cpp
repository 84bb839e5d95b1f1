#include "refmodel/serial/uart_rx.hpp"

namespace nf::ref::serial {

void UartRx::reset() {
  sync_.reset();
  baud_.reset();
  state_ = State::Idle;
  phase_ = 0;
  bit_ = 0;
  samples_ = 0;
  parity_acc_ = false;
  stop_low_ = false;
  any_high_ = false;
  noise_ = false;
  out_ = UartRxOutput{};
}

const UartRxOutput& UartRx::tick(bool rxd, std::uint32_t time, const UartConfig& cfg) {
  const bool line = sync_.out();  // the synchronized line before this edge
  const bool t = baud_.tick();

  // Next values; by default every register holds and the strobe is low.
  State state = state_;
  std::uint8_t phase = phase_;
  std::uint8_t bit = bit_;
  std::uint8_t samples = samples_;
  bool parity_acc = parity_acc_;
  bool stop_low = stop_low_;
  bool any_high = any_high_;
  bool noise = noise_;
  UartRxOutput out = out_;
  out.valid = false;

  if (t) {
    switch (state_) {
      case State::Idle:
        if (!line) {  // tick 1 of a start bit: every counter and flag starts afresh
          state = State::Receive;
          phase = 0;
          bit = 0;
          parity_acc = false;
          stop_low = false;
          any_high = false;
          noise = false;
          out.time = time;
        }
        break;
      case State::WaitHigh:
        if (line) state = State::Idle;
        break;
      case State::Receive: {
        phase = static_cast<std::uint8_t>((phase_ + 1) & 15u);
        if (phase == 0) bit = static_cast<std::uint8_t>((bit_ + 1) & 15u);
        if (phase == 6) samples = static_cast<std::uint8_t>((samples_ & 2u) | (line ? 1u : 0u));
        if (phase == 7) samples = static_cast<std::uint8_t>((samples_ & 1u) | (line ? 2u : 0u));
        if (phase == 8) {  // tick 9: the third sample, the bit's value
          const bool a = (samples_ & 1u) != 0, b = (samples_ & 2u) != 0, c = line;
          const bool value = (a && b) || (a && c) || (b && c);
          const bool disagree = !(a == b && b == c);
          const bool pe = parity_enabled(cfg.parity);
          const int last = 9 + (pe ? 1 : 0) + (cfg.stop2 ? 1 : 0);
          noise = noise_ || disagree;
          if (bit_ == 0) {
            if (value) state = State::Idle;  // false start
          } else if (bit_ <= 8) {
            out.data = static_cast<std::uint8_t>((value ? 0x80u : 0u) | (out_.data >> 1));
            parity_acc = parity_acc_ != value;
            any_high = any_high_ || value;
          } else if (pe && bit_ == 9) {
            parity_acc = parity_acc_ != value;
            any_high = any_high_ || value;
          } else {  // a stop bit
            stop_low = stop_low_ || !value;
            any_high = any_high_ || value;
            if (bit_ == last) {
              out.valid = true;
              out.frame_err = stop_low;
              out.parity_err = pe && parity_acc_ != parity_odd(cfg.parity);
              out.brk = !any_high;
              out.noise = noise;
              state = value ? State::Idle : State::WaitHigh;
            }
          }
        }
        break;
      }
    }
  }

  sync_.push(rxd);
  baud_.edge(cfg.baud_inc, false);
  state_ = state;
  phase_ = phase;
  bit_ = bit;
  samples_ = samples;
  parity_acc_ = parity_acc;
  stop_low_ = stop_low;
  any_high_ = any_high;
  noise_ = noise;
  out_ = out;
  return out_;
}

}  // namespace nf::ref::serial
