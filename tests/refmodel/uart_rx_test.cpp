// The UART receiver model against what the sender put on the line (sim/uart_line.hpp): every
// byte, every format, rate errors, glitches, breaks, parity and framing errors, and the failure
// modes receivers show in the field.

#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "refmodel/serial/baud_gen.hpp"
#include "refmodel/serial/uart_rx.hpp"
#include "sim/uart_line.hpp"

namespace nf::ref::serial {
namespace {

constexpr double kClock = 100e6;

struct Received {
  std::uint8_t data;
  bool frame_err, parity_err, brk, noise;
  std::uint32_t time;
  std::uint64_t clock;  // the clock of the strobe
};

// Runs the line through the receiver until the line is quiet for `tail_bits` bits.
std::vector<Received> receive(sim::UartLine& line, const UartConfig& cfg, double tail_bits = 3) {
  UartRx rx;
  std::vector<Received> out;
  const double end = line.queued_until() + tail_bits * line.bit_clocks();
  while (static_cast<double>(line.clock()) < end) {
    const std::uint64_t c = line.clock();
    const UartRxOutput& o = rx.tick(line.next(), static_cast<std::uint32_t>(c), cfg);
    if (o.valid) out.push_back(Received{o.data, o.frame_err, o.parity_err, o.brk, o.noise, o.time, c});
  }
  return out;
}

UartConfig config(double baud, std::uint8_t parity = 0, bool stop2 = false) {
  return UartConfig{baud_increment(baud, kClock), parity, stop2};
}

sim::UartLineConfig line_config(double baud, double rate_error = 0, std::uint8_t parity = 0, int stop_bits = 1,
                                double start_clock = 1000.25) {
  sim::UartLineConfig l;
  l.clock_hz = kClock;
  l.baud = baud;
  l.rate_error = rate_error;
  l.parity = parity;
  l.stop_bits = stop_bits;
  l.start_clock = start_clock;
  return l;
}

TEST(BaudGen, StandardRatesWithinATenthOfAPercent) {
  for (double baud : {9600.0, 19200.0, 38400.0, 57600.0, 115200.0, 230400.0, 460800.0, 921600.0, 1e6, 2e6}) {
    const std::uint32_t inc = baud_increment(baud, kClock);
    ASSERT_NE(inc, 0u);
    EXPECT_LT(std::abs(baud_of_increment(inc, kClock) / baud - 1.0), 1e-5) << baud;
  }
  EXPECT_EQ(baud_increment(7e6, kClock), 0u);  // more than one tick a clock
}

TEST(BaudGen, TickRateIsIncOver2To24) {
  BaudGen g;
  const std::uint32_t inc = baud_increment(921600, kClock);
  int ticks = 0;
  const int clocks = 1 << 20;
  for (int i = 0; i < clocks; ++i) {
    ticks += g.tick() ? 1 : 0;
    g.edge(inc, false);
  }
  EXPECT_NEAR(ticks, static_cast<double>(clocks) * inc / (1 << 24), 1.0);
}

TEST(UartRx, EveryByteEveryFormat) {
  for (std::uint8_t parity : {0, 1, 2}) {
    for (bool stop2 : {false, true}) {
      const double baud = 2e6;
      sim::UartLine line(line_config(baud, 0, parity, stop2 ? 2 : 1));
      for (int b = 0; b < 256; ++b) line.send(static_cast<std::uint8_t>(b));
      const auto got = receive(line, config(baud, parity, stop2));
      ASSERT_EQ(got.size(), 256u) << int(parity) << stop2;
      for (int b = 0; b < 256; ++b) {
        EXPECT_EQ(got[b].data, b);
        EXPECT_FALSE(got[b].frame_err || got[b].parity_err || got[b].brk || got[b].noise) << b;
      }
    }
  }
}

TEST(UartRx, StrobeAtTheMiddleOfTheLastStopBitAndTimeAtTheStartEdge) {
  const double baud = 115200;
  sim::UartLine line(line_config(baud));
  line.idle(2);
  for (int i = 0; i < 20; ++i) line.send(static_cast<std::uint8_t>(0x35 + i));
  const std::vector<sim::SentChar> sent(line.sent().begin(), line.sent().end());
  const auto got = receive(line, config(baud));
  ASSERT_EQ(got.size(), sent.size());
  const double tick = (1 << 24) / static_cast<double>(baud_increment(baud, kClock));
  for (std::size_t i = 0; i < got.size(); ++i) {
    // Tick 1 of the start bit comes within one tick after the edge, plus the 2-flop synchronizer
    // and the tick register (3 clocks), plus the clock the edge falls in.
    const double t1 = got[i].time - sent[i].start_clock;
    EXPECT_GE(t1, 3.0 - 1.0);
    EXPECT_LE(t1, 3.0 + tick + 1.0);
    // The strobe: tick 9 of the stop bit, 9 bits and 8 ticks after tick 1.
    const double strobe = static_cast<double>(got[i].clock) - got[i].time;
    EXPECT_NEAR(strobe, (9 * 16 + 8) * tick, 1.0) << i;
  }
}

TEST(UartRx, SenderRateOffByThreePercentAtEveryRate) {
  for (double baud : {9600.0, 115200.0, 921600.0, 2e6}) {
    for (double err : {-0.03, 0.03}) {
      for (bool stop2 : {false, true}) {
        sim::UartLine line(line_config(baud, err, 0, stop2 ? 2 : 1, 1234.6));
        const int n = baud < 1e5 ? 40 : 300;
        for (int i = 0; i < n; ++i) line.send(static_cast<std::uint8_t>((i * 73 + 11) & 0xFF));  // back to back
        const auto got = receive(line, config(baud, 0, stop2));
        ASSERT_EQ(got.size(), static_cast<std::size_t>(n)) << baud << " " << err;
        for (int i = 0; i < n; ++i) {
          EXPECT_EQ(got[i].data, (i * 73 + 11) & 0xFF) << baud << " " << err << " " << i;
          EXPECT_FALSE(got[i].frame_err || got[i].noise) << baud << " " << err << " " << i;
        }
      }
    }
  }
}

TEST(UartRx, RateErrorFarBeyondTheToleranceFails) {
  // The same test as above must be able to fail: at 8 % the stop bit is sampled in the next start.
  for (double err : {-0.08, 0.08}) {
    sim::UartLine line(line_config(921600, err));
    for (int i = 0; i < 100; ++i) line.send(static_cast<std::uint8_t>(0x00));
    const auto got = receive(line, config(921600));
    int bad = static_cast<int>(100 - got.size());
    for (const auto& r : got) bad += (r.data != 0 || r.frame_err) ? 1 : 0;
    EXPECT_GT(bad, 10) << err;
  }
}

// Field failure mode: a receiver that waits for the end of the stop bit before it hunts loses the
// next byte when a slightly fast sender starts it right after one stop bit.
TEST(UartRx, FastSenderWithOneStopBitLosesNothing) {
  for (double err : {0.0, 0.02, 0.03}) {
    sim::UartLine line(line_config(921600, err, 0, 1));
    for (int i = 0; i < 500; ++i) line.send(static_cast<std::uint8_t>(i));
    const auto got = receive(line, config(921600, 0, false));
    ASSERT_EQ(got.size(), 500u) << err;
    for (int i = 0; i < 500; ++i) EXPECT_EQ(got[i].data, i & 0xFF);
  }
}

// A receiver set to two stop bits, the sender sending two: nothing lost either; with the sender
// sending one, the second stop bit is the next start bit: framing errors, stated.
TEST(UartRx, TwoStopBitsChecked) {
  {
    sim::UartLine line(line_config(921600, 0.03, 0, 2));
    for (int i = 0; i < 200; ++i) line.send(static_cast<std::uint8_t>(i));
    const auto got = receive(line, config(921600, 0, true));
    ASSERT_EQ(got.size(), 200u);
    for (const auto& r : got) EXPECT_FALSE(r.frame_err);
  }
  {
    sim::UartLine line(line_config(921600, 0, 0, 1));
    line.send(sim::UartChar{0x55});
    line.idle(3);
    line.send(sim::UartChar{0x55, 0, false, false, 1});
    line.send(sim::UartChar{0x00});
    const auto got = receive(line, config(921600, 0, true));
    ASSERT_GE(got.size(), 2u);
    EXPECT_FALSE(got[0].frame_err);
    EXPECT_TRUE(got[1].frame_err);  // its second stop bit is the next start bit
  }
}

// Field failure mode: bit counters not reset by a new start bit. A false start (a glitch), a
// framing error and a break are each followed by a byte that must come out intact.
TEST(UartRx, CountersStartAfreshAtEveryStartBit) {
  const double baud = 921600;
  sim::UartLine line(line_config(baud));
  const double bit = line.bit_clocks();
  line.idle(2);
  sim::UartChar glitchy{0xA5};
  glitchy.idle_bits_before = 3;
  line.send(glitchy);
  line.send(sim::UartChar{0x3C, 0, false, true});  // framing error
  sim::UartChar after{0xC3};
  after.idle_bits_before = 1;
  line.send(after);
  line.line_break(15);
  sim::UartChar after_break{0x5A};
  after_break.idle_bits_before = 2;
  line.send(after_break);
  line.send(0x81);
  // A glitch low in the idle time before the first byte: a false start.
  UartRx rx;
  const UartConfig cfg = config(baud);
  std::vector<UartRxOutput> got;
  const double glitch_at = 1000.25 + 1.0 * bit;
  const double end = line.queued_until() + 3 * bit;
  while (static_cast<double>(line.clock()) < end) {
    const double c = static_cast<double>(line.clock());
    bool level = line.next();
    if (c >= glitch_at && c < glitch_at + 4) level = false;
    const auto& o = rx.tick(level, 0, cfg);
    if (o.valid) got.push_back(o);
  }
  ASSERT_EQ(got.size(), 6u);
  EXPECT_EQ(got[0].data, 0xA5);
  EXPECT_FALSE(got[0].frame_err);
  EXPECT_EQ(got[1].data, 0x3C);
  EXPECT_TRUE(got[1].frame_err);
  EXPECT_EQ(got[2].data, 0xC3);
  EXPECT_FALSE(got[2].frame_err);
  EXPECT_TRUE(got[3].brk && got[3].frame_err);
  EXPECT_EQ(got[3].data, 0);
  EXPECT_EQ(got[4].data, 0x5A);
  EXPECT_FALSE(got[4].frame_err || got[4].brk);
  EXPECT_EQ(got[5].data, 0x81);
}

// Field failure mode: sampling away from the middle of the bit. Each bit is right only in its
// middle third (the line shows the opposite level in the first and last third of every bit):
// only a receiver whose three samples sit in the middle reads the bytes.
TEST(UartRx, SamplesInTheMiddleOfTheBit) {
  for (double baud : {115200.0, 921600.0, 2e6}) {
    UartRx rx;
    const UartConfig cfg = config(baud);
    const double bit = kClock / baud;
    std::vector<std::uint8_t> bytes;
    for (int i = 0; i < 64; ++i) bytes.push_back(static_cast<std::uint8_t>(i * 37 + 5));
    std::vector<std::uint8_t> got;
    const double t0 = 777.3;
    const double char_clocks = 11 * bit;  // 10 bits and one idle bit
    const auto total = static_cast<std::uint64_t>(t0 + char_clocks * bytes.size() + 2 * bit);
    for (std::uint64_t c = 0; c < total; ++c) {
      bool level = true;
      const double t = static_cast<double>(c) - t0;
      if (t >= 0) {
        const auto ch = static_cast<std::size_t>(t / char_clocks);
        const double in_char = t - static_cast<double>(ch) * char_clocks;
        const int b = static_cast<int>(in_char / bit);
        const double frac = in_char / bit - b;
        if (ch < bytes.size() && b < 10) {
          level = b == 0 ? false : b == 9 ? true : ((bytes[ch] >> (b - 1)) & 1u) != 0;
          // Start bit: high in its first third would be a different start; keep the edge.
          const bool outer = frac < 1.0 / 3 || frac >= 2.0 / 3;
          if (outer && b != 0 && b != 9) level = !level;
        }
      }
      const auto& o = rx.tick(level, 0, cfg);
      if (o.valid) got.push_back(o.data);
    }
    EXPECT_EQ(got, bytes) << baud;
  }
}

TEST(UartRx, SingleSampleGlitchesInEveryBitAreVotedOut) {
  const double baud = 921600;
  const UartConfig cfg = config(baud, 1, false);
  sim::UartLine line(line_config(baud, 0.01, 1, 1));
  const double tick = (1 << 24) / static_cast<double>(cfg.baud_inc);
  const auto glitch_len = static_cast<unsigned>(std::floor(tick));  // shorter than a tick: one sample at most
  int n = 0;
  for (int pos = 0; pos < 10 * 16; ++pos) {  // a glitch at every sixteenth of a bit from the start edge
    sim::UartChar c{static_cast<std::uint8_t>(pos * 29)};
    c.idle_bits_before = 1.5;
    c.glitch_at = pos / 16.0 + 0.01;
    c.glitch_clocks = glitch_len;
    if (c.glitch_at < 9.5) {  // up to the middle of the stop bit
      line.send(c);
      ++n;
    }
  }
  const auto got = receive(line, cfg);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(n));
  int noisy = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(got[i].data, static_cast<std::uint8_t>(i * 29)) << i;
    EXPECT_FALSE(got[i].frame_err || got[i].parity_err) << i;
    noisy += got[i].noise ? 1 : 0;
  }
  EXPECT_GT(noisy, 0);  // some glitches hit a sample, and the flag says so
}

