#pragma once
// Bit-accurate, cycle-accurate model of the UART receiver nf_uart_rx (rtl/serial/nf_uart_rx.sv,
// contract in DESIGN.md "Block contracts"). This is the specification: the RTL under Verilator
// and the HLS kernel hls/uart_rx in C simulation produce exactly what tick() produces, every
// output, every clock.
//
// How a character is received (ticks are the 16x ticks of BaudGen; one bit is 16 ticks):
//   - rxd_i passes a 2-flop synchronizer (reset value 1, the idle line); everything below sees
//     the synchronized line and acts only on ticks.
//   - Idle: the receiver hunts for a low sample, on every tick. The first low sample is tick 1 of
//     the start bit; the block latches time_i there (the start-bit time of the character).
//   - Each bit is sampled on its ticks 7, 8 and 9 (6, 7 and 8 ticks after its first tick: the
//     three samples straddle the middle of the bit, since the edge lies up to one tick before tick
//     1). The bit's value is the majority of the three; if they disagree, the character's noise
//     flag is set.
//   - Start bit: at its tick 9, a majority high is a false start (a glitch): back to idle, nothing
//     is delivered.
//   - Then 8 data bits (LSB first), the parity bit if cfg_parity is 1 (even) or 2 (odd; 0 and 3:
//     none), one stop bit, or two with cfg_stop2. A stop bit sampled low is a framing error.
//   - The character is delivered at tick 9 of its last stop bit: m_valid_o is high for one clock
//     after that edge, with the data and the flags. The receiver returns to hunting at once, so a
//     sender that is a few percent fast, or sends the next start bit right after one stop bit, loses
//     nothing; the bit counters start from zero at every start bit.
//   - Break: every data bit, the parity bit and the stop bit(s) low. Flagged as break and framing
//     error (data 0).
//   - After a character whose last stop bit is low (a break, or a framing error) the receiver waits
//     for a high sample before it hunts again: hunting at once would take the rest of the low stop
//     bit for a start bit (with a slow sender, a valid one) and deliver a byte that was never sent.
// Outputs: m_valid_o is a one-clock strobe. m_data_o, m_time_o and the flags are registers; they
// are valid with the strobe and hold their values until the next character changes them (m_data_o
// shifts while a character comes in).

#include <cstdint>

#include "refmodel/common/delay_line.hpp"
#include "refmodel/serial/baud_gen.hpp"

namespace nf::ref::serial {

enum class Parity : std::uint8_t { None = 0, Even = 1, Odd = 2 };  // cfg_parity_i; 3 means none

struct UartConfig {
  std::uint32_t baud_inc = 0;  // cfg_baud_inc_i[23:0]
  std::uint8_t parity = 0;     // cfg_parity_i[1:0]
  bool stop2 = false;          // cfg_stop2_i
};

// Whether cfg_parity_i asks for a parity bit, and for odd parity.
constexpr bool parity_enabled(std::uint8_t parity) { return (parity & 3u) == 1u || (parity & 3u) == 2u; }
constexpr bool parity_odd(std::uint8_t parity) { return (parity & 3u) == 2u; }
// Bits of a character on the line: start, 8 data, parity, stop(s).
constexpr int char_bits(const UartConfig& c) { return 10 + (parity_enabled(c.parity) ? 1 : 0) + (c.stop2 ? 1 : 0); }

struct UartRxOutput {
  bool valid = false;       // m_valid_o
  std::uint8_t data = 0;    // m_data_o
  bool frame_err = false;   // m_frame_err_o: a stop bit sampled low
  bool parity_err = false;  // m_parity_err_o
  bool brk = false;         // m_break_o
  bool noise = false;       // m_noise_o: the three samples of some bit disagreed
  std::uint32_t time = 0;   // m_time_o: time_i at tick 1 of the start bit
};

class UartRx {
 public:
  enum class State : std::uint8_t { Idle = 0, Receive = 1, WaitHigh = 2 };

  UartRx() { reset(); }
  void reset();  // rst_ni low

  // One rising clock edge with these inputs; returns the outputs after the edge.
  const UartRxOutput& tick(bool rxd, std::uint32_t time, const UartConfig& cfg);
  const UartRxOutput& output() const { return out_; }

  // Inside, for the tests.
  State state() const { return state_; }
  bool baud_tick() const { return baud_.tick(); }

 private:
  DelayLine<bool, 2> sync_{true};
  BaudGen baud_;
  State state_ = State::Idle;
  std::uint8_t phase_ = 0;    // ticks since tick 1 of the current bit, 0..15
  std::uint8_t bit_ = 0;      // 0 start, 1..8 data, then parity and stop bits
  std::uint8_t samples_ = 0;  // bit 0: the tick-7 sample, bit 1: the tick-8 sample
  bool parity_acc_ = false;   // XOR of the data bits and the parity bit so far
  bool stop_low_ = false;     // a stop bit so far was low
  bool any_high_ = false;     // a data, parity or stop bit so far was high
  bool noise_ = false;
  UartRxOutput out_;
};

}  // namespace nf::ref::serial
