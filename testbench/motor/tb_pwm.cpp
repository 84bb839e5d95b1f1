// Verilator testbench of nf_pwm: the RTL against the bit-accurate cycle model
// nf::ref::pwm::PwmCycle, every output compared on every clock cycle, and the block's safety
// properties checked on every cycle by a monitor written from the contract (not from the model):
//   - never both switches of a leg on;
//   - every switch turn-on preceded by at least max(cfg_deadtime_i, 1) clocks with both switches
//     of its leg off (cfg_deadtime_i of the turn-on edge);
//   - fault_ni low at edge k: every gate off after edge k + 2 and fault_latched_o high, both until
//     an edge with fault_clear_i while the synchronized line (fault_ni two edges earlier) is high;
//   - enable_i low at an edge: every gate off after it;
//   - watchdog (cfg_watchdog_i = N > 0): a period start with N period starts since the last duty
//     write or clear, and no write in it, raises watchdog_o until fault_clear_i; gates off meanwhile;
//   - every period lasts 2 max(top, 1) clocks, top taken at its start.
// The safety checks go to their own scoreboard ("nf_pwm safety"); both verdicts must pass.
// The Verilated model also carries the RTL's properties (the asserts under `ifdef FORMAL that
// formal.pwm proves, docs/formal.md): one failing stops the run with an error.
//
// Stimulus: directed cases (steady duties at 20 kHz around every edge case of the modulation,
// fault pulses at every phase, clears with the line low and high, enable toggles, watchdog trips,
// the longest watchdog settings (208 and 255 periods), dead time changed while a leg is off, the
// longest period with the largest magnitude), then the randomised part: --samples N clock cycles
// (default 2 x 10^7) of random top, dead time, duty (written once per period like the firmware, at
// random, or not at all), enable toggles, fault pulses and clears, watchdog settings, from the
// seed (--seed or NF_SEED, printed at start).
//
//   tb_pwm [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_pwm.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>

#include "refmodel/motor/pwm.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::pwm::Input;
using nf::ref::pwm::Output;
using nf::ref::pwm::PwmCycle;
using nf::ref::pwm::Traits;

std::string describe(const Input& in) {
  std::ostringstream os;
  os << "top " << in.top << " deadtime " << +in.deadtime << " watchdog " << +in.watchdog << " duty " << in.duty
     << " duty_valid " << in.duty_valid << " enable " << in.enable << " fault_n " << in.fault_n << " fault_clear "
     << in.fault_clear;
  return os.str();
}

// The safety monitor's view of the contract (independent of PwmCycle).
struct Monitor {
  std::array<bool, 2> fault_n_hist{true, true};  // fault_ni at edges m-1, m-2
  bool latched = false;
  int starts_since_write = 0;
  bool watchdog = false;
  std::array<int, 2> off_run{0, 0};  // outputs with both switches of the leg off, up to the last
  std::array<std::array<bool, 2>, 2> was_on{};
  std::uint64_t last_start = 0;
  bool have_start = false;
  int period_top = 1;  // max(top, 1) taken at the last period start
};

class PwmBench {
 public:
  PwmBench(const nf::tb::Options& opt, int argc, char** argv)
      : tb_(opt, argc, argv),
        sb_("nf_pwm", opt.inject_mismatch),
        safety_("nf_pwm safety", opt.inject_mismatch),
        rng_(opt.seed) {
    for (const char* p : {"top_1",
                          "top_default_period",
                          "top_above_default",
                          "top_changed_mid_period",
                          "duty_zero_period",
                          "duty_full_period",
                          "duty_clamped",
                          "duty_most_negative",
                          "sign_change",
                          "pulse_shorter_than_deadtime",
                          "deadtime_0",
                          "deadtime_above_100",
                          "deadtime_changed_while_off",
                          "write_in_period_start_edge",
                          "fault_one_clock",
                          "fault_while_on",
                          "fault_cleared",
                          "clear_while_line_low",
                          "enable_low_while_on",
                          "watchdog_trip",
                          "watchdog_cleared",
                          "trip_and_clear_same_edge",
                          "watchdog_long"}) {
      sb_.declare(p);
    }
    tb_.reset();
    model_.reset();
  }

