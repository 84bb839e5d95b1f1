#pragma once
// Bit-accurate reference model of the motor PWM generator nf_pwm (rtl/motor/nf_pwm.sv, contract
// in DESIGN.md "Block contracts"). This is the specification: the RTL under Verilator and the HLS
// kernel in C simulation must produce exactly what PwmCycle produces, every output on every clock.
//
// What the block does:
//   - Counter: centre-aligned up/down. cnt counts 0, 1, ..., top-1 up, holds top-1 one more clock
//     while it turns, counts down to 0 and holds 0 one more clock: a period of exactly 2 top
//     clocks (f_pwm = f_clk / (2 top)). The period starts in the clock after the counter turns up
//     at 0; period_start_o is high in that first clock.
//   - Shadow registers: duty_i is stored on duty_valid_i; at the edge that begins a period the
//     duty stored before that edge and cfg_top_i become the period's duty and top (a duty written
//     in that edge itself takes the period after: the RTL's 100 MHz on iCE40, docs/motor.md).
//     A duty outside -top..+top is clamped to it. top below Traits::kMinTop is taken as kMinTop.
//   - Modulation, sign and magnitude: with duty d > 0 leg A switches (its high side on while
//     cnt + |d| >= top: 2|d| clocks centred on the middle of the period) and leg B's low side is on;
//     d < 0 the same with A and B exchanged; d = 0 both low sides on (the motor terminals shorted).
//     The period start sits in the middle of the low-side conduction of both legs: the clock to
//     sample a low-side current shunt, and the firmware's control interrupt.
//   - Dead time: each leg is a three-state machine (high on, low on, both off) that only goes
//     through "both off", and leaves it only after D = max(cfg_deadtime_i, 1) clocks in it (the
//     value of cfg_deadtime_i at the edge it leaves). In a steady period with 0 < 2|d| - D and
//     2 top - 2|d| - D > 0 the switching leg's high side is on 2|d| - D clocks, its low side
//     2 top - 2|d| - D clocks, both off 2 D clocks.
//   - Turn-off: the gates are forced off (every leg to "both off") at an edge where any of
//       fault_ni low (through the 2-flop synchronizer), the latched fault, enable_i low, the
//       watchdog tripped (or tripping in this edge)
//     holds. fault_ni low latches fault_latched_o until fault_clear_i is high while the
//     synchronized line is high. fault_ni low at edge k: gates off after edge k + 2. enable_i low
//     at edge k: gates off after edge k.
//   - Watchdog (cfg_watchdog_i = N, 0 off): the count of period starts since the last duty_valid_i
//     (or fault_clear_i); a period start with N already counted and no write in that edge trips it:
//     gates off after that edge, watchdog_o high until fault_clear_i. A trip wins over a clear in
//     the same edge.
// Two ways to run it:
//   - PwmCycle:  one call per clock, ports as the RTL has them (the RTL and HLS semantics);
//   - PwmPeriod: one call per PWM period, the gate pattern as run lengths (exact for inputs that
//     are constant through the period but for a turn-off clock); what the plant model uses.

#include <array>
#include <cstdint>

#include "refmodel/motor/pwm_traits.hpp"

namespace nf::ref::pwm {

// The inputs of one clock edge.
struct Input {
  std::uint16_t top = Traits::kDefaultTop;  // cfg_top_i
  std::uint8_t deadtime = 0;                // cfg_deadtime_i
  std::uint8_t watchdog = 0;                // cfg_watchdog_i (0: off)
  std::int16_t duty = 0;                    // duty_i
  bool duty_valid = false;                  // duty_valid_i
  bool enable = false;                      // enable_i
  bool fault_n = true;                      // fault_ni (asynchronous, active low)
  bool fault_clear = false;                 // fault_clear_i
};

// The registered outputs after an edge.
struct Output {
  bool ah = false, al = false, bh = false, bl = false;  // gates, high = switch on
  bool fault_latched = false;                           // fault_latched_o
  bool period_start = false;                            // period_start_o
  bool watchdog = false;                                // watchdog_o
};

// One leg's dead-time state machine: the state shown on its gates and how many clocks it has been
// "both off" (saturating at 255; 0 right after reset).
struct Leg {
  LegState state = LegState::kOff;
  std::uint8_t off = 0;
};

// The leg's next state at one edge, wanting `want` (kOff when forced off), dead time `deadtime`
// (cfg_deadtime_i; max(deadtime, 1) is enforced).
Leg leg_next(const Leg& leg, LegState want, std::uint8_t deadtime);

// The period's modulation from the duty and top in effect.
struct Modulation {
  std::uint16_t top = Traits::kMinTop;  // max(cfg_top_i, kMinTop)
  std::uint16_t cmp = 0;                // min(|duty|, top)
  bool negative = false;                // duty < 0: leg B switches
};
Modulation modulation(std::int16_t duty, std::uint16_t cfg_top);

// What each leg wants at counter value `cnt` (before any turn-off).
LegState want_a(const Modulation& m, std::uint16_t cnt);
LegState want_b(const Modulation& m, std::uint16_t cnt);

class PwmCycle {
 public:
  void reset() { *this = PwmCycle{}; }  // rst_ni low
  // One rising clock edge with `in` at the inputs; the registered outputs after it.
  Output tick(const Input& in);
  const Output& output() const { return out_; }

