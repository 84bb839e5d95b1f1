#include "sim/pwm_bridge.hpp"

#include <algorithm>
#include <cmath>

namespace nf::sim {

namespace ref = nf::ref;

double integrate_pattern(MotorPlant& plant, const ref::pwm::PeriodPattern& p, std::uint32_t cut,
                         const BridgeTiming& timing) {
  const double clk = 1.0 / timing.clock_hz;
  double trip = -1.0;
  const std::uint32_t bounds[] = {0, std::min(cut, p.clocks), p.clocks};
  for (int k = 0; k < 2; ++k) {
    const std::uint32_t b = bounds[k], e = bounds[k + 1];
    if (e <= b) continue;
    BridgeWindow w{ref::pwm::counts(p.a, b, e), ref::pwm::counts(p.b, b, e), e - b};
    const int n = std::max(1, static_cast<int>(std::lround(static_cast<double>(timing.substeps) * (e - b) / p.clocks)));
    const double t = plant.advance(w, (e - b) * clk, n);
    if (trip < 0 && t >= 0) trip = b * clk + t;
  }
  return trip;
}

BridgePeriod run_bridge_period(MotorPlant& plant, ref::pwm::PwmPeriod& pwm, std::int16_t duty, std::uint16_t top,
                               std::uint8_t deadtime, std::uint32_t off_from, bool fault_latched,
                               const BridgeTiming& timing) {
  const double clk = 1.0 / timing.clock_hz;
  BridgePeriod r;
  const ref::pwm::PwmPeriod pwm_at_start = pwm;
  const MotorPlant plant_at_start = plant;
  r.pattern = pwm.run(duty, top, deadtime, off_from);
  r.off_from = off_from;
  r.trip_offset_s = integrate_pattern(plant, r.pattern, off_from, timing);
  if (r.trip_offset_s >= 0 && !fault_latched) {
    // The first edge that samples the line low, then the synchronizer's two edges.
    const auto sampled = static_cast<std::uint32_t>(std::ceil(r.trip_offset_s / clk - 1e-9));
    const std::uint32_t off = sampled + ref::pwm::Traits::kFaultSyncStages;
    if (off < r.pattern.clocks) {
      pwm = pwm_at_start;
      plant = plant_at_start;
      r.off_from = std::min(off_from, off);
      r.pattern = pwm.run(duty, top, deadtime, r.off_from);
      integrate_pattern(plant, r.pattern, r.off_from, timing);
    }
    r.latched = true;  // latched at that edge (or at the first edge of the next period)
  }
  for (const ref::pwm::LegPattern* leg : {&r.pattern.a, &r.pattern.b}) {
    for (int i = 0; i < leg->count; ++i) {
      const ref::pwm::Segment& sg = leg->seg[static_cast<std::size_t>(i)];
      if (sg.state != ref::pwm::LegState::kOff && sg.end > sg.begin) {
        r.gates_on = true;
        r.last_gate_on_offset_s = std::max(r.last_gate_on_offset_s, sg.end * clk);
      }
    }
  }
  return r;
}

}  // namespace nf::sim
