// Verilator testbench of nf_tx_port (128-byte FIFO, as nf_top): the RTL against
// nf::ref::top::TxPort (serial::Fifo + serial::UartTx), every output every clock (txd_o, free_o,
// busy_o, empty_o, dropped_o); the line is read back by the receiver model serial::UartRx, which
// must see every byte the port kept, in order, with no flag, and nothing else.
// Stimulus: --samples N clocks (default 4*10^6): formats (parity none/even/odd, 1 or 2 stop bits)
// at 2 Mbaud, 921600 and faster-than-real rates, changed only while the port is idle; writes in
// bursts (one per clock: the FIFO fills and bytes are dropped) and sparse; writes while full in the
// clock the transmitter takes a byte (kept); clear_dropped_i at random; resets now and then.
//
//   tb_tx_port [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_tx_port.h>

#include <cstdint>
#include <deque>
#include <iostream>
#include <sstream>
#include <string>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/uart_rx.hpp"
#include "refmodel/top/tx_port.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::serial::UartConfig;
using nf::ref::serial::UartRx;
using nf::ref::top::TxPort;
using nf::ref::top::TxPortInput;
using nf::ref::top::TxPortOutput;

constexpr double kClock = 100e6;

std::string describe(const TxPortInput& in) {
  std::ostringstream os;
  os << "wr_i " << in.wr << " wr_data_i " << unsigned{in.wr_data} << " clear_dropped_i " << in.clear_dropped
     << " | inc " << in.cfg.baud_inc << " parity " << unsigned{in.cfg.parity} << " stop2 " << in.cfg.stop2;
  return os.str();
}

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_tx_port");
  nf::tb::Testbench<Vnf_tx_port> tb(opt, argc, argv);
  nf::tb::Scoreboard sb("nf_tx_port", opt.inject_mismatch);
  nf::tb::Rng rng(opt.seed);
  TxPort model;
  UartRx rx;
  std::deque<std::uint8_t> pending;  // bytes kept by the port, not yet read back
  for (const char* p : {"parity_none", "parity_even", "parity_odd", "stop2", "full", "dropped", "write_full_with_take",
                        "dropped_cleared", "empty_while_busy", "loopback_byte", "reset"}) {
    sb.declare(p);
  }
  auto& d = tb.dut();
  TxPortInput in;
  auto drive = [&] {
    d.cfg_baud_inc_i = in.cfg.baud_inc;
    d.cfg_parity_i = in.cfg.parity;
    d.cfg_stop2_i = in.cfg.stop2;
    d.wr_i = in.wr;
    d.wr_data_i = in.wr_data;
    d.clear_dropped_i = in.clear_dropped;
  };
  auto restart = [&] {
    in.wr = in.clear_dropped = false;
    drive();
    tb.reset();
    model.reset();
    rx.reset();
    pending.clear();
  };
  restart();
  const std::uint64_t clocks = opt.samples != 0 ? opt.samples : 4'000'000;
  std::uint64_t phase = 0;
  while (tb.cycle() < clocks) {
    ++phase;
    // A new format only on an idle line (the receiver model reads with the same one).
    const double r = rng.uniform();
    const double baud = r < 0.4 ? 2e6 : r < 0.6 ? 921600 : kClock / 16 / (1.02 + 3 * rng.uniform());
    in.cfg = UartConfig{nf::ref::serial::baud_increment(baud, kClock), static_cast<std::uint8_t>(rng.range(0, 3)),
                        rng.chance(0.3)};
    const char* names[] = {"parity_none", "parity_even", "parity_odd", "parity_none"};
    sb.cover(names[in.cfg.parity & 3u]);
    sb.cover("stop2", in.cfg.stop2);
    const double p_write = rng.chance(0.3) ? 1.0 : rng.chance(0.5) ? 0.002 : 0.0002;
    const double p_clear = rng.chance(0.5) ? 0.001 : 0.0;
    const std::uint64_t burst = static_cast<std::uint64_t>(rng.chance(0.5) ? rng.range(1, 300) : rng.range(300, 3000));
    const std::uint64_t end = tb.cycle() + static_cast<std::uint64_t>(rng.range(10000, 100000));
    std::uint64_t n = 0;
    // Write for a while, then let the port drain before the next format.
    while (tb.cycle() < end || !model.output().empty || model.output().busy || rx.state() != UartRx::State::Idle) {
      const bool writing = tb.cycle() < end && (p_write < 1.0 || n < burst);
      in.wr = writing && rng.chance(p_write);
      in.wr_data = static_cast<std::uint8_t>(rng.next());
      in.clear_dropped = rng.chance(p_clear);
      n += in.wr;
      drive();
      const TxPortOutput before = model.output();
      const std::uint32_t drops = model.dropped_count();
      const std::uint64_t cyc = tb.cycle();
      tb.tick();
      model.tick(in);
      const TxPortOutput o = model.output();
      sb.check(cyc, phase, [&] { return describe(in); },
               {{"txd_o", d.txd_o, o.txd},
                {"free_o", d.free_o, o.free},
                {"busy_o", d.busy_o, o.busy},
                {"empty_o", d.empty_o, o.empty},
                {"dropped_o", d.dropped_o, o.dropped}});
      const bool lost = model.dropped_count() != drops;
      if (in.wr && !lost) pending.push_back(in.wr_data);
      sb.cover("full", o.free == 0);
      sb.cover("dropped", lost);
      sb.cover("write_full_with_take", before.free == 0 && in.wr && !lost);
      sb.cover("dropped_cleared", before.dropped && !o.dropped);
      sb.cover("empty_while_busy", o.empty && o.busy);
      const auto& rr = rx.tick(o.txd, 0, in.cfg);
      if (rr.valid) {
        const std::int64_t want = pending.empty() ? -1 : pending.front();
        if (!pending.empty()) pending.pop_front();
        sb.check(cyc, phase, [] { return "loopback through the receiver model"; },
                 {{"loopback.data", rr.data, want},
                  {"loopback.flags", rr.frame_err || rr.parity_err || rr.brk || rr.noise, 0}});
        sb.cover("loopback_byte");
      }
    }
    sb.check(tb.cycle(), phase, [] { return "every kept byte read back"; },
             {{"loopback.pending", static_cast<std::int64_t>(pending.size()), 0}});
    if (rng.chance(0.25)) {
      sb.cover("reset");
      restart();
    }
  }
  std::cout << "tb_tx_port: " << tb.cycle() << " cycles, " << static_cast<std::uint64_t>(tb.cycles_per_second())
            << " cycles/s\n";
  return sb.verdict(std::cout);
}
