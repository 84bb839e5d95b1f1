#include "vp/emif_bus.hpp"

#include "vp/top_pins.hpp"

namespace nf::vp {

void VerilatedBus::cycle(std::uint16_t addr, bool write, std::uint16_t value, std::uint16_t* out) {
  const sc_core::sc_time start = sc_core::sc_time_stamp();
  p_.a.write(addr);
  if (write) p_.d.write(value);
  p_.ce_n.write(false);
  (write ? p_.we_n : p_.oe_n).write(false);
  sc_core::wait(6 * kClockPeriod);
  // By now the FPGA has raised wait_o if the access is not done (a write may be done already).
  while (p_.wait_o.read()) sc_core::wait(p_.wait_o.negedge_event());
  if (out) {
    if (!p_.d_oe.read()) ++stats_.bus_errors;
    *out = static_cast<std::uint16_t>(p_.d_o.read());
  }
  (write ? p_.we_n : p_.oe_n).write(true);
  p_.ce_n.write(true);
  sc_core::wait(3 * kClockPeriod);
  stats_.wait_clocks += static_cast<std::uint64_t>((sc_core::sc_time_stamp() - start) / kClockPeriod);
}

std::uint16_t VerilatedBus::read(std::uint16_t addr) {
  ++stats_.reads;
  std::uint16_t v = 0;
  cycle(addr, false, 0, &v);
  return v;
}

void VerilatedBus::write(std::uint16_t addr, std::uint16_t value) {
  ++stats_.writes;
  cycle(addr, true, value, nullptr);
}

bool VerilatedBus::wait_for_interrupt(std::uint32_t timeout_us) {
  ++stats_.waits;
  if (p_.irq.read()) return true;
  // At least one clock: a firmware asking for 0 must still let time move.
  const sc_core::sc_time t = timeout_us == 0 ? kClockPeriod : sc_core::sc_time(timeout_us, sc_core::SC_US);
  sc_core::wait(t, p_.irq.posedge_event());
  const bool hit = p_.irq.read();
  if (hit) ++stats_.irq_wakeups;
  return hit;
}

}  // namespace nf::vp