  // One clock: drive `in`, let DUT and model take the edge, compare every output, check safety.
  void cycle(const Input& in) {
    auto& d = tb_.dut();
    d.cfg_top_i = in.top;
    d.cfg_deadtime_i = in.deadtime;
    d.cfg_watchdog_i = in.watchdog;
    d.duty_i = static_cast<std::uint16_t>(in.duty);
    d.duty_valid_i = in.duty_valid;
    d.enable_i = in.enable;
    d.fault_ni = in.fault_n;
    d.fault_clear_i = in.fault_clear;
    const PwmCycle before = model_;
    tb_.tick();
    const Output p = model_.tick(in);
    const std::uint64_t cyc = tb_.cycle() - 1;
    const Output o{d.ah_o != 0,           d.al_o != 0,      d.bh_o != 0, d.bl_o != 0, d.fault_latched_o != 0,
                   d.period_start_o != 0, d.watchdog_o != 0};
    sb_.check(cyc, cyc, [&] { return describe(in); },
              {{"ah_o", o.ah, p.ah},
               {"al_o", o.al, p.al},
               {"bh_o", o.bh, p.bh},
               {"bl_o", o.bl, p.bl},
               {"fault_latched_o", o.fault_latched, p.fault_latched},
               {"period_start_o", o.period_start, p.period_start},
               {"watchdog_o", o.watchdog, p.watchdog}});
    monitor(cyc, in, o);
    observe(before, in, p);
    last_ = p;
  }

  const Output& last() const { return last_; }
  const PwmCycle& model() const { return model_; }
  nf::tb::Rng& rng() { return rng_; }
  bool failed() const { return !sb_.ok() || !safety_.ok(); }
  std::uint64_t cycles() const { return tb_.cycle(); }
  void cover(const std::string& point, bool hit) { sb_.cover(point, hit); }

  int finish() {
    std::cout << "tb_pwm: " << tb_.cycle() << " cycles, " << periods_ << " periods, " << turn_ons_
              << " switch turn-ons, " << static_cast<std::uint64_t>(tb_.cycles_per_second())
              << " simulated cycles/s (DUT + model + checks)\n";
    const int a = sb_.verdict(std::cout);
    const int b = safety_.verdict(std::cout);
    return a != 0 || b != 0 ? 1 : 0;
  }

 private:
  void monitor(std::uint64_t m, const Input& in, const Output& o) {
    Monitor& s = mon_;
    const bool low2 = !s.fault_n_hist[1];  // what the synchronizer shows at this edge
    s.latched = low2 || (s.latched && !(in.fault_clear && !low2));
    bool trip = false;
    if (o.period_start) {
      trip = in.watchdog != 0 && !in.duty_valid && s.starts_since_write >= in.watchdog;
    }
    if (in.duty_valid || in.fault_clear)
      s.starts_since_write = 0;
    else if (o.period_start)
      s.starts_since_write = std::min(s.starts_since_write + 1, 255);
    s.watchdog = trip || (s.watchdog && !in.fault_clear);
    s.fault_n_hist[1] = s.fault_n_hist[0];
    s.fault_n_hist[0] = in.fault_n;

    const bool on[2][2] = {{o.ah, o.al}, {o.bh, o.bl}};
    const bool any = o.ah || o.al || o.bh || o.bl;
    const int dead = std::max<int>(in.deadtime, Traits::kMinDeadtime);
    std::array<bool, 2> dead_ok{true, true};
    for (int leg = 0; leg < 2; ++leg) {
      for (int sw = 0; sw < 2; ++sw) {
        if (on[leg][sw] && !s.was_on[leg][sw]) {
          dead_ok[leg] = dead_ok[leg] && s.off_run[leg] >= dead;
          ++turn_ons_;
        }
        s.was_on[leg][sw] = on[leg][sw];
      }
      s.off_run[leg] = (on[leg][0] || on[leg][1]) ? 0 : s.off_run[leg] + 1;
    }
    safety_.check(m, m, [&] { return describe(in); },
                  {{"a_both_on", o.ah && o.al, 0},
                   {"b_both_on", o.bh && o.bl, 0},
                   {"a_deadtime_kept", dead_ok[0], 1},
                   {"b_deadtime_kept", dead_ok[1], 1},
                   {"on_while_fault", any && s.latched, 0},
                   {"fault_latched_o", o.fault_latched, s.latched},
                   {"on_while_disabled", any && !in.enable, 0},
                   {"on_while_watchdog", any && s.watchdog, 0},
                   {"watchdog_o", o.watchdog, s.watchdog}});
    if (o.period_start) {
      if (s.have_start) {
        const auto clocks = static_cast<std::int64_t>(m - s.last_start);
        safety_.check(m, m, [&] { return "period length, " + describe(in); },
                      {{"period_clocks", clocks, 2 * s.period_top}});
        ++periods_;
      }
      s.have_start = true;
      s.last_start = m;
      s.period_top = std::max<int>(in.top, 1);
    }
  }

