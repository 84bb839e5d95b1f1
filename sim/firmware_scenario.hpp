#pragma once
// One seek of the real firmware against the plant through the FPGA model: power on, built-in test,
// position from the GPS, the host's SEEK, until DONE or a fault. For the tests and the timing
// campaign (bench/sim/firmware_run.cpp); the firmware type is a template parameter so that sim/
// does not depend on dsp/app.

#include <optional>
#include <string>

#include "dsp/protocol/nmea.hpp"
#include "sim/firmware_run.hpp"
#include "sim/fpga_model.hpp"
#include "sim/plant.hpp"

namespace nf::sim {

struct SeekRun {
  RunResult run;
  bool finished = false;           // ended in DONE or a fault within the time limit
  bool drained = false;            // then everything the firmware sent reached the host (output_drained)
  std::string host_text;           // everything the output UART sent
  FpgaModelStats fpga;
  double truth_heading_rad = 0.0;  // at the end of the run
};

// Runs `Firmware` (constructed as Firmware(bus, config)) until `finished(fw)` or max_sim_s,
// the host sending `seek_body` (without $ and checksum) at seek_at_s; then at_end(fw, bus, plant)
// (to read the firmware's result while it exists). After finished() the loop runs on until the
// output is drained (output_drained(): the sentences sent at DONE or FAULT, the last one
// included, are in host_text), at most kMaxTailS; run.sim_s and run.wall_s are up to finished().
inline constexpr double kMaxTailS = 2.0;  // the driver's 4096-byte queue takes 0.36 s at 115200
template <class Firmware, class Config, class Finished, class AtEnd>
SeekRun run_seek(const PlantConfig& plant_config, const Config& fw_config, const std::string& seek_body,
                 double seek_at_s, double max_sim_s, Finished&& finished, AtEnd&& at_end,
                 const FpgaModelConfig& fpga_config = {}) {
  Plant plant(plant_config);
  FpgaModel bus(plant, fpga_config);
  std::optional<Firmware> fw;
  fw.emplace(bus, fw_config);
  ScriptedHost host;
  host.at(seek_at_s, dsp::protocol::finish_nmea(seek_body));
  SeekRun r;
  r.run = run_firmware(
      bus, *fw, [&] { return finished(*fw); }, host, max_sim_s);
  r.finished = r.run.done;
  // The output UART finishes the last sentences (the firmware keeps running, its state kept).
  r.drained = run_firmware(
                  bus, *fw, [&] { return output_drained(*fw, bus); }, host, bus.time_s() + kMaxTailS)
                  .done;
  r.host_text = bus.host_received();
  r.fpga = bus.stats();
  r.truth_heading_rad = plant.true_heading_rad(bus.time_s());
  at_end(*fw, bus, plant);
  return r;
}

}  // namespace nf::sim
