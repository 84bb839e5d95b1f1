// run_rtl_scenario() with the project's firmware: nf::dsp::app::Firmware on VerilatedBus, in the
// board's main loop (dsp/app/main_loop.hpp).
#include <cstdio>

#include <fmt/core.h>
#include <systemc>

#include "dsp/app/firmware.hpp"
#include "dsp/app/main_loop.hpp"
#include "vp/platform.hpp"

namespace nf::vp {

namespace {
// --verbose: the workflow's and the position loop's state changes, with the simulated time.
void trace_state(dsp::app::Firmware& fw) {
  static int last_state = -1, last_loop = -1, last_fault = -1;
  const int st = static_cast<int>(fw.state());
  const int fault = static_cast<int>(fw.fault());
  const int loop = fw.loop() ? static_cast<int>(fw.loop()->status().state) : -1;
  static double next_counters_s = 0.1;
  const double now = sc_core::sc_time_stamp().to_seconds();
  if (now >= next_counters_s) {
    next_counters_s += 0.1;
    const auto& c = fw.counters();
    fmt::print(
        "[{:10.6f} s] counters: polls {} loop {} fog {} lost {} bad {} refused {} incl {} bad {} compass {} gps {} "
        "host {} bad lines {}\n",
        now, c.polls, c.loop_updates, c.fog_frames, c.fog_lost, c.fog_decode_errors, c.fog_refused, c.incl_frames,
        c.incl_decode_errors, c.compass_lines, c.gps_lines, c.host_lines, c.bad_lines);
    for (auto port : {dsp::hal::Port::kFog, dsp::hal::Port::kIncl}) {
      const auto pc = fw.fpga().counters(port);
      fmt::print(
          "    FPGA port {}: good {} checksum {} skipped {} overrun {} line_err {} rx overrun {} frame drops {} "
          "status {:#06x}\n",
          static_cast<int>(port), pc.good, pc.checksum, pc.skipped, pc.overrun, pc.line_err, pc.overrun_count,
          pc.frame_drop_count, fw.fpga().port_status(port));
    }
    std::fflush(stdout);
  }
  if (st == last_state && loop == last_loop && fault == last_fault) return;
  last_state = st;
  last_loop = loop;
  last_fault = fault;
  fmt::print("[{:10.6f} s] firmware {} fault {} loop state {} dial {:.5f} deg\n", sc_core::sc_time_stamp().to_seconds(),
             dsp::app::to_string(fw.state()), dsp::app::to_string(fw.fault()), loop,
             fw.loop() ? fw.loop()->status().angle_rad * 180.0 / 3.14159265358979323846 : 0.0);
  std::fflush(stdout);
}
}  // namespace

RtlResult run_rtl_scenario(const RtlScenario& sc) {
  const dsp::app::FirmwareConfig cfg = sc.firmware;
  const bool verbose = sc.verbose;
  // The firmware lives on its thread's stack for the whole run (its main never returns): the
  // platform asks it what its driver still holds for the output port.
  dsp::app::Firmware* running = nullptr;
  RtlScenario with_queue = sc;
  with_queue.firmware_output_queued = [&running] { return running ? running->fpga().tx_pending() : 0; };
  return run_rtl_scenario(with_queue, [cfg, verbose, &running](dsp::hal::Bus& bus) {
    dsp::app::Firmware fw(bus, cfg);
    running = &fw;
    // The board's main loop (dsp/app/main_loop.hpp); the simulation's end stops this thread.
    dsp::app::run_main_loop(
        fw, bus, [] { return false; },
        [&fw, verbose] {
          if (verbose) trace_state(fw);
        });
  });
}

}  // namespace nf::vp
