#pragma once
// Cycle-accurate model of the UART transmitter nf_uart_tx (rtl/serial/nf_uart_tx.sv) for the
// output port: 8 data bits LSB first, parity none/even/odd, 1 or 2 stop bits, the baud generator
// of the receiver (baud_gen.hpp), a valid/ready byte input.
//   - Idle: txd_o high, s_ready_o high, the baud generator cleared (baud_gen.hpp).
//   - A byte is taken at an edge with s_valid_i and s_ready_o; txd_o goes low (the start bit)
//     after that edge. Every bit lasts 16 ticks of the baud generator, which starts counting at
//     the start bit, so bit edges are within one clock of their ideal time.
//   - After the 16th tick of the last stop bit the transmitter is idle again (txd_o high): the
//     next byte can be taken at the next edge, so back-to-back bytes have stop bits one clock
//     longer than 16 ticks.
// All outputs are registers or decoded from registers.

#include <cstdint>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/uart_rx.hpp"

namespace nf::ref::serial {

struct UartTxOutput {
  bool ready = true;  // s_ready_o
  bool txd = true;    // txd_o
  bool busy = false;  // busy_o: a character is on the line
};

class UartTx {
 public:
  UartTx() { reset(); }
  void reset();
  // One rising edge with s_valid_i = valid, s_data_i = data.
  const UartTxOutput& tick(bool valid, std::uint8_t data, const UartConfig& cfg);
  const UartTxOutput& output() const { return out_; }

 private:
  BaudGen baud_;
  bool busy_ = false;
  std::uint8_t phase_ = 0;   // ticks into the current bit, 0..15
  std::uint8_t bit_ = 0;     // the bit on the line: 0 start, 1..8 data, then parity and stops
  std::uint16_t shift_ = 0;  // the bits after the current one, LSB next (11 bits)
  bool txd_ = true;
  UartTxOutput out_;
};

}  // namespace nf::ref::serial
