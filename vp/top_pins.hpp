#pragma once
// The signals on nf_top's pins (/work/notes/top_pins.md, docs/vp.md): what the virtual platform's
// device modules and the FPGA engine (the Verilated top) are bound to. Multi-bit buses are
// sc_signal<uint32_t>, the type Verilator's SystemC mode gives 2..32-bit ports.

#include <cstdint>

#include <systemc>

namespace nf::vp {

struct TopPins {
  template <typename T>
  using sig = sc_core::sc_signal<T>;

  sig<bool> rst_n{"rst_n", false};
  // DSP EMIF
  sig<bool> emif_ce_n{"emif_ce_n", true}, emif_oe_n{"emif_oe_n", true}, emif_we_n{"emif_we_n", true};
  sig<std::uint32_t> emif_a{"emif_a", 0}, emif_d_i{"emif_d_i", 0}, emif_d_o{"emif_d_o", 0};
  sig<bool> emif_d_oe{"emif_d_oe", false}, emif_wait{"emif_wait", false};
  sig<bool> irq{"irq", false};
  // Serial lines (idle high)
  sig<bool> fog_rxd{"fog_rxd", true}, incl_rxd{"incl_rxd", true}, compass_rxd{"compass_rxd", true};
  sig<bool> gps_rxd{"gps_rxd", true}, spare_rxd{"spare_rxd", true}, host_rxd{"host_rxd", true};
  sig<bool> host_txd{"host_txd", true};
  // Dual SPI ADC and the encoder's index mark
  sig<bool> adc_cs_n{"adc_cs_n", true}, adc_sclk{"adc_sclk", false};
  sig<bool> adc_sdo_a{"adc_sdo_a", false}, adc_sdo_b{"adc_sdo_b", false};
  sig<bool> enc_index{"enc_index", false};
  // H-bridge
  sig<bool> pwm_ah{"pwm_ah", false}, pwm_al{"pwm_al", false}, pwm_bh{"pwm_bh", false}, pwm_bl{"pwm_bl", false};
  sig<bool> motor_fault_n{"motor_fault_n", true};
  sig<bool> wdog_expired{"wdog_expired", false};
};

inline constexpr double kClockHz = 100e6;
inline const sc_core::sc_time kClockPeriod{10.0, sc_core::SC_NS};

}  // namespace nf::vp
