// The platform's plumbing on the Verilated top without the real firmware (bus_check.hpp): EMIF
// reads and writes, the microsecond counter, irq_o, the ADC path and the PWM period; plus the
// engine's clock rate on this light load.
#include <cstdio>

#include <fmt/core.h>
#include <systemc>

#include "vp/bus_check.hpp"
#include "vp/platform.hpp"

int main() {
  nf::vp::RtlScenario sc;
  sc.host.seek_latest_s = 1e9;  // the plumbing check sends no command
  sc.max_time_s = 0.009;
  nf::vp::BusCheckReport rep;
  const auto r = nf::vp::run_rtl_scenario(sc, [&rep](nf::dsp::hal::Bus& bus) { nf::vp::bus_check_main(bus, rep); });
  for (const auto& l : rep.log) fmt::print("{}\n", l);
  fmt::print(
      "engine {}: {} clocks in {:.2f} s wall, {:.2f} s CPU: {:.3g} clocks per CPU s, {} sync points; {} reads, {} "
      "writes, {} bus errors, "
      "{} ADC conversions, {} gate edges, {} shoot-through clocks\n",
      r.engine, r.cycles, r.wall_s, r.cpu_s, r.cycles_per_cpu_s, r.sync_points, r.bus_reads, r.bus_writes, r.bus_errors,
      r.adc_conversions, r.gate_edges, r.shoot_through_clocks);
  const bool pass = rep.done && rep.failures == 0 && r.bus_errors == 0 && r.shoot_through_clocks == 0 &&
                    r.adc_conversions > 0 && r.gate_edges > 0;
  fmt::print("{}\n", pass ? "PASS" : "FAIL");
  return pass ? 0 : 1;
}
