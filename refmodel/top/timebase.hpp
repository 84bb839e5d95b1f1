#pragma once
// Cycle model of the timestamp counter nf_timebase (rtl/top/nf_timebase.sv): time counts the
// microseconds since reset (32 bits, wrapping); a prescaler divides the clock by clk_per_us.
// After reset time = 0; the clk_per_us-th edge after reset (and every clk_per_us-th one after it)
// increments time, and us_tick is high in the clock that shows the new value (one clock in
// clk_per_us). So after n edges since reset time = floor(n / clk_per_us).

#include <cstdint>

#include "refmodel/top/generated/top_consts.hpp"

namespace nf::ref::top {

class Timebase {
 public:
  explicit Timebase(std::uint32_t clk_per_us = Consts::kClkPerUs) : clk_per_us_(clk_per_us) { reset(); }
  void reset() {
    pre_ = 0;
    time_ = 0;
    tick_ = false;
  }
  void tick() {
    tick_ = pre_ == clk_per_us_ - 1;
    pre_ = tick_ ? 0 : pre_ + 1;
    if (tick_) ++time_;
  }
  std::uint32_t time() const { return time_; }
  bool us_tick() const { return tick_; }

 private:
  std::uint32_t clk_per_us_, pre_ = 0, time_ = 0;
  bool tick_ = false;
};

}  // namespace nf::ref::top
