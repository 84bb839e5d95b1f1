// Verilator testbench of nf_adc_dual (MinPeriod 68, as nf_top): the RTL against
// nf::ref::top::AdcDual, every output every clock (s_sin_o, s_cos_o, s_index_o while s_valid_o),
// with an ADC model on the pins: at cs_n's fall it samples a random pair and puts bit 15 on
// sdo_a/sdo_b, the next bit after each falling edge of sclk, 0 or 1 clock late (its output delay;
// random data on the lines while cs_n is high). Per conversion the testbench checks, apart from
// the model: the sample is the pair the ADC took and the index level (synchronized, at the start);
// 16 rising edges of sclk with cs_n low, cs_n low for 64 clocks, sclk low while cs_n is high;
// starts exactly max(cfg_period_i, 68) clocks apart while cfg_en_i stays high.
// Stimulus: --samples N clocks (default 4*10^6): first three conversions at the longest period,
// 65535 clocks (the timer through all its bits); then phases: periods below the minimum (taken as
// 68), 68..300 and up to 2000, changed mid-phase; cfg_en_i dropped (mid-conversion too) and raised;
// the index toggling slowly and in glitches; resets now and then (mid-conversion too).
//
//   tb_adc_dual [--seed N] [--samples N] [--trace FILE.fst [--trace-from CYCLE]] [--quiet]

#include <Vnf_adc_dual.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iostream>
#include <sstream>
#include <string>

#include "refmodel/top/adc_dual.hpp"
#include "testbench/common/options.hpp"
#include "testbench/common/rng.hpp"
#include "testbench/common/scoreboard.hpp"
#include "testbench/common/testbench.hpp"

namespace {

using nf::ref::top::AdcDual;
using nf::ref::top::AdcDualInput;
using nf::ref::top::AdcDualOutput;

constexpr std::uint16_t kMinPeriod = 68;

std::string describe(const AdcDualInput& in) {
  std::ostringstream os;
  os << "cfg_en_i " << in.en << " cfg_period_i " << in.period << " sdo_a " << in.sdo_a << " sdo_b " << in.sdo_b
     << " index_i " << in.index;
  return os.str();
}

class AdcBench {
 public:
  AdcBench(const nf::tb::Options& opt, int argc, char** argv)
      : tb_(opt, argc, argv), sb_("nf_adc_dual", opt.inject_mismatch), rng_(opt.seed) {
    for (const char* p :
         {"conversion", "period_clamped", "period_above_min", "spacing_checked", "en_off_mid_conversion",
          "period_changed", "index_1", "index_0", "sdo_late", "reset_mid_conversion", "period_65535"}) {
      sb_.declare(p);
    }
    reset();
  }

  void reset() {
    in_.en = false;
    drive();
    if (!model_.output().cs_n) sb_.cover("reset_mid_conversion");
    tb_.reset();
    model_.reset();
    prev_start_ = 0;
    spacing_valid_ = false;
    intended_a_ = intended_b_ = false;
    index_hist_ = 0;  // the synchronizer resets to 0: as if the index had been low
  }

  AdcDualInput& in() { return in_; }
  void set_sdo_late(bool late) { late_ = late; }

  void cycle() {
    auto& d = tb_.dut();
    // The ADC: what it drives now, from the pins as they are after the last edge.
    const AdcDualOutput pins = model_.output();
    bool a, b;
    if (!pins.cs_n) {
      a = ((adc_a_ >> (15 - falls_)) & 1u) != 0 && falls_ < 16;
      b = ((adc_b_ >> (15 - falls_)) & 1u) != 0 && falls_ < 16;
    } else {
      a = rng_.chance(0.5);
      b = rng_.chance(0.5);
    }
    in_.sdo_a = late_ ? intended_a_ : a;
    in_.sdo_b = late_ ? intended_b_ : b;
    intended_a_ = a;
    intended_b_ = b;
    sb_.cover("sdo_late", late_ && !pins.cs_n);
    drive();
    index_hist_ = (index_hist_ << 1) | in_.index;

    const std::uint64_t cyc = tb_.cycle();
    tb_.tick();
    const bool start = model_.tick(in_);
    const AdcDualOutput& o = model_.output();
    const bool v = o.valid;
    sb_.check(cyc, conversions_, [&] { return describe(in_); },
              {{"adc_cs_no", d.adc_cs_no, o.cs_n},
               {"adc_sclk_o", d.adc_sclk_o, o.sclk},
               {"s_valid_o", d.s_valid_o, o.valid},
               {"s_sin_o", v ? d.s_sin_o : 0, v ? o.sin : 0},
               {"s_cos_o", v ? d.s_cos_o : 0, v ? o.cos : 0},
               {"s_index_o", v ? d.s_index_o : 0, v ? o.index : 0}});

    // The conversion as the ADC and the testbench see it.
    en_held_ = en_held_ && in_.en && in_.period == period_at_start_;
    if (start) {
      const std::uint64_t edge = cyc + 1;
      const std::uint16_t want = period_at_start_ < kMinPeriod ? kMinPeriod : period_at_start_;
      if (spacing_valid_ && en_held_) {
        sb_.check(cyc, conversions_, [] { return "conversion start spacing"; },
                  {{"spacing", static_cast<std::int64_t>(edge - prev_start_), want}});
        sb_.cover("spacing_checked");
        sb_.cover("period_clamped", period_at_start_ < kMinPeriod);
        sb_.cover("period_above_min", period_at_start_ > kMinPeriod);
      }
      prev_start_ = edge;
      spacing_valid_ = true;
      en_held_ = true;
      period_at_start_ = in_.period;
      adc_a_ = static_cast<std::uint16_t>(rng_.next());
      adc_b_ = static_cast<std::uint16_t>(rng_.next());
      falls_ = 0;
      rises_ = 0;
      cs_low_ = 0;
      // index_i two clocks before this edge (the synchronizer's delay).
      start_index_ = ((index_hist_ >> 2) & 1u) != 0;
    }
    if (!o.cs_n) ++cs_low_;
    if (pins.sclk && !o.sclk && !o.cs_n) ++falls_;
    if (!pins.sclk && o.sclk) rises_ += o.cs_n ? 100 : 1;  // a rise with cs_n high is an error
    if (o.cs_n && o.sclk) ++sclk_idle_high_;
    if (o.valid) {
      ++conversions_;
      sb_.check(cyc, conversions_, [] { return "conversion result"; },
                {{"conv.sin", d.s_sin_o, adc_a_},
                 {"conv.cos", d.s_cos_o, adc_b_},
                 {"conv.index", d.s_index_o, start_index_},
                 {"conv.sclk_rises", rises_, 16},
                 {"conv.cs_low_clocks", cs_low_, 64},
                 {"conv.sclk_high_while_idle", sclk_idle_high_, 0}});
      sb_.cover("conversion");
      sb_.cover(start_index_ ? "index_1" : "index_0");
    }
  }