  // Inside, for tests and the testbench's messages.
  std::uint16_t counter() const { return cnt_; }
  bool counting_up() const { return up_; }
  const Modulation& active() const { return mod_; }
  std::uint16_t watchdog_count() const { return wd_cnt_; }

 private:
  bool meta_ = true, sync_ = true;  // nf_sync2, reset high (line idle)
  bool fault_ = false;
  std::uint16_t cnt_ = 0;
  bool up_ = false;  // reset: counting down at 0, so the first edge begins a period
  Modulation mod_;
  std::int16_t pending_ = 0;
  bool pstart_ = false;
  Leg a_, b_;
  std::uint8_t wd_cnt_ = 0;
  bool wd_ = false;
  Output out_;
};

// ---- Period level ------------------------------------------------------------------------------
//
// The gate pattern of one whole period as run lengths, for a plant model that steps once per
// period (20 k steps per second instead of 100 M). Positions inside a period are edge indices
// p = 0 .. 2 top - 1: edge 0 is the edge at the end of the period_start_o clock, so the state
// after edge p is what the gates show in the period's clock p + 1. PwmPeriod::run() is exact
// (tests/refmodel/pwm_model_test.cpp, PwmPeriod.EqualsTheCycleModelClockForClock, checks it against
// PwmCycle) when through the period: cfg_deadtime_i is constant, and the gates are forced off
// from edge `off_from` on (fault, enable low, watchdog) and not before. For fault_ni falling
// before edge k of the period, off_from is k + kFaultSyncStages; for enable_i low at edge k,
// off_from = k.

struct Segment {
  std::uint32_t begin = 0;  // first edge index
  std::uint32_t end = 0;    // one past the last
  LegState state = LegState::kOff;
};

// At most: LOW, OFF (dead time), HIGH, OFF, LOW, OFF (turn-off), plus the carried-over start.
struct LegPattern {
  std::array<Segment, 10> seg{};
  int count = 0;
};

struct LegCounts {
  std::uint32_t high = 0, low = 0, off = 0;
};

// Clocks of each state in the edge window [begin, end) of a pattern.
LegCounts counts(const LegPattern& p, std::uint32_t begin, std::uint32_t end);

struct PeriodPattern {
  std::uint32_t clocks = 0;  // 2 top
  LegPattern a, b;
};

class PwmPeriod {
 public:
  static constexpr std::uint32_t kNoTurnOff = 0xFFFFFFFFu;

  PwmPeriod() { reset(); }
  // Leg states as after the first edge after reset, the one that begins period 0: both off, one
  // clock counted.
  void reset() { a_ = b_ = Leg{LegState::kOff, 1}; }
  // One period: `duty` and `cfg_top` are what the period takes at its start, `deadtime` holds
  // through it, the gates are forced off from edge `off_from` on (kNoTurnOff: not at all; 0:
  // the whole period).
  PeriodPattern run(std::int16_t duty, std::uint16_t cfg_top, std::uint8_t deadtime,
                    std::uint32_t off_from = kNoTurnOff);

  const Leg& leg_a() const { return a_; }
  const Leg& leg_b() const { return b_; }

 private:
  Leg a_, b_;
};

}  // namespace nf::ref::pwm
