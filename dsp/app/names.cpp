#include "dsp/app/faults.hpp"
#include "dsp/app/state.hpp"

namespace nf::dsp::app {

const char* to_string(FaultCode f) {
  switch (f) {
    case FaultCode::kNone: return "none";
    case FaultCode::kNoGyroFrames: return "no_gyro_frames";
    case FaultCode::kGyroStatus: return "gyro_status";
    case FaultCode::kGyroFramesLost: return "gyro_frames_lost";
    case FaultCode::kInclinometerMissing: return "inclinometer_missing";
    case FaultCode::kTiltRange: return "tilt_range";
    case FaultCode::kEncoderSignal: return "encoder_signal";
    case FaultCode::kMotorStall: return "motor_stall";
    case FaultCode::kMotorTimeout: return "motor_timeout";
    case FaultCode::kBaseDisturbed: return "base_disturbed";
    case FaultCode::kPositionUnknown: return "position_unknown";
    case FaultCode::kSolver: return "solver";
    case FaultCode::kBus: return "bus";
    case FaultCode::kWatchdog: return "watchdog";
    case FaultCode::kMotorOverCurrent: return "motor_over_current";
    case FaultCode::kCompassMissing: return "compass_missing";
    case FaultCode::kIndexMissing: return "index_missing";
    case FaultCode::kEncoderSlip: return "encoder_slip";
  }
  return "unknown";
}

const char* to_string(State s) {
  switch (s) {
    case State::kPowerOn: return "POWER_ON";
    case State::kHoming: return "HOMING";
    case State::kBuiltInTest: return "BIT";
    case State::kWaitPosition: return "WAIT_POSITION";
    case State::kReady: return "READY";
    case State::kCoarse: return "COARSE";
    case State::kTurning: return "TURNING";
    case State::kDwell: return "DWELL";
    case State::kIndexCheck: return "INDEX_CHECK";
    case State::kSolving: return "SOLVING";
    case State::kDone: return "DONE";
    case State::kFault: return "FAULT";
  }
  return "UNKNOWN";
}

}  // namespace nf::dsp::app