  void disable_spacing() { spacing_valid_ = false; }
  bool converting() const { return !model_.output().cs_n; }
  nf::tb::Rng& rng() { return rng_; }
  nf::tb::Scoreboard& sb() { return sb_; }
  std::uint64_t cycles() const { return tb_.cycle(); }
  int finish() {
    std::cout << "tb_adc_dual: " << conversions_ << " conversions, " << tb_.cycle() << " cycles, "
              << static_cast<std::uint64_t>(tb_.cycles_per_second()) << " cycles/s\n";
    return sb_.verdict(std::cout);
  }

 private:
  void drive() {
    auto& d = tb_.dut();
    d.cfg_en_i = in_.en;
    d.cfg_period_i = in_.period;
    d.adc_sdo_a_i = in_.sdo_a;
    d.adc_sdo_b_i = in_.sdo_b;
    d.index_i = in_.index;
  }

  nf::tb::Testbench<Vnf_adc_dual> tb_;
  nf::tb::Scoreboard sb_;
  nf::tb::Rng rng_;
  AdcDual model_;
  AdcDualInput in_;
  bool late_ = false, intended_a_ = false, intended_b_ = false;
  std::uint16_t adc_a_ = 0, adc_b_ = 0;
  unsigned falls_ = 0;
  std::int64_t rises_ = 0, cs_low_ = 0, sclk_idle_high_ = 0;
  std::uint64_t index_hist_ = 0;
  bool start_index_ = false;
  std::uint64_t prev_start_ = 0, conversions_ = 0;
  bool spacing_valid_ = false, en_held_ = false;
  std::uint16_t period_at_start_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const nf::tb::Options opt = nf::tb::parse_options(argc, argv, "tb_adc_dual");
  AdcBench b(opt, argc, argv);
  auto& rng = b.rng();
  auto& in = b.in();
  const std::uint64_t clocks = opt.samples != 0 ? opt.samples : 4'000'000;
  // Directed first: the longest period, 65535 clocks (the timer through all 16 bits; the random
  // phases stay below 2000): three conversions, the spacing of the last two checked.
  in.period = 0xFFFF;
  in.en = true;
  while (b.cycles() < std::min<std::uint64_t>(clocks, 3 * 0xFFFFull + 200)) b.cycle();
  b.sb().cover("period_65535");
  while (b.cycles() < clocks) {
    const int kind = static_cast<int>(rng.range(0, 3));
    const auto period = [&] {
      return static_cast<std::uint16_t>(kind == 0   ? rng.range(0, 68)
                                        : kind == 1 ? rng.range(68, 300)
                                                    : rng.range(0, 2000));
    };
    in.period = period();
    in.en = true;
    b.set_sdo_late(rng.chance(0.5));
    const double p_index = rng.chance(0.5) ? 0.001 : 0.3, p_change = rng.chance(0.3) ? 1e-4 : 0.0;
    const double p_off = rng.chance(0.3) ? 2e-4 : 0.0;
    const std::uint64_t end = b.cycles() + static_cast<std::uint64_t>(rng.range(1000, 50000));
    while (b.cycles() < end) {
      if (rng.chance(p_index)) in.index = !in.index;
      if (rng.chance(p_change)) {
        in.period = period();
        b.sb().cover("period_changed");
      }
      if (rng.chance(p_off)) {
        b.sb().cover("en_off_mid_conversion", b.converting());
        in.en = false;
        for (std::int64_t n = rng.range(1, 300); n > 0; --n) b.cycle();
        in.en = true;
      }
      b.cycle();
    }
    if (rng.chance(0.3)) b.reset();
  }
  return b.finish();
}
