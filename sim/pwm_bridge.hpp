#pragma once
// One PWM period of nf_pwm's gates on the H-bridge and motor: the plant half of the turntable
// drive, shared by the closed-loop MotorDrive (sim/motor_drive.hpp, the position loop inside) and
// the transaction-level FPGA model (sim/fpga_model.hpp, the real firmware outside).
//
// run_bridge_period() takes the period's duty (what nf_pwm's shadow register holds at the period
// start), top, dead time and the edge from which the gates are forced off (enable low, a fault
// already latched, the watchdog: PwmPeriod::kNoTurnOff for none, 0 for the whole period), runs
// nf::ref::pwm::PwmPeriod for the exact gate pattern and integrates the plant over it, averaged
// over the period or over its parts before and after the turn-off edge. Should the current reach
// the over-current trip inside the period while no fault is latched, the comparator's fall is
// placed on the clock grid, nf_pwm's synchronizer delay added (gates off kFaultSyncStages edges
// after the first edge that samples the line low) and the period is integrated again with that
// turn-off (the pattern before it is unchanged).

#include <cstdint>

#include "refmodel/motor/pwm.hpp"
#include "sim/motor_plant.hpp"

namespace nf::sim {

struct BridgePeriod {
  nf::ref::pwm::PeriodPattern pattern;                           // the gates as they were (after any trip turn-off)
  std::uint32_t off_from = nf::ref::pwm::PwmPeriod::kNoTurnOff;  // the turn-off edge applied
  double trip_offset_s = -1.0;          // the comparator's line fell this far into the period (negative: not)
  bool latched = false;                 // nf_pwm latched an over-current in this period
  bool gates_on = false;                // some gate was on at some clock
  double last_gate_on_offset_s = -1.0;  // end of the last clock with a gate on, from the period start
};

struct BridgeTiming {
  double clock_hz = 100e6;
  int substeps = 10;  // plant integration steps per whole period
};

BridgePeriod run_bridge_period(MotorPlant& plant, nf::ref::pwm::PwmPeriod& pwm, std::int16_t duty, std::uint16_t top,
                               std::uint8_t deadtime, std::uint32_t off_from, bool fault_latched,
                               const BridgeTiming& timing);

// Integrates the plant over the edge window [0, p.clocks) of a pattern, split at `cut`. Returns the
// comparator's fall time into the window, or a negative value.
double integrate_pattern(MotorPlant& plant, const nf::ref::pwm::PeriodPattern& p, std::uint32_t cut,
                         const BridgeTiming& timing);

}  // namespace nf::sim
