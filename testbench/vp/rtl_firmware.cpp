// run_rtl_scenario() with the project's firmware: nf::dsp::app::Firmware on VerilatedBus, its main
// loop exactly as on the board.
#include "dsp/app/firmware.hpp"
#include "testbench/vp/platform.hpp"

namespace nf::vp {

RtlResult run_rtl_scenario(const RtlScenario& sc) {
  dsp::app::FirmwareConfig cfg;
  cfg.dwell_s = sc.dwell_s;
  cfg.limits.settle_s = sc.settle_s;
  cfg.limits.coarse_s = sc.coarse_s;
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  if (sc.turn_rate_dps > 0) cfg.loop.limits.max_rate_radps = sc.turn_rate_dps * kDeg;
  if (sc.turn_accel_dps2 > 0) cfg.loop.limits.accel_radps2 = sc.turn_accel_dps2 * kDeg;
  return run_rtl_scenario(sc, [cfg](dsp::hal::Bus& bus) {
    dsp::app::Firmware fw(bus, cfg);
    for (;;) {
      fw.poll();
      bus.wait_for_interrupt(fw.next_timeout_us());
    }
  });
}

}  // namespace nf::vp
