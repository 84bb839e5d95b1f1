#pragma once
// A scenario run on the FPGA model (model fidelity): the plant, the FPGA model, the host session
// on the output port and the firmware in its main loop (dsp/app/main_loop.hpp), until the host has
// the answer to its seek and every sentence the firmware sent is in (the $HEHDT after the answer's
// $PNSKHDG included), or the setup's time limit. The virtual platform (vp/platform.hpp) runs the
// same RunSetup on the RTL. The firmware type is a template parameter (constructed as
// Firmware(bus, config)) so that sim/ does not link dsp/app; at_end(fw, bus, plant) reads what a
// caller wants from the firmware while it exists.

#include <optional>
#include <string>
#include <vector>

#include "sim/firmware_run.hpp"
#include "sim/fpga_model.hpp"
#include "sim/run_setup.hpp"

namespace nf::sim {

struct ModelRun {
  RunResult run;                        // sim_s, wall_s, polls; done: ended by the answer, not the limit
  bool finished = false;                // the host has the answer to its seek
  std::vector<std::string> host_lines;  // every sentence the host received
  std::string host_text;                // everything the output UART sent, as sent
  std::optional<HostHeading> last_heading;
  std::optional<HostHdt> hdt;  // the heading sentence after the last $PNSKHDG
  FpgaModelStats fpga;
  double truth_heading_rad = 0.0;  // at the end of the run
};

struct NoAtEnd {
  template <class... Args>
  void operator()(Args&&...) const {}
};

template <class Firmware, class Config, class AtEnd = NoAtEnd>
ModelRun run_on_model(const RunSetup& setup, const Config& fw_config, AtEnd&& at_end = {},
                      const FpgaModelConfig& fpga_config = {}) {
  Plant plant(setup.plant);
  FpgaModel bus(plant, fpga_config);
  std::optional<Firmware> fw;
  fw.emplace(bus, fw_config);
  HostSession host(setup.host);
  ModelRun r;
  std::size_t lines_seen = 0;
  auto on_wait = [&](FpgaModel& b) {
    const double now = b.time_s();
    const std::string bytes = b.take_host_received();
    r.host_text += bytes;
    host.feed(bytes, now);
    if (auto line = host.pending(now)) b.host_send(*line);
    for (; lines_seen < host.lines().size(); ++lines_seen)
      if (setup.on_host_line) setup.on_host_line(now, host.lines()[lines_seen]);
  };
  const auto done = [&] { return host.finished() && output_drained(*fw, bus) && !host.mid_line(); };
  r.run = run_firmware(bus, *fw, done, on_wait, setup.max_time_s);
  r.finished = host.finished();
  r.host_lines = host.lines();
  r.last_heading = host.last_heading();
  r.hdt = host.hdt_after_heading();
  r.fpga = bus.stats();
  r.truth_heading_rad = plant.true_heading_rad(bus.time_s());
  at_end(*fw, bus, plant);
  return r;
}

}  // namespace nf::sim
