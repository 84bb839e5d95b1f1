#pragma once
// The baud generator of the UART receiver and transmitter (rtl/serial/nf_baud_gen.sv): a 24-bit
// phase accumulator that adds cfg_baud_inc_i every clock; its carry out, registered, is the 16x
// oversampling tick. The tick rate is f_clk * inc / 2^24, so the bit rate is f_clk * inc / 2^28: at 100 MHz every
// standard rate from 9600 to 2 Mbaud is within 1e-5 of nominal (baud_increment() below).

#include <cmath>
#include <cstdint>

#include "refmodel/serial/generated/serial_consts.hpp"

namespace nf::ref::serial {

// From refmodel/serial/serial_consts.json (the RTL's nf_serial_pkg has the same numbers).
inline constexpr int kBaudAccBits = Consts::kBaudAccBits;
inline constexpr std::uint32_t kBaudAccMask = (1u << kBaudAccBits) - 1;
inline constexpr int kOversample = Consts::kOversample;  // ticks per bit

class BaudGen {
 public:
  void reset() {
    acc_ = 0;
    tick_ = false;
  }

  // The tick of this clock: a register holding the carry out of acc + inc of the clock before
  // (registered so that the 24-bit carry chain does not feed the receiver's logic in the same
  // clock: iCE40 timing).
  bool tick() const { return tick_; }

  // One clock edge. `clear` (the transmitter while idle) holds the tick at 0 and the accumulator at
  // inc: one step ahead, which the tick register takes back, so the first tick after the clear
  // comes ceil(2^24 / inc) clocks after it, as from a combinational carry starting at 0.
  void edge(std::uint32_t inc, bool clear) {
    const std::uint32_t sum = acc_ + (inc & kBaudAccMask);
    tick_ = !clear && (sum >> kBaudAccBits) != 0;
    acc_ = clear ? (inc & kBaudAccMask) : sum & kBaudAccMask;
  }

  std::uint32_t acc() const { return acc_; }

 private:
  std::uint32_t acc_ = 0;
  bool tick_ = false;
};

// The increment for `baud` at clock `clock_hz`: round(16 * baud / f_clk * 2^24). 0 when the rate
// is out of range (more than one tick per clock).
inline std::uint32_t baud_increment(double baud, double clock_hz) {
  const double inc = std::round(kOversample * baud / clock_hz * static_cast<double>(1u << kBaudAccBits));
  return inc >= 1.0 && inc <= static_cast<double>(kBaudAccMask) ? static_cast<std::uint32_t>(inc) : 0u;
}

// The bit rate an increment gives at clock `clock_hz`.
inline double baud_of_increment(std::uint32_t inc, double clock_hz) {
  return clock_hz * static_cast<double>(inc) / static_cast<double>(1u << kBaudAccBits) / kOversample;
}

}  // namespace nf::ref::serial
