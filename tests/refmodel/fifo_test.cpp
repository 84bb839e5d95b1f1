// The receive FIFO model: order, full and empty, overrun flag and counter, the gap bit, and the
// field failure mode of an overrun raised by a byte's error flags while the FIFO is full.

#include <cstdint>
#include <deque>
#include <random>

#include <gtest/gtest.h>

#include "refmodel/serial/fifo.hpp"

namespace nf::ref::serial {
namespace {

constexpr unsigned kWidth = 12;  // 8 data bits and 4 flag bits, as the receive port stores them

TEST(Fifo, KeepsOrderAgainstAQueueUnderRandomTraffic) {
  Fifo f(3, kWidth);
  std::deque<std::uint64_t> q;  // what must come out
  std::mt19937_64 rng(7);
  std::uint64_t written = 0, dropped = 0;
  bool gap_expected = false;
  bool pushed = false;  // a word went in at the last edge
  std::deque<bool> gaps;
  for (int i = 0; i < 200000; ++i) {
    FifoInput in;
    in.wr_valid = rng() % 3 == 0;
    in.wr_data = rng() & 0xFFF;
    in.rd_ready = rng() % 4 == 0;
    const FifoOutput before = f.output();
    const bool pop = in.rd_ready && before.rd_valid;
    if (pop) {
      ASSERT_FALSE(q.empty());
      ASSERT_EQ(before.rd_data, q.front());
      ASSERT_EQ(before.rd_gap, gaps.front());
      q.pop_front();
      gaps.pop_front();
    }
    pushed = false;
    if (in.wr_valid) {
      if (q.size() < f.depth()) {
        pushed = true;
        q.push_back(in.wr_data);
        gaps.push_back(gap_expected);
        gap_expected = false;
        ++written;
      } else {
        ++dropped;
        gap_expected = true;
      }
    }
    const FifoOutput& o = f.tick(in);
    ASSERT_EQ(o.count, q.size());
    // Readable from the second clock after it was written (the memory is read a clock ahead).
    ASSERT_EQ(o.rd_valid, !q.empty() && !(pushed && q.size() == 1));
    ASSERT_EQ(o.full, q.size() == f.depth());
    ASSERT_EQ(o.overrun_count, dropped & 0xFFFF);
    ASSERT_EQ(o.overrun, dropped > 0);
  }
  EXPECT_GT(dropped, 1000u);
  EXPECT_GT(written, 10000u);
}

TEST(Fifo, FullAndReadInTheSameClockIsNotAnOverrun) {
  Fifo f(2, kWidth);
  for (int i = 0; i < 4; ++i) f.tick(FifoInput{true, static_cast<std::uint64_t>(i), false, false});
  ASSERT_TRUE(f.output().full);
  const auto& o = f.tick(FifoInput{true, 0xF99, true, false});
  EXPECT_FALSE(o.overrun);
  EXPECT_EQ(o.count, 4u);
  EXPECT_EQ(o.rd_data, 1u);
}

// Bytes carrying framing, parity and break flags fill the FIFO to the top: no overrun (their flags
// are data); the next byte, with no room, is the overrun, counted once, and the byte after the
// drop carries the gap bit.
TEST(Fifo, ErrorFlagsNeverRaiseOverrun) {
  Fifo f(2, kWidth);
  const std::uint64_t frame_err = 1u << 8, parity_err = 1u << 9, brk = 1u << 10;
  f.tick(FifoInput{true, 0x11, false, false});
  f.tick(FifoInput{true, 0x22 | frame_err, false, false});
  f.tick(FifoInput{true, 0x33 | parity_err, false, false});
  const auto& full = f.tick(FifoInput{true, 0x00 | brk | frame_err, false, false});  // the fourth: now full
  EXPECT_TRUE(full.full);
  EXPECT_FALSE(full.overrun);
  EXPECT_EQ(full.overrun_count, 0u);
  const auto& o = f.tick(FifoInput{true, 0x44 | frame_err, false, false});  // no room: dropped
  EXPECT_TRUE(o.overrun);
  EXPECT_EQ(o.overrun_count, 1u);
  // Drain, clear, and see the gap on the next word written.
  for (int i = 0; i < 4; ++i) {
    EXPECT_FALSE(f.output().rd_gap);
    f.tick(FifoInput{false, 0, true, i == 3});
  }
  EXPECT_FALSE(f.output().overrun);
  EXPECT_EQ(f.output().overrun_count, 1u);
  f.tick(FifoInput{true, 0x55, false, false});
  EXPECT_FALSE(f.output().rd_valid);  // readable one clock later
  f.tick(FifoInput{});
  EXPECT_TRUE(f.output().rd_valid);
  EXPECT_TRUE(f.output().rd_gap);
  EXPECT_EQ(f.output().rd_data, 0x55u);
}

TEST(Fifo, OverrunInTheClearingClockStaysSet) {
  Fifo f(1, kWidth);
  f.tick(FifoInput{true, 1, false, false});
  f.tick(FifoInput{true, 2, false, false});
  const auto& o = f.tick(FifoInput{true, 3, false, true});
  EXPECT_TRUE(o.overrun);
}

}  // namespace
}  // namespace nf::ref::serial
