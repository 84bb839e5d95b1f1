// The PWM refmodel against independent statements of what it must do: the period and its strobe,
// the average output against the ideal duty in double precision (the dead-time effect the only
// difference, and exactly the stated one), the shadow register, the safety properties (never both
// switches of a leg on, dead time at least the configured value, fault, enable, watchdog), and
// the period-level run-length model against the cycle model clock for clock.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "refmodel/motor/pwm.hpp"

namespace nf::ref::pwm {
namespace {

Input running(std::uint16_t top, std::uint8_t dead) {
  Input in;
  in.top = top;
  in.deadtime = dead;
  in.enable = true;
  return in;
}

// Runs until the clock after a period start (the outputs of edge 0 of a period are next).
void to_period_start(PwmCycle& m, Input in) {
  in.duty_valid = false;
  for (int i = 0; i < 200000; ++i) {
    if (m.tick(in).period_start) return;
  }
  FAIL() << "no period start";
}

// Top 50, dead time 4: duty written and taken; returns at the clock after the next period start.
Input running_at_duty(PwmCycle& m, std::int16_t duty) {
  Input in = running(50, 4);
  in.duty = duty;
  in.duty_valid = true;
  m.tick(in);
  in.duty_valid = false;
  to_period_start(m, in);
  return in;
}

struct GateCounts {
  int ah = 0, al = 0, bh = 0, bl = 0, a_off = 0, b_off = 0;
};

// Counts the gate states over one period (the outputs after its 2 top edges).
GateCounts one_period(PwmCycle& m, const Input& in) {
  GateCounts c;
  const int clocks = 2 * std::max<int>(in.top, 1);
  for (int i = 0; i < clocks; ++i) {
    const Output o = m.tick(in);
    c.ah += o.ah;
    c.al += o.al;
    c.bh += o.bh;
    c.bl += o.bl;
    c.a_off += !o.ah && !o.al;
    c.b_off += !o.bh && !o.bl;
    EXPECT_EQ(o.period_start, i == clocks - 1) << "edge " << i;
  }
  return c;
}

TEST(PwmCycle, ResetStateIsAllOffAndThePeriodIsTwoTop) {
  for (const std::uint16_t top : {std::uint16_t{1}, std::uint16_t{2}, std::uint16_t{3}, std::uint16_t{7},
                                  std::uint16_t{100}, Traits::kDefaultTop}) {
    PwmCycle m;
    EXPECT_FALSE(m.output().ah || m.output().al || m.output().bh || m.output().bl);
    Input in = running(top, 3);
    // The first edge after reset begins a period (with the top at the inputs).
    EXPECT_TRUE(m.tick(in).period_start);
    std::vector<std::uint64_t> starts;
    for (std::uint64_t c = 1; c < 20ull * top + 10; ++c) {
      if (m.tick(in).period_start) starts.push_back(c);
    }
    ASSERT_GE(starts.size(), 5u);
    for (std::size_t i = 1; i < starts.size(); ++i) EXPECT_EQ(starts[i] - starts[i - 1], 2u * top);
  }
  // 20 kHz at 100 MHz.
  EXPECT_DOUBLE_EQ(Traits::kClockHz / (2.0 * Traits::kDefaultTop), 20000.0);
}

TEST(PwmCycle, TopZeroIsTakenAsOne) {
  PwmCycle m;
  Input in = running(0, 0);
  std::vector<int> starts;
  for (int c = 0; c < 40; ++c)
    if (m.tick(in).period_start) starts.push_back(c);
  ASSERT_GE(starts.size(), 10u);
  for (std::size_t i = 1; i < starts.size(); ++i) EXPECT_EQ(starts[i] - starts[i - 1], 2);
}

// The differential bridge voltage (in units of the supply) that a steady pattern gives when the
// current flows out of the switching leg (so its "both off" clocks conduct through the low-side
// diode): the ideal d / top, less the dead-time effect D / (2 top) once the pulse is longer than D.
TEST(PwmCycle, AverageOutputIsTheIdealDutyLessTheStatedDeadTimeEffect) {
  std::mt19937_64 rng(11);
  for (int n = 0; n < 3000; ++n) {
    const auto top = static_cast<std::uint16_t>(std::uniform_int_distribution<int>(1, n < 2900 ? 300 : 2500)(rng));
    const auto dead = static_cast<std::uint8_t>(std::uniform_int_distribution<int>(0, 40)(rng));
    const int d = std::uniform_int_distribution<int>(-top - 5, top + 5)(rng);
    Input in = running(top, dead);
    in.duty = static_cast<std::int16_t>(d);
    in.duty_valid = true;
    PwmCycle m;
    m.tick(in);  // written in the edge that begins the first period
    in.duty_valid = false;
    // After reset the legs stay off for the dead time; then the pattern is steady.
    for (int w = 0; w <= (dead + 2) / (2 * top) + 1; ++w) one_period(m, in);
    const GateCounts c = one_period(m, in);
    const double clocks = 2.0 * top;
    const double ideal = std::clamp(static_cast<double>(d) / top, -1.0, 1.0);
    const int mag = std::min(std::abs(d), static_cast<int>(top));
    const int dead_eff = std::max<int>(dead, 1);
    // Switching leg: high = the high side plus nothing; "both off" counts as low.
    const int sw_high = d >= 0 ? c.ah : c.bh;
    const int fixed_high = d >= 0 ? c.bh : c.ah;
    const double v = (d >= 0 ? 1.0 : -1.0) * (sw_high - fixed_high) / clocks;
    ASSERT_EQ(fixed_high, 0);
    ASSERT_EQ(c.ah + c.al + c.a_off, clocks);
    ASSERT_EQ(c.bh + c.bl + c.b_off, clocks);
    if (mag == 0) {
      ASSERT_EQ(c.al, clocks);  // both low sides on, no switching at all
      ASSERT_EQ(c.bl, clocks);
    } else if (mag == top) {
      ASSERT_EQ(sw_high, clocks);  // 100 %: no switching either
    } else if (2 * mag > dead_eff && 2 * (top - mag) > dead_eff) {
      ASSERT_NEAR(v, ideal - (d > 0 ? 1 : -1) * dead_eff / clocks, 1e-12)
          << "top " << top << " d " << d << " D " << +dead;
      ASSERT_EQ(d >= 0 ? c.a_off : c.b_off, 2 * dead_eff);
    }
    ASSERT_LE(std::abs(v - ideal), dead_eff / static_cast<double>(top) + 1e-12);
  }
}

TEST(PwmCycle, DutyTakesEffectAtTheNextPeriodStartOnly) {
  PwmCycle m;
  const Input in = running_at_duty(m, 20);
  const GateCounts before = one_period(m, in);
  EXPECT_EQ(before.ah, 2 * 20 - 4);
  // A new duty written in the middle of a period changes nothing before the next period start.
  std::vector<Output> expected, got;
  {
    PwmCycle ref = m;
    for (int i = 0; i < 100; ++i) expected.push_back(ref.tick(in));
  }
  for (int i = 0; i < 100; ++i) {
    Input w = in;
    if (i == 37) {
      w.duty = -45;
      w.duty_valid = true;
    }
    got.push_back(m.tick(w));
  }
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(got[static_cast<std::size_t>(i)].ah, expected[static_cast<std::size_t>(i)].ah) << i;
    EXPECT_EQ(got[static_cast<std::size_t>(i)].al, expected[static_cast<std::size_t>(i)].al) << i;
    EXPECT_EQ(got[static_cast<std::size_t>(i)].bh, expected[static_cast<std::size_t>(i)].bh) << i;
  }
  EXPECT_TRUE(got.back().period_start);
  const GateCounts after = one_period(m, in);
  EXPECT_EQ(after.bh, 2 * 45 - 4);
  EXPECT_EQ(after.ah, 0);
}

TEST(PwmCycle, DutyWrittenInAPeriodsFirstEdgeTakesThePeriodAfter) {
  PwmCycle m;
  const Input in = running_at_duty(m, 20);
  // A period at duty 20 whose last edge, the one that begins the next period, writes -45.
  const int clocks = 2 * in.top;
  for (int i = 0; i < clocks; ++i) {
    Input w = in;
    if (i == clocks - 1) {
      w.duty = -45;
      w.duty_valid = true;
    }
    EXPECT_EQ(m.tick(w).period_start, i == clocks - 1) << i;
  }
  const GateCounts next = one_period(m, in);  // still 20
  EXPECT_EQ(next.ah, 2 * 20 - 4);
  EXPECT_EQ(next.bh, 0);
  const GateCounts after = one_period(m, in);  // -45 from the period after
  EXPECT_EQ(after.bh, 2 * 45 - 4);
  EXPECT_EQ(after.ah, 0);
}

// Never both switches of a leg on; every switch turn-on preceded by at least max(D, 1) clocks with
// both off, D the value at the turn-on edge; random duty, top and dead time changing at any clock.
TEST(PwmCycle, SafetyPropertiesHoldOnRandomStimulus) {
  std::mt19937_64 rng(12);
  PwmCycle m;
  Input in = running(40, 5);
  int off_run[2] = {0, 0};
  bool was_on[2][2] = {{false, false}, {false, false}};
  int turn_ons = 0;
  for (int c = 0; c < 2000000; ++c) {
    if (rng() % 500 == 0) in.top = static_cast<std::uint16_t>(rng() % 120);
    if (rng() % 300 == 0) in.deadtime = static_cast<std::uint8_t>(rng() % 30);
    in.duty_valid = rng() % 20 == 0;
    in.duty = static_cast<std::int16_t>(static_cast<int>(rng() % 300) - 150);
    in.enable = rng() % 4000 != 0 ? in.enable || rng() % 50 == 0 : false;
    in.fault_n = rng() % 20000 != 0;
    in.fault_clear = rng() % 1000 == 0;
    const int dead = std::max<int>(in.deadtime, 1);
    const Output o = m.tick(in);
    const bool on[2][2] = {{o.ah, o.al}, {o.bh, o.bl}};
    for (int leg = 0; leg < 2; ++leg) {
      ASSERT_FALSE(on[leg][0] && on[leg][1]) << "cycle " << c;
      for (int sw = 0; sw < 2; ++sw) {
        if (on[leg][sw] && !was_on[leg][sw]) {
          ASSERT_GE(off_run[leg], dead) << "cycle " << c << " leg " << leg;
          ++turn_ons;
        }
        was_on[leg][sw] = on[leg][sw];
      }
      off_run[leg] = (on[leg][0] || on[leg][1]) ? 0 : off_run[leg] + 1;
    }
  }
  EXPECT_GT(turn_ons, 10000);
}

TEST(PwmCycle, FaultTurnsEveryGateOffThreeEdgesAfterTheLineFallsAndLatches) {
  PwmCycle m;
  Input in = running(100, 2);
  in.duty = 100;  // 100 %: leg A high side on, B low side on, steadily
  in.duty_valid = true;
  m.tick(in);
  in.duty_valid = false;
  for (int i = 0; i < 500; ++i) m.tick(in);
  ASSERT_TRUE(m.output().ah && m.output().bl);
  in.fault_n = false;  // one clock low
  Output o = m.tick(in);
  in.fault_n = true;
  EXPECT_TRUE(o.ah && !o.fault_latched);  // edge k: in the first synchronizer flop
  o = m.tick(in);
  EXPECT_TRUE(o.ah && !o.fault_latched);  // edge k + 1: in the second
  o = m.tick(in);
  EXPECT_FALSE(o.ah || o.al || o.bh || o.bl);  // edge k + 2: every gate off
  EXPECT_TRUE(o.fault_latched);
  static_assert(Traits::kFaultToGatesOff == 3, "the latency stated in the traits");
  for (int i = 0; i < 1000; ++i) {
    o = m.tick(in);
    ASSERT_FALSE(o.ah || o.al || o.bh || o.bl);
    ASSERT_TRUE(o.fault_latched);
  }
  // A clear while the line is low does not clear.
  in.fault_n = false;
  for (int i = 0; i < 5; ++i) m.tick(in);
  in.fault_clear = true;
  o = m.tick(in);
  o = m.tick(in);
  EXPECT_TRUE(o.fault_latched);
  // Line high again: the clear takes once the synchronizer shows it high.
  in.fault_clear = false;
  in.fault_n = true;
  m.tick(in);
  m.tick(in);
  in.fault_clear = true;
  o = m.tick(in);
  EXPECT_FALSE(o.fault_latched);
  in.fault_clear = false;
  bool back_on = false;
  for (int i = 0; i < 400; ++i) back_on = back_on || m.tick(in).ah;
  EXPECT_TRUE(back_on);
}

TEST(PwmCycle, EnableLowTurnsEveryGateOffAtTheNextEdge) {
  PwmCycle m;
  Input in = running(30, 3);
  in.duty = -10;
  in.duty_valid = true;
  for (int i = 0; i < 300; ++i) {
    m.tick(in);
    in.duty_valid = false;
  }
  for (int k = 0; k < 60; ++k) {
    in.enable = false;
    const Output o = m.tick(in);
    EXPECT_FALSE(o.ah || o.al || o.bh || o.bl);
    EXPECT_FALSE(o.fault_latched);
    in.enable = true;
    for (int i = 0; i < k; ++i) m.tick(in);
  }
}

TEST(PwmCycle, WatchdogTripsWhenNPeriodsPassWithoutAWrite) {
  for (const std::uint8_t n : {std::uint8_t{1}, std::uint8_t{3}, std::uint8_t{255}}) {
    PwmCycle m;
    Input in = running(20, 2);
    in.watchdog = n;
    in.duty = 10;
    // A write in every period: never trips.
    for (int p = 0; p < 300; ++p) {
      for (int i = 0; i < 40; ++i) {
        in.duty_valid = i == 7;
        ASSERT_FALSE(m.tick(in).watchdog);
      }
    }
    // The writes stop in the middle of a period: N further period starts pass, the next trips.
    in.duty_valid = false;
    int starts = 0;
    Output o;
    while (!(o = m.tick(in)).watchdog) {
      starts += o.period_start;
      ASSERT_LE(starts, n + 1);
    }
    EXPECT_EQ(starts, n);
    EXPECT_TRUE(o.period_start);  // the trip is at a period start
    o = m.tick(in);
    EXPECT_FALSE(o.ah || o.al || o.bh || o.bl);
    // A write does not untrip; fault_clear_i does.
    in.duty_valid = true;
    for (int i = 0; i < 100; ++i) ASSERT_TRUE(m.tick(in).watchdog);
    in.fault_clear = true;
    EXPECT_FALSE(m.tick(in).watchdog);
  }
  // 0 is off.
  PwmCycle m;
  Input in = running(5, 1);
  for (int i = 0; i < 100000; ++i) ASSERT_FALSE(m.tick(in).watchdog);
}

// ---- Period level against the cycle model ------------------------------------------------------

LegState shown(const Output& o, bool leg_b) {
  const bool h = leg_b ? o.bh : o.ah, l = leg_b ? o.bl : o.al;
  return h ? LegState::kHigh : (l ? LegState::kLow : LegState::kOff);
}

LegState state_at(const LegPattern& p, std::uint32_t edge) {
  for (int i = 0; i < p.count; ++i) {
    const Segment& s = p.seg[static_cast<std::size_t>(i)];
    if (edge >= s.begin && edge < s.end) return s.state;
  }
  return static_cast<LegState>(3);  // a hole: fails every comparison
}

TEST(PwmPeriod, EqualsTheCycleModelClockForClock) {
  std::mt19937_64 rng(13);
  PwmCycle cyc;
  PwmPeriod per;
  Input in = running(30, 3);
  in.duty_valid = true;
  in.duty = 0;
  // Period 0 begins with the first edge after reset.
  ASSERT_TRUE(cyc.tick(in).period_start);
  std::int16_t duty = 0;  // in effect this period
  std::uint16_t top = in.top;
  bool fault_latched = false;
  int periods_checked = 0, turn_offs = 0, faults = 0;
  for (int period = 0; period < 40000; ++period) {
    // This period: dead time, and perhaps a turn-off (enable low or a fault pulse) at some edge.
    const std::uint32_t clocks = 2u * std::max<std::uint16_t>(top, 1);
    in.deadtime = static_cast<std::uint8_t>(rng() % 4 == 0 ? rng() % 60 : rng() % 8);
    const int event = static_cast<int>(rng() % 10);
    const std::uint32_t at = static_cast<std::uint32_t>(rng() % clocks);
    std::uint32_t off_from = fault_latched ? 0 : PwmPeriod::kNoTurnOff;
    if (!fault_latched && event == 0) off_from = at;  // enable low
    const bool pulse = !fault_latched && event == 1 && at + Traits::kFaultSyncStages < clocks;
    if (pulse) off_from = at + Traits::kFaultSyncStages;  // fault
    const bool clear_at_end = fault_latched && rng() % 3 == 0;
    // The next period's duty and top, written at a random edge of this one but its last (the next
    // period's first: a duty written there takes the period after, DutyWrittenInAPeriodsFirstEdge...).
    const std::uint32_t write_at = static_cast<std::uint32_t>(rng() % (clocks - 1));
    const auto next_duty = static_cast<std::int16_t>(static_cast<int>(rng() % 160) - 80);
    const auto next_top = static_cast<std::uint16_t>(rng() % 8 == 0 ? rng() % 80 : top);
    const PeriodPattern pat = per.run(duty, top, in.deadtime, off_from);
    ASSERT_EQ(pat.clocks, clocks);
    bool new_fault = false;
    for (std::uint32_t e = 0; e < clocks; ++e) {
      Input x = in;
      x.duty_valid = e == write_at;
      x.duty = next_duty;
      x.top = next_top;  // cfg_top_i is only taken at the period start
      x.enable = !(event == 0 && !fault_latched && e >= at);
      x.fault_n = !(pulse && e == at);
      x.fault_clear = clear_at_end && e == clocks - 1;
      if (!x.fault_n && off_from != PwmPeriod::kNoTurnOff) new_fault = true;
      const Output o = cyc.tick(x);
      ASSERT_EQ(shown(o, false), state_at(pat.a, e)) << "period " << period << " edge " << e;
      ASSERT_EQ(shown(o, true), state_at(pat.b, e)) << "period " << period << " edge " << e;
      ASSERT_EQ(o.period_start, e == clocks - 1);
    }
    ++periods_checked;
    turn_offs += off_from != PwmPeriod::kNoTurnOff;
    faults += new_fault;
    if (new_fault) fault_latched = true;
    if (clear_at_end) fault_latched = false;
    ASSERT_EQ(cyc.output().fault_latched, fault_latched) << "period " << period;
    duty = next_duty;
    top = next_top;
  }
  EXPECT_EQ(periods_checked, 40000);
  EXPECT_GT(turn_offs, 5000);
  EXPECT_GT(faults, 500);
}

TEST(PwmPeriod, CountsInAWindowAddUp) {
  PwmPeriod per;
  per.run(0, 2500, 50);
  const PeriodPattern p = per.run(1000, 2500, 50);
  const LegCounts a = counts(p.a, 0, p.clocks);
  EXPECT_EQ(a.high, 2000u - 50u);
  EXPECT_EQ(a.low, 5000u - 2000u - 50u);
  EXPECT_EQ(a.off, 100u);
  const LegCounts b = counts(p.b, 0, p.clocks);
  EXPECT_EQ(b.low, 5000u);
  LegCounts sum;
  for (std::uint32_t w = 0; w < p.clocks; w += 500) {
    const LegCounts c = counts(p.a, w, w + 500);
    sum.high += c.high;
    sum.low += c.low;
    sum.off += c.off;
  }
  EXPECT_EQ(sum.high, a.high);
  EXPECT_EQ(sum.low, a.low);
  EXPECT_EQ(sum.off, a.off);
}

}  // namespace
}  // namespace nf::ref::pwm
