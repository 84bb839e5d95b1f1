#include "refmodel/motor/pwm.hpp"

#include <algorithm>
#include <cassert>

namespace nf::ref::pwm {

Leg leg_next(const Leg& leg, LegState want, std::uint8_t deadtime) {
  const int dead = std::max<int>(deadtime, Traits::kMinDeadtime);
  Leg next = leg;
  if (leg.state == want) {
    // Holding a state; "both off" keeps counting.
  } else if (leg.state != LegState::kOff) {
    next.state = LegState::kOff;  // a switch turns off first, always
  } else if (leg.off >= dead) {
    next.state = want;  // off long enough: the wanted switch may turn on
  }
  if (next.state != LegState::kOff) {
    next.off = 0;
  } else if (leg.state != LegState::kOff) {
    next.off = 1;
  } else {
    next.off = static_cast<std::uint8_t>(std::min(leg.off + 1, 255));
  }
  return next;
}

Modulation modulation(std::int16_t duty, std::uint16_t cfg_top) {
  Modulation m;
  m.top = std::max(cfg_top, Traits::kMinTop);
  const std::int32_t mag = duty < 0 ? -std::int32_t{duty} : std::int32_t{duty};  // 17 bits: -32768 too
  m.cmp = static_cast<std::uint16_t>(std::min<std::int32_t>(mag, m.top));
  m.negative = duty < 0;
  return m;
}

namespace {

// The switching leg's wish: its high side while cnt + cmp >= top (2 cmp clocks of the period).
LegState want_switching(const Modulation& m, std::uint16_t cnt) {
  return std::uint32_t{cnt} + m.cmp >= m.top ? LegState::kHigh : LegState::kLow;
}

Output outputs(const Leg& a, const Leg& b, bool fault, bool pstart, bool wd) {
  Output o;
  o.ah = a.state == LegState::kHigh;
  o.al = a.state == LegState::kLow;
  o.bh = b.state == LegState::kHigh;
  o.bl = b.state == LegState::kLow;
  o.fault_latched = fault;
  o.period_start = pstart;
  o.watchdog = wd;
  return o;
}

}  // namespace

LegState want_a(const Modulation& m, std::uint16_t cnt) { return m.negative ? LegState::kLow : want_switching(m, cnt); }

LegState want_b(const Modulation& m, std::uint16_t cnt) { return m.negative ? want_switching(m, cnt) : LegState::kLow; }

Output PwmCycle::tick(const Input& in) {
  // Everything below reads the registers as they are before the edge.
  const bool line_low = !sync_;
  const bool wrap = !up_ && cnt_ == 0;  // this edge begins a period
  const std::int16_t duty_in = in.duty_valid ? in.duty : pending_;
  // Watchdog: a trip wins over a clear in the same edge, and turns the gates off in that edge.
  const bool wd_trip = in.watchdog != 0 && wrap && !in.duty_valid && wd_cnt_ >= in.watchdog;
  const bool kill = line_low || fault_ || !in.enable || wd_ || wd_trip;

  // Gates.
  const LegState wa = kill ? LegState::kOff : want_a(mod_, cnt_);
  const LegState wb = kill ? LegState::kOff : want_b(mod_, cnt_);
  const Leg a = leg_next(a_, wa, in.deadtime);
  const Leg b = leg_next(b_, wb, in.deadtime);

  // Counter (top of this period; the new one takes effect with the new period).
  std::uint16_t cnt = cnt_;
  bool up = up_;
  if (up_) {
    if (std::uint32_t{cnt_} + 1 >= mod_.top)
      up = false;  // turn: top - 1 is held one more clock
    else
      ++cnt;
  } else {
    if (cnt_ == 0)
      up = true;  // turn: 0 is held one more clock, a new period
    else
      --cnt;
  }

  // Watchdog count.
  std::uint8_t wd_cnt = wd_cnt_;
  if (in.duty_valid || in.fault_clear)
    wd_cnt = 0;
  else if (wrap && wd_cnt_ != 255)
    ++wd_cnt;
  const bool wd = wd_trip || (wd_ && !in.fault_clear);

  // Fault latch: set while the synchronized line is low, cleared by fault_clear_i with it high.
  const bool fault = line_low || (fault_ && !(in.fault_clear && sync_));

  // The edge.
  if (wrap) mod_ = modulation(pending_, in.top);  // the duty stored before this edge
  pending_ = duty_in;
  sync_ = meta_;
  meta_ = in.fault_n;
  fault_ = fault;
  cnt_ = cnt;
  up_ = up;
  pstart_ = wrap;
  a_ = a;
  b_ = b;
  wd_cnt_ = wd_cnt;
  wd_ = wd;
  out_ = outputs(a_, b_, fault_, pstart_, wd_);
  return out_;
}

// ---- Period level ------------------------------------------------------------------------------

LegCounts counts(const LegPattern& p, std::uint32_t begin, std::uint32_t end) {
  LegCounts c;
  for (int i = 0; i < p.count; ++i) {
    const Segment& s = p.seg[static_cast<std::size_t>(i)];
    const std::uint32_t lo = std::max(s.begin, begin), hi = std::min(s.end, end);
    if (hi <= lo) continue;
    const std::uint32_t n = hi - lo;
    switch (s.state) {
      case LegState::kHigh: c.high += n; break;
      case LegState::kLow: c.low += n; break;
      case LegState::kOff: c.off += n; break;
    }
  }
  return c;
}

namespace {

void append(LegPattern& p, std::uint32_t begin, std::uint32_t end, LegState s) {
  if (end <= begin) return;
  if (p.count > 0) {
    Segment& last = p.seg[static_cast<std::size_t>(p.count - 1)];
    if (last.state == s && last.end == begin) {
      last.end = end;
      return;
    }
  }
  assert(p.count < static_cast<int>(p.seg.size()));
  p.seg[static_cast<std::size_t>(p.count++)] = Segment{begin, end, s};
}

// Edges [begin, end) with a constant wish: leg_next() applied end - begin times, in closed form.
void run_constant(Leg& leg, LegState want, std::uint8_t deadtime, std::uint32_t begin, std::uint32_t end,
                  LegPattern& out) {
  const std::uint32_t dead = std::max<std::uint32_t>(deadtime, Traits::kMinDeadtime);
  std::uint32_t at = begin;
  while (at < end) {
    if (leg.state == want) {
      append(out, at, end, want);
      if (want == LegState::kOff)
        leg.off = static_cast<std::uint8_t>(std::min<std::uint32_t>(leg.off + (end - at), 255));
      return;
    }
    if (leg.state != LegState::kOff) {  // one edge to "both off"
      append(out, at, at + 1, LegState::kOff);
      leg = Leg{LegState::kOff, 1};
      ++at;
      continue;
    }
    // Off, wanting a switch on: off until the count reaches the dead time.
    const std::uint32_t wait = leg.off >= dead ? 0 : dead - leg.off;
    const std::uint32_t n = std::min(wait, end - at);
    append(out, at, at + n, LegState::kOff);
    leg.off = static_cast<std::uint8_t>(std::min<std::uint32_t>(leg.off + n, 255));
    at += n;
    if (at < end) {
      append(out, at, end, want);
      leg = Leg{want, 0};
      return;
    }
  }
}

// One leg through a period whose wish is `base` (kLow or kHigh) everywhere but [a, b), where
// it is `mid`, and kOff from off_from on.
void run_leg(Leg& leg, LegState base, LegState mid, std::uint32_t a, std::uint32_t b, std::uint32_t clocks,
             std::uint8_t deadtime, std::uint32_t off_from, LegPattern& out) {
  const std::uint32_t cut = std::min(off_from, clocks);
  const std::uint32_t bounds[] = {0, a, b, clocks};
  const LegState wish[] = {base, mid, base};
  for (int i = 0; i < 3; ++i) {
    const std::uint32_t lo = std::min(bounds[i], cut), hi = std::min(bounds[i + 1], cut);
    run_constant(leg, wish[i], deadtime, lo, hi, out);
  }
  run_constant(leg, LegState::kOff, deadtime, cut, clocks, out);
}

}  // namespace

PeriodPattern PwmPeriod::run(std::int16_t duty, std::uint16_t cfg_top, std::uint8_t deadtime, std::uint32_t off_from) {
  const Modulation m = modulation(duty, cfg_top);
  PeriodPattern p;
  p.clocks = 2u * m.top;
  // The switching leg wants its high side at edges [top - cmp, top + cmp): cnt + cmp >= top
  // (edges p < top count up from 0, edges p >= top count down from top - 1).
  const std::uint32_t lo = static_cast<std::uint32_t>(m.top - m.cmp), hi = std::uint32_t{m.top} + m.cmp;
  Leg& sw = m.negative ? b_ : a_;
  Leg& fixed = m.negative ? a_ : b_;
  LegPattern& sw_out = m.negative ? p.b : p.a;
  LegPattern& fixed_out = m.negative ? p.a : p.b;
  run_leg(sw, LegState::kLow, LegState::kHigh, lo, hi, p.clocks, deadtime, off_from, sw_out);
  run_leg(fixed, LegState::kLow, LegState::kLow, 0, 0, p.clocks, deadtime, off_from, fixed_out);
  return p;
}

}  // namespace nf::ref::pwm
