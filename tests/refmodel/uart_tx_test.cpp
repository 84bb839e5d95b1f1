// The UART transmitter model: bit timing against the baud generator's nominal rate, every byte
// and format read back by the receiver model, back-to-back bytes.

#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/uart_rx.hpp"
#include "refmodel/serial/uart_tx.hpp"

namespace nf::ref::serial {
namespace {

constexpr double kClock = 100e6;

TEST(UartTx, BitEdgesOnTheNominalGrid) {
  for (double baud : {9600.0, 115200.0, 921600.0, 2e6}) {
    const UartConfig cfg{baud_increment(baud, kClock), 1, true};
    UartTx tx;
    std::vector<std::uint64_t> edges;
    bool prev = true;
    const double bit = kClock / baud;
    const auto clocks = static_cast<std::uint64_t>(13 * bit);
    for (std::uint64_t c = 0; c < clocks; ++c) {
      const auto& o = tx.tick(c == 0, 0x55, cfg);  // 0x55: every data bit an edge
      if (o.txd != prev) edges.push_back(c);
      prev = o.txd;
    }
    // start, 8 alternating data bits (0x55 LSB first: 1 0 1 0 ...), even parity 0, stop 1 1: an
    // edge at the start of bits 0 to 8 and 10.
    ASSERT_EQ(edges.size(), 10u) << baud;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const double want = static_cast<double>(i == 9 ? 10 : i) * bit;
      EXPECT_NEAR(static_cast<double>(edges[i] - edges[0]), want, 1.0 + 1e-4 * want) << baud << " edge " << i;
    }
  }
}

TEST(UartTx, LoopbackThroughTheReceiverEveryByteEveryFormat) {
  for (std::uint8_t parity : {0, 1, 2}) {
    for (bool stop2 : {false, true}) {
      const UartConfig cfg{baud_increment(2e6, kClock), parity, stop2};
      UartTx tx;
      UartRx rx;
      std::vector<std::uint8_t> got;
      int next = 0;
      for (std::uint64_t c = 0; c < 256ull * 13 * 50 + 1000; ++c) {
        const bool offer = next < 256;
        const bool take = offer && tx.output().ready;
        const auto& t = tx.tick(offer, static_cast<std::uint8_t>(next), cfg);
        if (take) ++next;
        const auto& r = rx.tick(t.txd, 0, cfg);
        if (r.valid) {
          EXPECT_FALSE(r.frame_err || r.parity_err || r.noise || r.brk);
          got.push_back(r.data);
        }
      }
      ASSERT_EQ(got.size(), 256u) << int(parity) << stop2;
      for (int b = 0; b < 256; ++b) EXPECT_EQ(got[b], b);
    }
  }
}

TEST(UartTx, ReadyOnlyWhenIdle) {
  const UartConfig cfg{baud_increment(921600, kClock), 0, false};
  UartTx tx;
  tx.tick(true, 0xFF, cfg);
  EXPECT_FALSE(tx.output().ready);
  EXPECT_FALSE(tx.output().txd);
  std::uint64_t c = 1;
  while (!tx.output().ready) {
    tx.tick(true, 0x00, cfg);  // offered all along: must not be taken while busy
    ++c;
  }
  EXPECT_NEAR(static_cast<double>(c), 10 * kClock / 921600, 2.0);
}

}  // namespace
}  // namespace nf::ref::serial
