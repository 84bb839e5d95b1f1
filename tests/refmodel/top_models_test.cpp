// The models of the FPGA top's own blocks (refmodel/top/) against independent statements of their
// contracts: the frame FIFO against a queue of whole frames with its own keep/drop rule, the
// watchdog's expiry time counted in microsecond ticks, the timebase's closed form, the ADC
// interface against an ideal ADC on its pins.

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "refmodel/top/adc_dual.hpp"
#include "refmodel/top/frame_fifo.hpp"
#include "refmodel/top/timebase.hpp"
#include "refmodel/top/watchdog.hpp"

namespace nf::ref::top {
namespace {

struct Word {
  std::uint16_t bits;  // {last, first, data}
  std::uint32_t time;
};

// Frames of cfg length, sent back to back or with gaps, read at random: every frame is kept
// whole or dropped whole by the rule "cfg_frame_len words (at least one) free and fewer than 8
// frames waiting", counted, and read back in order with its time.
TEST(FrameFifo, KeepsOrDropsWholeFramesAgainstAQueue) {
  FrameFifo f;
  std::mt19937_64 rng(11);
  std::deque<Word> stored;          // words in the FIFO, as the test counts them
  std::deque<std::uint32_t> times;  // frames waiting (their first word not read yet)
  std::uint16_t drops = 0;
  std::uint32_t last_time = 0;
  int kept_frames = 0;
  for (int frame = 0; frame < 20000; ++frame) {
    const unsigned len = rng() % 65;        // 0..64
    const unsigned n = len == 0 ? 1 : len;  // with cfg length 0, one-word frames (no word can be lost)
    const auto time = static_cast<std::uint32_t>(rng());
    const double p_read = (frame / 500) % 2 == 0 ? 0.3 : 0.9;
    bool keep = false;
    const unsigned gap = rng() % 20;
    for (unsigned i = 0; i < n + gap; ++i) {
      FrameFifoInput in;
      in.cfg_frame_len = static_cast<std::uint8_t>(len);
      in.s_valid = i < n;
      in.s_first = i == 0;
      in.s_last = i == n - 1;
      in.s_data = static_cast<std::uint8_t>(rng());
      in.s_time = time;
      in.rd = std::uniform_real_distribution<>(0, 1)(rng) < p_read;
      const FrameFifoOutput before = f.output();
      // The read: the head word of the queue (once readable: the model says when).
      const bool pop = in.rd && (before.rd_word & 0x8000u) != 0;
      if (pop) {
        ASSERT_FALSE(stored.empty());
        ASSERT_EQ(before.rd_word & 0x3FFu, stored.front().bits);
      }
      if (in.s_valid && in.s_first) {
        const std::size_t free = 64 - stored.size();
        keep = free >= len && free != 0 && times.size() < 8;
        if (!keep) ++drops;
      }
      if (in.s_valid && keep) {
        ASSERT_LT(stored.size(), 64u) << "a frame of cfg length always fits once kept";
        stored.push_back(Word{static_cast<std::uint16_t>((in.s_last << 9) | (in.s_first << 8) | in.s_data), time});
        if (in.s_first) times.push_back(time), ++kept_frames;
      }
      f.tick(in);
      if (pop) {
        if ((stored.front().bits & 0x100u) != 0) {
          last_time = times.front();
          times.pop_front();
          EXPECT_EQ(f.output().frame_time, last_time);
        }
        stored.pop_front();
      }
      ASSERT_EQ(f.output().count, stored.size());
      ASSERT_EQ(f.output().drop_count, drops);
      ASSERT_EQ(f.output().frame_done, in.s_valid && keep && in.s_last);
      EXPECT_FALSE(f.word_lost());
    }
  }
  EXPECT_GT(kept_frames, 5000);
  EXPECT_GT(drops, 1000);
}

TEST(FrameFifo, OneClearAfterALostWord) {
  FrameFifo f;
  for (int i = 0; i < 70; ++i) f.tick(FrameFifoInput{true, 0, i == 0, i == 69, 0, 64, false, false});
  EXPECT_TRUE(f.output().overflow);
  EXPECT_EQ(f.output().drop_count, 0);  // the frame was kept; its last 6 words were lost
  f.tick(FrameFifoInput{false, 0, false, false, 0, 64, false, true});
  for (int i = 0; i < 3; ++i) f.tick(FrameFifoInput{});
  EXPECT_FALSE(f.output().overflow);
}

// Ticks every clock: the expiry comes exactly timeout * 1000 ticks after the kick.
TEST(Watchdog, ExpiresExactlyTimeoutMillisecondsAfterTheKick) {
  for (std::uint16_t timeout : {1, 2, 7}) {
    Watchdog w;
    w.tick(WatchdogInput{false, timeout, true, Watchdog::kKickValue});
    std::uint64_t ticks = 0;
    while (!w.expired()) {
      w.tick(WatchdogInput{true, timeout, false, 0});
      ++ticks;
      ASSERT_LE(ticks, 1000u * timeout);
    }
    EXPECT_EQ(ticks, 1000u * timeout);
    // Sticky through wrong keys and the key without the strobe; cleared by a kick.
    w.tick(WatchdogInput{true, timeout, true, 0x1234});
    w.tick(WatchdogInput{true, timeout, false, Watchdog::kKickValue});
    EXPECT_TRUE(w.expired());
    w.tick(WatchdogInput{true, 0, false, 0});  // off keeps it
    EXPECT_TRUE(w.expired());
    w.tick(WatchdogInput{true, timeout, true, Watchdog::kKickValue});
    EXPECT_FALSE(w.expired());
  }
}

TEST(Watchdog, OffNeverExpiresAndLoweringExpiresAtOnce) {
  Watchdog w;
  for (int i = 0; i < 100000; ++i) w.tick(WatchdogInput{true, 0, false, 0});
  EXPECT_FALSE(w.expired());
  for (int i = 0; i < 3500; ++i) w.tick(WatchdogInput{true, 10, false, 0});
  EXPECT_FALSE(w.expired());
  w.tick(WatchdogInput{false, 3, false, 0});  // 3.5 ms counted, the timeout lowered to 3 ms
  EXPECT_TRUE(w.expired());
}

TEST(Timebase, CountsMicrosecondsInClosedForm) {
  Timebase t(100);
  for (std::uint64_t n = 1; n <= 1000000; ++n) {
    t.tick();
    ASSERT_EQ(t.time(), n / 100);
    ASSERT_EQ(t.us_tick(), n % 100 == 0);
  }
}

// An ideal ADC on the pins: bit 15 at cs_n's fall, the next bit after each falling edge of sclk.
TEST(AdcDual, ReadsTheIdealAdcsPairEveryPeriod) {
  AdcDual a;
  std::mt19937_64 rng(5);
  std::uint16_t sin = 0, cos = 0;
  unsigned bit = 0;
  AdcDualOutput prev = a.output();
  std::vector<std::uint64_t> starts;
  int samples = 0;
  for (std::uint64_t c = 0; c < 200000; ++c) {
    AdcDualInput in;
    in.en = true;
    in.period = c < 100000 ? 10 : 150;  // 10 is taken as 68
    in.index = (c / 1000) % 2 == 1;
    if (!prev.cs_n && bit < 16) {
      in.sdo_a = ((sin >> (15 - bit)) & 1u) != 0;
      in.sdo_b = ((cos >> (15 - bit)) & 1u) != 0;
    }
    if (a.tick(in)) {
      starts.push_back(c);
      sin = static_cast<std::uint16_t>(rng());
      cos = static_cast<std::uint16_t>(rng());
      bit = 0;
    }
    const AdcDualOutput& o = a.output();
    if (prev.sclk && !o.sclk && !o.cs_n) ++bit;
    if (o.valid) {
      ++samples;
      ASSERT_EQ(o.sin, sin);
      ASSERT_EQ(o.cos, cos);
      ASSERT_EQ(c - starts.back(), 64u);
    }
    prev = o;
  }
  ASSERT_GT(samples, 1000);
  for (std::size_t i = 1; i < starts.size(); ++i) {
    const std::uint64_t want = starts[i - 1] < 100000 ? 68 : 150;
    if (starts[i - 1] < 100000 && starts[i] >= 100000) continue;  // the period changed in between
    ASSERT_EQ(starts[i] - starts[i - 1], want) << "start " << i;
  }
}

}  // namespace
}  // namespace nf::ref::top