  // Coverage, from the model's view (which the DUT matched, or the check above failed).
  void observe(const PwmCycle& before, const Input& in, const Output& p) {
    const bool wrap = p.period_start;
    const auto& mod = before.active();
    if (wrap) {
      const auto& next = model_.active();
      const std::int32_t duty_in = in.duty_valid ? in.duty : pending_;
      sb_.cover("top_1", mod.top == 1);
      sb_.cover("top_default_period", mod.top == Traits::kDefaultTop);
      sb_.cover("top_above_default", mod.top > 10000);
      sb_.cover("duty_zero_period", mod.cmp == 0 && in.enable);
      sb_.cover("duty_full_period", mod.cmp == mod.top && mod.top > 1 && in.enable);
      sb_.cover("duty_clamped", std::abs(duty_in) > next.top);
      sb_.cover("duty_most_negative", duty_in == -32768);
      sb_.cover("sign_change", next.negative != mod.negative && next.cmp != 0 && mod.cmp != 0 && in.enable);
      sb_.cover("pulse_shorter_than_deadtime", next.cmp > 0 && 2 * next.cmp < in.deadtime && in.enable);
      sb_.cover("write_in_period_start_edge", in.duty_valid);
      if (top_at_wrap_ != in.top) top_changed_in_period_ = false;
    }
    if (!wrap && in.top != top_seen_) sb_.cover("top_changed_mid_period");
    top_seen_ = in.top;
    if (in.duty_valid) pending_ = in.duty;
    const bool any_before = last_.ah || last_.al || last_.bh || last_.bl;
    sb_.cover("deadtime_0", in.deadtime == 0 && any_before);
    sb_.cover("deadtime_above_100", in.deadtime > 100 && any_before);
    if (!last_.ah && !last_.al && in.deadtime != dead_seen_ && in.enable && !p.fault_latched)
      sb_.cover("deadtime_changed_while_off");
    dead_seen_ = in.deadtime;
    // Faults.
    if (!in.fault_n && prev_fault_n_) fault_start_ = tb_.cycle();
    if (in.fault_n && !prev_fault_n_ && tb_.cycle() - fault_start_ == 1) sb_.cover("fault_one_clock");
    if (!in.fault_n && any_before) sb_.cover("fault_while_on");
    prev_fault_n_ = in.fault_n;
    sb_.cover("fault_cleared", last_.fault_latched && !p.fault_latched);
    sb_.cover("clear_while_line_low", in.fault_clear && last_.fault_latched && p.fault_latched);
    sb_.cover("enable_low_while_on", !in.enable && any_before);
    sb_.cover("watchdog_trip", p.watchdog && !last_.watchdog);
    sb_.cover("watchdog_cleared", !p.watchdog && last_.watchdog);
    sb_.cover("trip_and_clear_same_edge", p.watchdog && in.fault_clear);
  }

