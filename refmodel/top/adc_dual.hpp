#pragma once
// Cycle model of the dual SPI ADC interface nf_adc_dual (rtl/top/nf_adc_dual.sv), the RTL's ports
// as its inputs and outputs. The contract (E0 = the edge a conversion starts at):
//   - a conversion starts at an edge where cfg_en is high, none is running and the period timer is
//     out (it is loaded with period - 1 at a start, period = max(cfg_period, min_period), and
//     counts down every clock): starts are exactly period clocks apart while cfg_en stays high;
//     with cfg_en low no conversion starts (a running one finishes) and the timer runs on;
//   - cs_n falls at E0 and rises at E0 + 64; sclk is bit 1 of the count 0..63 from E0 (low 2, high
//     2), low otherwise; sdo_a/sdo_b are registered at every edge and the value taken at each sclk
//     rising edge (E0 + 2 + 4k) is shifted in (MSB first) at the next edge;
//   - at E0 + 64 s_valid is high for one clock with s_sin / s_cos (the 16 bits shifted in) and
//     s_index (index, through a 2-flop synchronizer reset to 0, as it was at E0);
//   - s_sin, s_cos and s_index are registers without reset: meaningful while s_valid.

#include <cstdint>

#include "refmodel/common/delay_line.hpp"
#include "refmodel/top/generated/top_consts.hpp"

namespace nf::ref::top {

struct AdcDualInput {
  bool en = false;           // cfg_en_i
  std::uint16_t period = 0;  // cfg_period_i
  bool sdo_a = false;        // adc_sdo_a_i
  bool sdo_b = false;        // adc_sdo_b_i
  bool index = false;        // index_i (asynchronous)
};

struct AdcDualOutput {
  bool cs_n = true;       // adc_cs_no
  bool sclk = false;      // adc_sclk_o
  bool valid = false;     // s_valid_o
  std::uint16_t sin = 0;  // s_sin_o
  std::uint16_t cos = 0;  // s_cos_o
  bool index = false;     // s_index_o
};

class AdcDual {
 public:
  explicit AdcDual(std::uint16_t min_period = Consts::kAdcMinPeriod) : min_period_(min_period) { reset(); }

  void reset() {
    sync_.reset();
    busy_ = false;
    count_ = 0;
    timer_ = 0;
    out_.cs_n = true;
    out_.sclk = false;
    out_.valid = false;
  }

  // One clock edge; returns whether a conversion started at it.
  bool tick(const AdcDualInput& in) {
    const bool start = in.en && !busy_ && timer_ == 0;
    const std::uint16_t period = in.period < min_period_ ? min_period_ : in.period;
    const bool index_sync = sync_.out();
    timer_ = timer_ != 0 ? static_cast<std::uint16_t>(timer_ - 1) : 0;
    out_.valid = false;
    if (start) {
      busy_ = true;
      out_.cs_n = false;
      out_.sclk = false;
      count_ = 0;
      timer_ = static_cast<std::uint16_t>(period - 1);
      out_.index = index_sync;
    } else if (busy_) {
      if (count_ % 4 == 2) {
        out_.sin = static_cast<std::uint16_t>((out_.sin << 1) | sdo_a_);
        out_.cos = static_cast<std::uint16_t>((out_.cos << 1) | sdo_b_);
      }
      if (count_ == 63) {
        busy_ = false;
        out_.cs_n = true;
        out_.sclk = false;
        out_.valid = true;
      } else {
        out_.sclk = (((count_ + 1) >> 1) & 1u) != 0;
      }
      count_ = (count_ + 1) & 63u;
    }
    sdo_a_ = in.sdo_a;
    sdo_b_ = in.sdo_b;
    sync_.push(in.index);
    return start;
  }

  const AdcDualOutput& output() const { return out_; }

 private:
  std::uint16_t min_period_;
  DelayLine<bool, 2> sync_{false};
  bool busy_ = false, sdo_a_ = false, sdo_b_ = false;
  unsigned count_ = 0;
  std::uint16_t timer_ = 0;
  AdcDualOutput out_;
};

}  // namespace nf::ref::top
