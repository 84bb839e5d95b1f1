// C-simulation test of the uart_tx HLS kernel: every call (one clock) against the refmodel
// nf::ref::serial::UartTx, every output, for random bytes offered back to back and with gaps in
// every format and at several rates. Exit status 0 means the kernel matched.
// Seed: NF_SEED or --seed; bytes: --samples N (default 20000).

#include <cstdint>
#include <cstdio>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/uart_tx.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "uart_tx.hpp"

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "hls_csim_uart_tx");
  const std::uint64_t target = opt.samples != 0 ? opt.samples : 20000;
  nf::tb::Rng rng(opt.seed);
  nf::ref::serial::UartTx model;
  std::uint64_t calls = 0, mismatches = 0, sent = 0;
  while (sent < target) {
    const double r = rng.uniform();
    const double baud = r < 0.5 ? 2e6 : r < 0.8 ? 921600 : 100e6 / 16 / (1.02 + rng.uniform());
    const nf::ref::serial::UartConfig cfg{nf::ref::serial::baud_increment(baud, 100e6),
                                          static_cast<std::uint8_t>(rng.range(0, 3)), rng.chance(0.3)};
    const double offer = rng.chance(0.5) ? 1.0 : 0.002;
    for (std::int64_t n = rng.range(20, 300); n > 0;) {
      const bool valid = rng.chance(offer);
      const auto data = static_cast<std::uint8_t>(rng.next());
      if (valid && model.output().ready) {
        --n;
        ++sent;
      }
      nf::hls::serial::UartTxOut m{};
      uart_tx(cfg.baud_inc, cfg.parity, cfg.stop2, valid, data, m);
      const auto& o = model.tick(valid, data, cfg);
      ++calls;
      if ((m.ready != o.ready || m.txd != o.txd || m.busy != o.busy) && mismatches++ == 0) {
        std::printf(
            "FAIL: first mismatch at call %llu: kernel ready %d txd %d busy %d; model ready %d txd %d busy %d\n",
            static_cast<unsigned long long>(calls), m.ready, m.txd, m.busy, o.ready, o.txd, o.busy);
      }
    }
  }
  std::printf("hls uart_tx csim: %llu calls, %llu bytes, %llu mismatches\n", static_cast<unsigned long long>(calls),
              static_cast<unsigned long long>(sent), static_cast<unsigned long long>(mismatches));
  if (mismatches != 0) return 1;
  std::printf("PASS\n");
  return 0;
}
