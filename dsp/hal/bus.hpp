#pragma once
// The firmware's only way to the FPGA: 16-bit registers at word addresses on the DSP's external
// memory interface (docs/registers.md), and the FPGA's interrupt line.
//
// One implementation per platform, the firmware never knows which it runs on:
//   - the model FPGA (sim/fpga_model): the transaction-level model of the top behind the same map;
//   - the Verilated FPGA (vp): the bus cycles driven on the Verilated top's EMIF pins;
//   - the board (dsp/hal/mmio_bus.hpp): volatile loads and stores in the EMIF chip-select window.
// Register addresses and fields come from the generated header "dsp/hal/registers.hpp" (built from
// rtl/top/regmap.json: one source of truth).

#include <cstdint>

namespace nf::dsp::hal {

class Bus {
 public:
  virtual ~Bus() = default;
  // One bus read / write of the 16-bit register at word address `addr`. A read of a FIFO data
  // register pops it (the registers' side effects are in docs/registers.md).
  virtual std::uint16_t read(std::uint16_t addr) = 0;
  virtual void write(std::uint16_t addr, std::uint16_t value) = 0;
  // Sleeps until the interrupt line is high or `timeout_us` microseconds of FPGA time have passed
  // (the DSP's idle-until-interrupt). Returns true when the line is high. On a simulated platform
  // this is where simulated time advances while the firmware has nothing to do.
  virtual bool wait_for_interrupt(std::uint32_t timeout_us) = 0;
};

}  // namespace nf::dsp::hal
