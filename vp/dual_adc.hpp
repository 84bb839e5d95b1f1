#pragma once
// The encoder's dual simultaneous-sampling SPI ADC (top_pins.md): at cs_n's falling edge it
// converts both channels (sin on sdo_a, cos on sdo_b, from the shared plant's encoder signals at
// that instant, its motor brought to the present first) and puts bit 15 of each 16-bit two's-complement result on its
// sdo; at each sclk falling edge while cs_n is low it shifts the next bit out (MSB first). The FPGA samples at sclk
// rising.

#include <cstdint>
#include <functional>

#include <systemc>

#include "sim/plant.hpp"

namespace nf::vp {

class DualAdc : public sc_core::sc_module {
 public:
  sc_core::sc_in<bool> cs_n{"cs_n"}, sclk{"sclk"};
  sc_core::sc_out<bool> sdo_a{"sdo_a"}, sdo_b{"sdo_b"};

  DualAdc(sc_core::sc_module_name name, sim::Plant& plant, std::function<void()> catch_up);
  SC_HAS_PROCESS(DualAdc);

  std::uint64_t conversions() const { return conversions_; }
  sim::EncoderSample last() const { return last_; }

 private:
  void on_edge();
  void on_cs();
  void on_sclk_fall();
  void put();

  sim::Plant& plant_;
  std::function<void()> catch_up_;
  std::uint16_t sin_ = 0, cos_ = 0;
  int bit_ = 15;  // the bit now on sdo
  std::uint64_t conversions_ = 0;
  sim::EncoderSample last_{};
};

}  // namespace nf::vp
