// Verilator testbench of nf_uart_tx: the RTL against the cycle model nf::ref::serial::UartTx,
// every output on every clock cycle; the line it drives is read back by the receiver model, which
// must see every byte sent, in every format, with no flag. Bytes offered back to back and with
// gaps, at 2 Mbaud, 921600, 115200 and faster-than-real ratios. --samples N bytes (default 30000).
//
//   tb_uart_tx [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_uart_tx.h>

#include <cstdint>
#include <deque>
#include <iostream>
#include <sstream>
#include <string>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/uart_rx.hpp"
#include "refmodel/serial/uart_tx.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::serial::UartConfig;
using nf::ref::serial::UartRx;
using nf::ref::serial::UartTx;

constexpr double kClock = 100e6;

class TxBench {
 public:
  TxBench(const nf::tb::Options& opt, int argc, char** argv)
      : tb_(opt, argc, argv), sb_("nf_uart_tx", opt.inject_mismatch), rng_(opt.seed) {
    for (const char* p :
         {"parity_none", "parity_even", "parity_odd", "stop2", "back_to_back", "offered_while_busy", "loopback_byte"}) {
      sb_.declare(p);
    }
    tb_.reset();
  }

  void configure(const UartConfig& c) {
    cfg_ = c;
    const char* names[] = {"parity_none", "parity_even", "parity_odd", "parity_none"};
    sb_.cover(names[c.parity & 3u]);
    sb_.cover("stop2", c.stop2);
  }

  void cycle(bool valid, std::uint8_t data) {
    auto& d = tb_.dut();
    d.cfg_baud_inc_i = cfg_.baud_inc;
    d.cfg_parity_i = cfg_.parity;
    d.cfg_stop2_i = cfg_.stop2;
    d.s_valid_i = valid;
    d.s_data_i = data;
    const bool ready = model_.output().ready;
    const std::uint64_t cyc = tb_.cycle();
    tb_.tick();
    const auto& o = model_.tick(valid, data, cfg_);
    sb_.check(cyc, sent_, [&] { return describe(valid, data); },
              {{"s_ready_o", d.s_ready_o, o.ready}, {"txd_o", d.txd_o, o.txd}, {"busy_o", d.busy_o, o.busy}});
    sb_.cover("offered_while_busy", valid && !ready);
    if (valid && ready) {
      sb_.cover("back_to_back", cyc == idle_from_);  // taken in the first idle clock
      pending_.push_back(data);
      ++sent_;
    }
    if (!ready && o.ready) idle_from_ = cyc + 1;
    const auto& r = rx_.tick(o.txd, 0, cfg_);
    if (r.valid) {
      const std::int64_t want = pending_.empty() ? -1 : pending_.front();
      if (!pending_.empty()) pending_.pop_front();
      sb_.check(
          cyc, sent_, [] { return "loopback through the receiver model"; },
          {{"loopback.data", r.data, want}, {"loopback.flags", r.frame_err || r.parity_err || r.brk || r.noise, 0}});
      sb_.cover("loopback_byte");
    }
  }

  // Sends `n` bytes, offering each with probability `offer` per clock, then lets the line go idle.
  void send(std::uint64_t n, double offer) {
    std::uint64_t i = 0;
    std::uint8_t v = static_cast<std::uint8_t>(rng_.next());
    while (i < n) {
      const bool valid = rng_.chance(offer);
      const bool take = valid && model_.output().ready;
      cycle(valid, v);
      if (take) {
        ++i;
        v = static_cast<std::uint8_t>(rng_.next());
      }
    }
    const auto idle =
        static_cast<std::uint64_t>(16 * kClock / nf::ref::serial::baud_of_increment(cfg_.baud_inc, kClock));
    for (std::uint64_t c = 0; c < idle; ++c) cycle(false, 0);
    sb_.check(tb_.cycle(), sent_, [] { return "every byte read back"; },
              {{"loopback.pending", static_cast<std::int64_t>(pending_.size()), 0}});
  }

  nf::tb::Rng& rng() { return rng_; }
  std::uint64_t sent() const { return sent_; }
  int finish() {
    std::cout << "tb_uart_tx: " << tb_.cycle() << " cycles, " << sent_ << " bytes, "
              << static_cast<std::uint64_t>(tb_.cycles_per_second()) << " cycles/s\n";
    return sb_.verdict(std::cout);
  }

 private:
  std::string describe(bool valid, std::uint8_t data) const {
    std::ostringstream os;
    os << "s_valid_i " << valid << " s_data_i " << int(data) << " | inc " << cfg_.baud_inc << " parity "
       << int(cfg_.parity) << " stop2 " << cfg_.stop2;
    return os.str();
  }

  nf::tb::Testbench<Vnf_uart_tx> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Rng rng_;
  UartTx model_;
  UartRx rx_;
  UartConfig cfg_;
  std::deque<std::uint8_t> pending_;
  std::uint64_t sent_ = 0, idle_from_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_uart_tx");
  TxBench b(opt, argc, argv);
  for (std::uint8_t parity : {0, 1, 2}) {
    for (bool stop2 : {false, true}) {
      b.configure(UartConfig{nf::ref::serial::baud_increment(2e6, kClock), parity, stop2});
      b.send(256, 1.0);
    }
  }
  b.configure(UartConfig{nf::ref::serial::baud_increment(115200, kClock), 0, false});
  b.send(20, 1.0);
  const std::uint64_t target = opt.samples != 0 ? opt.samples : 30'000;
  auto& rng = b.rng();
  while (b.sent() < target) {
    const double r = rng.uniform();
    const double baud = r < 0.5 ? 2e6 : r < 0.8 ? 921600 : 100e6 / 16 / (1.02 + rng.uniform());
    b.configure(UartConfig{nf::ref::serial::baud_increment(baud, kClock), static_cast<std::uint8_t>(rng.range(0, 3)),
                           rng.chance(0.3)});
    b.send(static_cast<std::uint64_t>(rng.range(20, 500)), rng.chance(0.5) ? 1.0 : rng.uniform() * 0.01);
  }
  return b.finish();
}
