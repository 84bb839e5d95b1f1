#pragma once
// Cycle-accurate model of one receive port nf_serial_port (rtl/serial/nf_serial_port.sv):
// UartRx -> Fifo -> FrameEngine on one port (nf_frame_asm: a FrameAsm ticked at every fourth edge,
// the engine's four slots, three empty), wired as the RTL wires them. Every block's outputs are
// registers, so at each edge every block takes the outputs the others showed before it.
//   - byte mode (frame_en false): the FIFO is read through the byte port (valid/ready);
//   - frame mode: the frame assembler reads the FIFO.
// FIFO word: data | framing error << 8 | parity error << 9 | break << 10 | noise << 11 | time << 12.

#include <cstdint>

#include "refmodel/serial/fifo.hpp"
#include "refmodel/serial/frame_asm.hpp"
#include "refmodel/serial/frame_engine.hpp"
#include "refmodel/serial/uart_rx.hpp"

namespace nf::ref::serial {

// From refmodel/serial/serial_consts.json (nf_serial_pkg): nf_serial_port FifoDepth = 16, its word.
inline constexpr unsigned kPortFifoDepthLog2 = Consts::kPortFifoDepthLog2;
inline constexpr unsigned kPortWordWidth = Consts::kPortWordWidth;

struct SerialPortConfig {
  UartConfig uart;
  bool frame_en = false;
  FrameAsmConfig frame;
};

struct SerialPortInput {
  bool rxd = true;
  std::uint32_t time_us = 0;
  bool byte_ready = false;  // m_byte_ready_i
  bool clear_overrun = false;
};

struct SerialPortOutput {
  bool byte_valid = false;
  std::uint8_t byte_data = 0;
  std::uint8_t byte_flags = 0;  // {noise, break, parity error, framing error}
  bool byte_gap = false;
  std::uint32_t byte_time = 0;
  FrameAsmOutput frame;  // m_frame_* and the counters (frame.ready is internal): the engine's port 0
  std::uint32_t fifo_count = 0;
  bool overrun = false;
  std::uint32_t overrun_count = 0;
};

class SerialPort {
 public:
  SerialPort() : fifo_(kPortFifoDepthLog2, kPortWordWidth, 16), engine_(1) { reset(); }
  void reset() {
    rx_.reset();
    fifo_.reset();
    engine_.reset();
    update();
  }

  const SerialPortOutput& tick(const SerialPortInput& in, const SerialPortConfig& cfg) {
    const UartRxOutput r = rx_.output();
    const FifoOutput f = fifo_.output();
    const bool asm_ready = engine_.output().ready[0];

    FifoInput fi;
    fi.wr_valid = r.valid;
    fi.wr_data = static_cast<std::uint64_t>(r.data) | (std::uint64_t{r.frame_err} << 8) |
                 (std::uint64_t{r.parity_err} << 9) | (std::uint64_t{r.brk} << 10) | (std::uint64_t{r.noise} << 11) |
                 (static_cast<std::uint64_t>(r.time) << 12);
    fi.rd_ready = cfg.frame_en ? asm_ready : in.byte_ready;
    fi.clear_overrun = in.clear_overrun;

    FrameAsmInput ai;
    ai.valid = f.rd_valid && cfg.frame_en;
    ai.data = static_cast<std::uint8_t>(f.rd_data & 0xFFu);
    ai.err = ((f.rd_data >> 8) & 7u) != 0;
    ai.gap = f.rd_gap;
    ai.time = static_cast<std::uint32_t>(f.rd_data >> 12);

    rx_.tick(in.rxd, in.time_us, cfg.uart);
    fifo_.tick(fi);
    engine_.tick({ai}, {cfg.frame});
    out_.byte_valid = fifo_.output().rd_valid && !cfg.frame_en;
    update();
    return out_;
  }

  const SerialPortOutput& output() const { return out_; }
  const UartRx& rx() const { return rx_; }
  const Fifo& fifo() const { return fifo_; }
  const FrameAsm& frame_asm() const { return engine_.port(0); }

 private:
  void update() {
    const FifoOutput& f = fifo_.output();
    out_.byte_data = static_cast<std::uint8_t>(f.rd_data & 0xFFu);
    out_.byte_flags = static_cast<std::uint8_t>((f.rd_data >> 8) & 0xFu);
    out_.byte_gap = f.rd_gap;
    out_.byte_time = static_cast<std::uint32_t>(f.rd_data >> 12);
    out_.frame = engine_.port_output(0);
    out_.fifo_count = f.count;
    out_.overrun = f.overrun;
    out_.overrun_count = f.overrun_count;
  }

  UartRx rx_;
  Fifo fifo_;
  FrameEngine engine_;
  SerialPortOutput out_;
};

}  // namespace nf::ref::serial