TEST(UartRx, ParityAndFramingErrorsAndBreaks) {
  for (std::uint8_t parity : {1, 2}) {
    sim::UartLine line(line_config(921600, 0, parity, 1));
    line.send(sim::UartChar{0x12, 0, true, false});
    line.send(sim::UartChar{0x34, 0, false, true});
    line.send(sim::UartChar{0x56, 1.0, false, false});  // after the low stop bit, an idle bit
    line.line_break(12);
    line.idle(2);
    line.send(sim::UartChar{0x78});
    line.send(sim::UartChar{0x00});
    const auto got = receive(line, config(921600, parity));
    ASSERT_EQ(got.size(), 6u);
    EXPECT_TRUE(got[0].parity_err && !got[0].frame_err);
    EXPECT_TRUE(got[1].frame_err && !got[1].parity_err && !got[1].brk);
    EXPECT_FALSE(got[2].frame_err || got[2].parity_err);
    EXPECT_TRUE(got[3].brk && got[3].frame_err);
    EXPECT_FALSE(got[4].frame_err || got[4].brk);
    EXPECT_EQ(got[4].data, 0x78);
    EXPECT_FALSE(got[5].brk || got[5].frame_err || got[5].parity_err);  // 0x00 is not a break
  }
}

TEST(UartRx, ALongBreakIsOneBreak) {
  sim::UartLine line(line_config(115200));
  line.line_break(200);
  line.idle(1);
  line.send(0x42);
  const auto got = receive(line, config(115200));
  ASSERT_EQ(got.size(), 2u);
  EXPECT_TRUE(got[0].brk);
  EXPECT_EQ(got[1].data, 0x42);
  EXPECT_FALSE(got[1].frame_err);
}

}  // namespace
}  // namespace nf::ref::serial
