// C-simulation test of the uart_rx HLS kernel: every call (one clock) against the refmodel
// nf::ref::serial::UartRx, every output, on line waveforms from sim/uart_line.hpp: every format,
// rates from 2 Mbaud to 115200 and faster-than-real ratios, +-3 % rate errors, gaps, parity and
// framing errors, breaks, glitches and bit errors. Exit status 0 means the kernel matched (the Vitis
// HLS csim convention; run_hls.tcl runs this same file). Seed: NF_SEED or --seed; bytes: --samples N
// (default 30000).

#include <cstdint>
#include <cstdio>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/uart_rx.hpp"
#include "sim/uart_line.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "uart_rx.hpp"

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "hls_csim_uart_rx");
  const std::uint64_t bytes = opt.samples != 0 ? opt.samples : 30000;
  nf::tb::Rng rng(opt.seed);
  nf::ref::serial::UartRx model;
  std::uint64_t calls = 0, mismatches = 0, received = 0, sent = 0;
  std::uint32_t time = 0;
  while (sent < bytes) {
    const double r = rng.uniform();
    const double baud = r < 0.4 ? 2e6 : r < 0.7 ? 921600 : r < 0.95 ? 100e6 / 16 / (1.02 + rng.uniform()) : 115200;
    const nf::ref::serial::UartConfig cfg{nf::ref::serial::baud_increment(baud, 100e6),
                                          static_cast<std::uint8_t>(rng.range(0, 3)), rng.chance(0.3)};
    nf::sim::UartLineConfig lc;
    lc.baud = baud;
    lc.rate_error = (rng.uniform() * 2 - 1) * 0.03;
    lc.parity = nf::ref::serial::parity_enabled(cfg.parity) ? cfg.parity : 0;
    lc.stop_bits = cfg.stop2 ? 2 : 1;
    lc.start_clock = 3 + 10 * rng.uniform();
    nf::sim::UartLine line(lc, rng.next());
    if (rng.chance(0.15)) line.set_glitches(1e-3, 6);
    if (rng.chance(0.15)) line.set_bit_error_rate(1e-3);
    const auto n = static_cast<std::uint64_t>(baud < 2e5 ? rng.range(3, 20) : rng.range(50, 400));
    for (std::uint64_t i = 0; i < n; ++i) {
      nf::sim::UartChar c{static_cast<std::uint8_t>(rng.next())};
      c.idle_bits_before = rng.chance(0.3) ? rng.uniform() * 3 : 0.0;
      c.bad_parity = rng.chance(0.03);
      c.bad_stop = rng.chance(0.03);
      if (rng.chance(0.02)) line.line_break(14 + 10 * rng.uniform());
      line.send(c);
    }
    sent += n;
    const double end = line.queued_until() + 30 * line.bit_clocks();
    while (static_cast<double>(line.clock()) < end) {
      const bool rxd = line.next();
      ++time;
      nf::hls::serial::UartRxOut m{};
      uart_rx(rxd, cfg.baud_inc, cfg.parity, cfg.stop2, time, m);
      const auto& o = model.tick(rxd, time, cfg);
      ++calls;
      received += o.valid ? 1 : 0;
      const bool same = m.valid == o.valid && m.data.to_uint() == o.data && m.frame_err == o.frame_err &&
                        m.parity_err == o.parity_err && m.brk == o.brk && m.noise == o.noise &&
                        m.time.to_uint() == o.time;
      if (!same && mismatches++ == 0) {
        std::printf(
            "FAIL: first mismatch at call %llu: kernel valid %d data %u fe %d pe %d brk %d noise %d time %u; "
            "model valid %d data %u fe %d pe %d brk %d noise %d time %u\n",
            static_cast<unsigned long long>(calls), m.valid, m.data.to_uint(), m.frame_err, m.parity_err, m.brk,
            m.noise, m.time.to_uint(), o.valid, o.data, o.frame_err, o.parity_err, o.brk, o.noise, o.time);
      }
    }
  }
  std::printf("hls uart_rx csim: %llu calls, %llu bytes received, %llu mismatches\n",
              static_cast<unsigned long long>(calls), static_cast<unsigned long long>(received),
              static_cast<unsigned long long>(mismatches));
  if (mismatches != 0 || received < bytes / 2) return 1;
  std::printf("PASS\n");
  return 0;
}
