#pragma once
// `simulate --fidelity rtl`: the scenario in the SystemC virtual platform (vp): the
// Verilated FPGA top, the sensors bit by bit on its serial lines, the ADC and the motor on its
// pins, the same firmware over the EMIF bus. Built only with NF_BUILD_RTL (else it refuses).
// Before it starts it runs the model twin, says how much instrument time the run simulates and
// about how long that takes, and its progress lines carry the share done and the CPU time left.

#include <string>

#include "apps/northfinder/firmware_sim.hpp"

namespace nf::app {

// The platform's speed on this machine (docs/vp.md: 1.6e6 FPGA clocks per CPU second in CI's runs,
// less under load): the estimate a run prints before it starts; its progress then uses its own rate.
inline constexpr double kRtlClocksPerCpuS = 1.5e6;

struct RtlOptions {
  std::string trace_path;  // FST waveform of the top, when not empty
};

FirmwareRun run_rtl_fidelity(const ScenarioFile& scenario, const RtlOptions& options, const ProgressLine& progress);

}  // namespace nf::app