  nf::tb::Testbench<Vnf_pwm> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Scoreboard safety_;
  PwmCycle model_;
  nf::tb::Rng rng_;
  Monitor mon_;
  Output last_;
  std::int32_t pending_ = 0;
  std::uint16_t top_seen_ = 0, top_at_wrap_ = 0;
  bool top_changed_in_period_ = false;
  std::uint8_t dead_seen_ = 0;
  bool prev_fault_n_ = true;
  std::uint64_t fault_start_ = 0;
  std::uint64_t periods_ = 0, turn_ons_ = 0;
};

// ---- Stimulus --------------------------------------------------------------------------------

// The firmware's view: a configuration, and a duty written once per period, `offset` clocks after
// each period start.
struct Drive {
  Input in;
  int offset = 100;
  bool write_each_period = true;
  double random_write = 0.0;  // probability per clock of an extra write
  std::int16_t duty = 0;
};

void run(PwmBench& b, Drive& dr, std::uint64_t clocks) {
  std::uint64_t since_start = 0;
  for (std::uint64_t i = 0; i < clocks; ++i) {
    Input in = dr.in;
    if (b.last().period_start) since_start = 0;
    in.duty = dr.duty;
    in.duty_valid = (dr.write_each_period && since_start == static_cast<std::uint64_t>(dr.offset)) ||
                    (dr.random_write > 0 && b.rng().chance(dr.random_write));
    b.cycle(in);
    ++since_start;
  }
}

void steady_duties(PwmBench& b) {
  Drive dr;
  dr.in.top = Traits::kDefaultTop;
  dr.in.deadtime = 50;
  dr.in.enable = true;
  dr.offset = 500;
  for (const int d : {0,    1,    -1,   24,   25,   26,    -26,  1000,  -1000, 1249,   1250,
                      2474, 2475, 2476, 2499, 2500, -2500, 2501, -2501, 32767, -32768, 0}) {
    dr.duty = static_cast<std::int16_t>(d);
    run(b, dr, 3 * 2 * Traits::kDefaultTop);
  }
}

void small_tops(PwmBench& b) {
  Drive dr;
  dr.in.enable = true;
  dr.offset = 0;
  for (const int top : {0, 1, 2, 3, 5, 8}) {
    dr.in.top = static_cast<std::uint16_t>(top);
    for (const int dead : {0, 1, 2, 7}) {
      dr.in.deadtime = static_cast<std::uint8_t>(dead);
      for (int d = -top - 1; d <= top + 1; ++d) {
        dr.duty = static_cast<std::int16_t>(d);
        run(b, dr, 40);
      }
    }
  }
}

void fault_pulses(PwmBench& b) {
  Drive dr;
  dr.in.top = 200;
  dr.in.deadtime = 10;
  dr.in.enable = true;
  dr.duty = 150;
  run(b, dr, 1000);
  for (int phase = 0; phase < 400; phase += 7) {
    run(b, dr, static_cast<std::uint64_t>(phase));
    for (const int len : {1, 2, 5}) {
      dr.in.fault_n = false;
      run(b, dr, static_cast<std::uint64_t>(len));
      dr.in.fault_n = true;
      run(b, dr, 30);
      // A clear while the line is low keeps it latched; with the line high it clears.
      dr.in.fault_n = false;
      run(b, dr, 3);
      dr.in.fault_clear = true;
      run(b, dr, 2);
      dr.in.fault_clear = false;
      dr.in.fault_n = true;
      run(b, dr, 1);
      dr.in.fault_clear = true;  // one clock after the line rose: the synchronizer still shows it low
      run(b, dr, 1);
      dr.in.fault_clear = false;
      run(b, dr, 5);
      dr.in.fault_clear = true;
      run(b, dr, 1);
      dr.in.fault_clear = false;
      run(b, dr, 450);
    }
  }
}

