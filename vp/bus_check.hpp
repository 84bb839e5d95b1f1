#pragma once
// A small firmware for the platform's own test (vp_bus_test), independent of dsp/app: it proves
// the EMIF cycles, the interrupt line, the ADC and the gate path on the Verilated top before and
// beside the real firmware. Every check appends a line to `log` and counts a failure when wrong;
// then it idles forever (the simulation's time limit ends it).

#include <string>
#include <vector>

#include "dsp/hal/bus.hpp"

namespace nf::vp {

struct BusCheckReport {
  std::vector<std::string> log;
  int failures = 0;
  bool done = false;
};

void bus_check_main(dsp::hal::Bus& bus, BusCheckReport& report);

}  // namespace nf::vp
