#pragma once
// What a scenario run asks of a platform, whichever FPGA back-end runs it (sim/model_run.hpp: the
// FPGA model; vp/platform.hpp: the Verilated top in the virtual platform): the plant, the host on
// the output port, and the instrument-time limit. The run ends once the host has the answer to its
// seek (HostSession::finished()) and everything the firmware sent is in, or at the limit.

#include <functional>
#include <string>

#include "sim/host_session.hpp"
#include "sim/plant.hpp"

namespace nf::sim {

struct RunSetup {
  PlantConfig plant;
  HostSessionConfig host;
  double max_time_s = 30.0;  // instrument (FPGA) time
  // Called with every line the host receives and its time (progress for a caller).
  std::function<void(double t_s, const std::string& line)> on_host_line;
};

}  // namespace nf::sim