void enable_toggles(PwmBench& b) {
  Drive dr;
  dr.in.top = 64;
  dr.in.deadtime = 6;
  dr.in.enable = true;
  dr.duty = -40;
  for (int k = 1; k < 200; ++k) {
    run(b, dr, static_cast<std::uint64_t>(k));
    dr.in.enable = false;
    run(b, dr, static_cast<std::uint64_t>(1 + k % 9));
    dr.in.enable = true;
  }
}

void watchdog(PwmBench& b) {
  Drive dr;
  dr.in.top = 30;
  dr.in.deadtime = 3;
  dr.in.enable = true;
  dr.duty = 20;
  for (const int n : {1, 2, 5}) {
    dr.in.watchdog = static_cast<std::uint8_t>(n);
    dr.write_each_period = true;
    run(b, dr, 600);
    dr.write_each_period = false;  // the firmware stops
    run(b, dr, static_cast<std::uint64_t>(60 * (n + 2)));
    dr.write_each_period = true;  // writes alone do not restart it
    run(b, dr, 300);
    dr.in.fault_clear = true;
    run(b, dr, 1);
    dr.in.fault_clear = false;
    run(b, dr, 300);
    // A clear in the very edge that trips: the trip wins.
    dr.write_each_period = false;
    for (std::uint64_t i = 0; i < 2000 && !b.last().watchdog; ++i) {
      Input in = dr.in;
      in.duty = dr.duty;
      const auto& m = b.model();
      in.fault_clear = !m.counting_up() && m.counter() == 0 && m.watchdog_count() >= n;
      b.cycle(in);
    }
    dr.in.fault_clear = true;
    run(b, dr, 1);
    dr.in.fault_clear = false;
  }
  dr.in.watchdog = 0;
  dr.write_each_period = true;
  run(b, dr, 200);
}

// The longest watchdog settings at a short period (top 4: 8 clocks): 208 (bits 7, 6 and 4, which
// the short settings above and in the random part leave at 0) and 255 (the 8-bit count of period
// starts at its top) must trip it, not before n - 1 periods without a write and after n + 2 (the
// exact period start: the model and the monitor, every clock).
void watchdog_long(PwmBench& b) {
  Drive dr;
  dr.in.top = 4;
  dr.in.deadtime = 1;
  dr.in.enable = true;
  dr.duty = 2;
  dr.offset = 0;
  for (const int n : {208, 255}) {
    dr.in.watchdog = static_cast<std::uint8_t>(n);
    dr.write_each_period = true;
    run(b, dr, 200);
    dr.write_each_period = false;  // the firmware stops
    run(b, dr, static_cast<std::uint64_t>(8 * (n - 1)));
    const bool early = b.last().watchdog;
    run(b, dr, 8 * 3);
    b.cover("watchdog_long", !early && b.last().watchdog);
    dr.in.fault_clear = true;
    run(b, dr, 1);
    dr.in.fault_clear = false;
  }
  dr.in.watchdog = 0;
  dr.write_each_period = true;
  run(b, dr, 200);
}

void deadtime_changes(PwmBench& b) {
  Drive dr;
  dr.in.top = 100;
  dr.in.enable = true;
  dr.duty = 60;
  dr.in.deadtime = 20;
  for (int i = 0; i < 400; ++i) {
    dr.in.deadtime = static_cast<std::uint8_t>(b.rng().range(0, 40));
    run(b, dr, static_cast<std::uint64_t>(b.rng().range(1, 30)));
  }
  dr.in.deadtime = 255;  // longer than the pulses
  run(b, dr, 3000);
  dr.in.top = 65535;  // one longest period, both states
  dr.duty = 30000;
  run(b, dr, 3 * 131070);
  dr.duty = -32768;  // and the largest magnitude: |duty| = 2^15 below the top (the compare's bit 15)
  run(b, dr, 2 * 131070);
}

// ---- Randomised part ---------------------------------------------------------------------------

