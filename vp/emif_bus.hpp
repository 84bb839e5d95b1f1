#pragma once
// The DSP's side of nf_top's EMIF (docs/fpga-flow.md "The top"): VerilatedBus is the firmware's
// hal::Bus on the Verilated top's pins. A read or write is one asynchronous-memory cycle in
// SystemC time:
//   drive a (and d), ce_n = 0 and the strobe (oe_n or we_n) = 0; wait 6 FPGA clocks (the DSP's
//   programmed strobe width: wait_o is up by then); wait until wait_o is low; a read samples d_o
//   (d_oe_o must be high); strobe and ce_n back to 1; 3 clocks idle.
// wait_for_interrupt waits for irq_o high or the timeout, whichever comes first.
// Call only from an SC_THREAD (the firmware's).

#include <cstdint>

#include <systemc>

#include "dsp/hal/bus.hpp"

namespace nf::vp {

class EmifMaster : public sc_core::sc_module {
 public:
  sc_core::sc_out<bool> ce_n{"ce_n"}, oe_n{"oe_n"}, we_n{"we_n"};
  sc_core::sc_out<std::uint32_t> a{"a"}, d{"d"};
  sc_core::sc_in<std::uint32_t> d_o{"d_o"};
  sc_core::sc_in<bool> d_oe{"d_oe"}, wait_o{"wait_o"}, irq{"irq"};

  explicit EmifMaster(sc_core::sc_module_name name) : sc_module(name) {}
};

class VerilatedBus final : public dsp::hal::Bus {
 public:
  explicit VerilatedBus(EmifMaster& pins) : p_(pins) {}

  std::uint16_t read(std::uint16_t addr) override;
  void write(std::uint16_t addr, std::uint16_t value) override;
  bool wait_for_interrupt(std::uint32_t timeout_us) override;

  struct Stats {
    std::uint64_t reads = 0, writes = 0, waits = 0, irq_wakeups = 0;
    std::uint64_t bus_errors = 0;   // a read sampled without d_oe_o
    std::uint64_t wait_clocks = 0;  // clocks spent in accesses
  };
  const Stats& stats() const { return stats_; }

 private:
  void cycle(std::uint16_t addr, bool write, std::uint16_t value, std::uint16_t* out);

  EmifMaster& p_;
  Stats stats_;
};

}  // namespace nf::vp
