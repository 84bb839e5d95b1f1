#include "vp/dual_adc.hpp"

#include <utility>

namespace nf::vp {

DualAdc::DualAdc(sc_core::sc_module_name name, sim::Plant& plant, std::function<void()> catch_up)
    : sc_module(name), plant_(plant), catch_up_(std::move(catch_up)) {
  // One process for both edges: a signal has one writer.
  SC_METHOD(on_edge);
  sensitive << cs_n.neg() << sclk.neg();
  dont_initialize();
}

void DualAdc::on_edge() {
  if (cs_n.negedge()) {
    on_cs();
  } else if (sclk.negedge()) {
    on_sclk_fall();
  }
}

void DualAdc::put() {
  sdo_a.write(bit_ >= 0 && ((sin_ >> bit_) & 1) != 0);
  sdo_b.write(bit_ >= 0 && ((cos_ >> bit_) & 1) != 0);
}

void DualAdc::on_cs() {
  catch_up_();
  last_ = plant_.encoder_sample(sc_core::sc_time_stamp().to_seconds());
  sin_ = static_cast<std::uint16_t>(last_.sin);
  cos_ = static_cast<std::uint16_t>(last_.cos);
  bit_ = 15;
  ++conversions_;
  put();
}

void DualAdc::on_sclk_fall() {
  if (cs_n.read()) return;
  --bit_;  // after the 16th bit the line reads 0 (the FPGA no longer samples it)
  put();
}

}  // namespace nf::vp
