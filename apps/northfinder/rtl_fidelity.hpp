#pragma once
// `simulate --fidelity rtl`: the scenario in the SystemC virtual platform (testbench/vp): the
// Verilated FPGA top, the sensors bit by bit on its serial lines, the ADC and the motor on its
// pins, the same firmware over the EMIF bus. Built only with NF_BUILD_RTL (else it refuses).

#include <string>

#include "apps/northfinder/firmware_sim.hpp"

namespace nf::app {

struct RtlOptions {
  std::string trace_path;  // FST waveform of the top, when not empty
};

FirmwareRun run_rtl_fidelity(const ScenarioFile& scenario, const RtlOptions& options, const ProgressLine& progress);

}  // namespace nf::app
