#pragma once
// The workflow's states (DESIGN.md "Workflow"). The upper-case names go into the output sentences.

#include <cstdint>

namespace nf::dsp::app {

enum class State : std::uint8_t {
  kPowerOn = 0,
  kHoming,  // turning the dial to the encoder's index mark: the dial's reference
  kBuiltInTest,
  kWaitPosition,  // no site latitude yet (GPS or the host's POS)
  kReady,         // waiting for a SEEK
  kCoarse,        // the compass's coarse heading (two-position mode)
  kTurning,
  kDwell,
  kIndexCheck,  // through the index mark and back beside it: no count lost before the solve
  kSolving,
  kDone,
  kFault,
};

// "POWER_ON", "HOMING", "BIT", "WAIT_POSITION", "READY", "COARSE", "TURNING", "DWELL", "INDEX_CHECK", "SOLVING",
// "DONE", "FAULT".
const char* to_string(State s);

}  // namespace nf::dsp::app
