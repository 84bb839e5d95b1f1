#pragma once
// The instrument's named faults. The numbers are the fault code of the $PNSKHDG sentence
// (docs/protocols.md): stable, never reused; append new ones at the end.

#include <cstdint>

namespace nf::dsp::app {

enum class FaultCode : std::uint8_t {
  kNone = 0,
  kNoGyroFrames = 1,         // no FOG frame for limits.gyro_timeout_s
  kGyroStatus = 2,           // the FOG's status byte says its rate is not usable
  kGyroFramesLost = 3,       // frames lost (counter gaps, refused checksums) above the limit
  kInclinometerMissing = 4,  // no inclinometer frame for limits.inclinometer_timeout_s
  kTiltRange = 5,            // base tilt beyond the compensable range
  kEncoderSignal = 6,        // the encoder interpolator's amplitude or overspeed fault
  kMotorStall = 7,           // the position loop's stall fault
  kMotorTimeout = 8,         // a turn that did not settle in time
  kBaseDisturbed = 9,        // the base (or the dial) moved during a dwell
  kPositionUnknown = 10,     // no latitude from the GPS or the host where the mode needs one
  kSolver = 11,              // the solver refused the measurements
  kBus = 12,                 // the FPGA's id register or the scratch test is wrong
  kWatchdog = 13,            // the FPGA watchdog expired, or the PWM watchdog tripped
  kMotorOverCurrent = 14,    // the power stage's over-current comparator
  kCompassMissing = 15,      // no compass reading for the coarse step
  kIndexMissing = 16,        // no index mark within the home's search (homing.max_search_rad), or in the index check
  kEncoderSlip = 17,         // an index crossing off its expected count: encoder counts were lost
};
inline constexpr FaultCode kLastFaultCode = FaultCode::kEncoderSlip;

// Lower-case name ("no_gyro_frames"), for logs and tests.
const char* to_string(FaultCode f);
inline int code(FaultCode f) { return static_cast<int>(f); }

}  // namespace nf::dsp::app