void randomised(PwmBench& b, std::uint64_t clocks) {
  nf::tb::Rng& r = b.rng();
  std::uint64_t done = 0;
  while (done < clocks) {
    Drive dr;
    const int kind = static_cast<int>(r.range(0, 99));
    dr.in.top = static_cast<std::uint16_t>(kind < 45   ? r.range(0, 64)
                                           : kind < 80 ? r.range(65, 600)
                                           : kind < 95 ? Traits::kDefaultTop
                                                       : r.range(600, 9000));
    dr.in.deadtime = static_cast<std::uint8_t>(r.chance(0.1) ? r.range(0, 255) : r.range(0, 20));
    dr.in.watchdog = static_cast<std::uint8_t>(r.chance(0.4) ? r.range(1, 8) : 0);
    dr.in.enable = !r.chance(0.05);
    dr.offset = static_cast<int>(r.range(0, 2 * std::max<int>(dr.in.top, 1) - 1));
    dr.write_each_period = r.chance(0.8);
    dr.random_write = r.chance(0.3) ? r.uniform() * 0.01 : 0.0;
    const int top = std::max<int>(dr.in.top, 1);
    // A segment of 2 k to 200 k clocks (at least 4 periods): thousands of periods at a small top.
    const std::uint64_t len = std::min<std::uint64_t>(
        clocks - done, std::max<std::uint64_t>(static_cast<std::uint64_t>(r.range(2000, 200000)),
                                               8ull * static_cast<std::uint64_t>(top)));
    const double p_fault = r.chance(0.3) ? 2e-4 : 0.0;
    const double p_clear = r.chance(0.5) ? 2e-3 : 1e-5;
    const double p_enable = r.chance(0.3) ? 1e-3 : 0.0;
    const double p_config = r.chance(0.2) ? 1e-3 : 0.0;
    std::uint64_t since_start = 0;
    int fault_left = 0;
    for (std::uint64_t i = 0; i < len; ++i) {
      if (b.last().period_start) {
        since_start = 0;
        const int choice = static_cast<int>(r.range(0, 9));
        dr.duty = static_cast<std::int16_t>(choice == 0   ? r.range(-32768, 32767)
                                            : choice == 1 ? 0
                                            : choice == 2 ? (r.chance(0.5) ? top : -top)
                                            : choice == 3 ? r.range(-dr.in.deadtime, dr.in.deadtime)
                                                          : r.range(-top - 3, top + 3));
      }
      if (p_config > 0 && r.chance(p_config)) {
        if (r.chance(0.5))
          dr.in.top = static_cast<std::uint16_t>(std::max(1, top + static_cast<int>(r.range(-3, 3))));
        else
          dr.in.deadtime = static_cast<std::uint8_t>(r.range(0, 30));
      }
      if (p_enable > 0 && r.chance(p_enable)) dr.in.enable = !dr.in.enable;
      if (fault_left == 0 && p_fault > 0 && r.chance(p_fault))
        fault_left = static_cast<int>(r.chance(0.5) ? 1 : r.range(2, 50));
      Input in = dr.in;
      in.duty = dr.duty;
      in.duty_valid = (dr.write_each_period && since_start == static_cast<std::uint64_t>(dr.offset)) ||
                      (dr.random_write > 0 && r.chance(dr.random_write));
      in.fault_n = fault_left == 0;
      if (fault_left > 0) --fault_left;
      in.fault_clear = r.chance(p_clear);
      b.cycle(in);
      ++since_start;
    }
    done += len;
    if (b.failed()) break;  // the first mismatch is kept; no need to run on
  }
}

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_pwm");
  PwmBench b(opt, argc, argv);
  steady_duties(b);
  small_tops(b);
  fault_pulses(b);
  enable_toggles(b);
  watchdog(b);
  watchdog_long(b);
  deadtime_changes(b);
  const std::uint64_t directed = b.cycles();
  const std::uint64_t samples = opt.samples != 0 ? opt.samples : 20'000'000;
  randomised(b, samples);
  std::cout << "tb_pwm: " << directed << " directed cycles, " << b.cycles() - directed << " random cycles\n";
  return b.finish();
}
