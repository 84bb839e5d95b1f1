#pragma once
// Cycle model of the output port nf_tx_port (rtl/top/nf_tx_port.sv): a transmit FIFO
// (serial::Fifo, Depth bytes) in front of the transmitter serial::UartTx. A byte written (wr) while
// the FIFO is full and not read in that clock is dropped and sets dropped (the FIFO's sticky
// overrun, until clear_dropped); the transmitter takes the FIFO's head at an edge where it is ready
// and a byte is readable (a byte written into an empty FIFO is readable from the second clock after
// the write: nf_fifo's read latency). free = Depth -
// bytes stored (8 bits: 128 reads as 128), empty = none stored (the line may still be sending the
// last one: busy).

#include <cstdint>

#include "refmodel/serial/fifo.hpp"
#include "refmodel/serial/uart_tx.hpp"

namespace nf::ref::top {

struct TxPortInput {
  serial::UartConfig cfg;      // cfg_baud_inc_i, cfg_parity_i, cfg_stop2_i
  bool wr = false;             // wr_i
  std::uint8_t wr_data = 0;    // wr_data_i
  bool clear_dropped = false;  // clear_dropped_i
};

struct TxPortOutput {
  bool txd = true;
  std::uint8_t free = 0;
  bool busy = false;
  bool empty = true;
  bool dropped = false;
};

class TxPort {
 public:
  explicit TxPort(unsigned depth_log2 = 7) : depth_log2_(depth_log2), fifo_(depth_log2, 8) { reset(); }
  void reset() {
    fifo_.reset();
    tx_.reset();
  }
  void tick(const TxPortInput& in) {
    const serial::FifoOutput f = fifo_.output();
    const bool ready = tx_.output().ready;
    fifo_.tick(serial::FifoInput{in.wr, in.wr_data, ready, in.clear_dropped});
    tx_.tick(f.rd_valid, static_cast<std::uint8_t>(f.rd_data), in.cfg);
  }
  TxPortOutput output() const {
    const serial::FifoOutput& f = fifo_.output();
    TxPortOutput o;
    o.txd = tx_.output().txd;
    o.free = static_cast<std::uint8_t>((1u << depth_log2_) - f.count);
    o.busy = tx_.output().busy;
    o.empty = f.count == 0;
    o.dropped = f.overrun;
    return o;
  }
  std::uint32_t dropped_count() const { return fifo_.output().overrun_count; }

 private:
  unsigned depth_log2_;
  serial::Fifo fifo_;
  serial::UartTx tx_;
};

}  // namespace nf::ref::top
