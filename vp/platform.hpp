#pragma once
// The virtual platform assembled (docs/vp.md): the FPGA engine (the Verilated nf_top) on its pins,
// the reset, the four sensors on their serial lines, the host on the output port, the encoder's
// dual ADC, the H-bridge and motor with the over-current line, and the firmware as an SC_THREAD
// on VerilatedBus running exactly
//     for (;;) { fw.poll(); bus.wait_for_interrupt(fw.next_timeout_us()); }
// Outside the FPGA it is the model fidelity's world: the shared plant (sim/plant.hpp: site, base
// and its disturbances, sensors, motor, fault injections) and the same host session
// (sim/host_session.hpp: the position when there is no GPS, the seek once the firmware is ready).
// run_rtl_scenario() builds it and runs until the host has the answer to its seek ($PNSKHDG with
// state DONE or FAULT) and everything the firmware sent is in (the $HEHDT after it included: the
// host's line idle, the firmware's transmit queue empty), or the time limit.
// SystemC elaborates once per process: call run_rtl_scenario() at most once per process.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dsp/app/config.hpp"
#include "dsp/hal/bus.hpp"
#include "sim/host_session.hpp"
#include "sim/plant.hpp"
#include "sim/run_setup.hpp"

namespace nf::vp {

// The scenario's run (sim/run_setup.hpp: plant, host, time limit, host-line callback, the same
// for the FPGA model) and what the platform adds.
struct RtlScenario : sim::RunSetup {
  // The firmware's settings (run_rtl_scenario(scenario) runs the project's firmware with them):
  // short-run timing, because a second of instrument time costs minutes of CPU here.
  dsp::app::FirmwareConfig firmware;
  std::string fst_path;  // non-empty: FST waveform of the top (large: use on short runs)
  bool verbose = false;  // print every host line with its time
  // Called every tick_s of simulated time (progress on a long run); tick_s 0: never.
  std::function<void(double t_s)> on_tick;
  double tick_s = 0.0;
  // Bytes the firmware still holds for the output port (its driver's queue): the run ends only when
  // none are left. run_rtl_scenario(scenario) sets it for the project's firmware; empty: none.
  std::function<std::size_t()> firmware_output_queued;
};

struct RtlResult {
  bool finished = false;            // the final heading sentence arrived
  bool drained = false;             // and then everything the firmware sent (the run ended there)
  std::optional<sim::HostHdt> hdt;  // the heading sentence after the final $PNSKHDG
  std::optional<double> heading_deg, sigma_deg;
  std::string state;
  int fault_code = -1;
  double truth_deg = 0.0;
  double error_arcsec = 0.0;  // heading - truth, wrapped to +-180 deg
  std::vector<std::string> host_lines;
  // Figures
  double sim_time_s = 0.0, wall_s = 0.0, cpu_s = 0.0;
  std::uint64_t cycles = 0, sync_points = 0;
  double cycles_per_s = 0.0;      // simulated FPGA clocks per wall-clock second
  double cycles_per_cpu_s = 0.0;  // per CPU second of this process (the figure on a shared machine)
  std::string engine;
  std::uint64_t bus_reads = 0, bus_writes = 0, bus_errors = 0, irq_wakeups = 0, waits = 0;
  std::uint64_t adc_conversions = 0, gate_edges = 0, shoot_through_clocks = 0, host_framing_errors = 0;
  std::uint64_t fog_frames = 0, fog_silent = 0;
};

// The firmware's main program: never returns (it runs in an SC_THREAD until the simulation stops).
using FirmwareMain = std::function<void(dsp::hal::Bus&)>;

RtlResult run_rtl_scenario(const RtlScenario& scenario, const FirmwareMain& firmware);

// The project's firmware (nf::dsp::app::Firmware with the scenario's configuration): defined in
// rtl_firmware.cpp.
RtlResult run_rtl_scenario(const RtlScenario& scenario);

}  // namespace nf::vp
