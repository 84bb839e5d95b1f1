#pragma once
// The firmware's main program, the same on every platform behind dsp::hal::Bus (bus.hpp: the model
// FPGA, the Verilated top in the virtual platform, the board's EMIF window):
//
//   for (;;) { fw.poll(); bus.wait_for_interrupt(fw.next_timeout_us()); }
//
// The board runs it for ever (board_main.cpp). A simulated platform stops it with `stop` and sees
// every wait end with `after_wait` (its host, say), and may shorten a wait with `cap_timeout_us`
// (so that it does not sleep past its time limit). Returns the number of polls.

#include <cstdint>
#include <utility>

#include "dsp/hal/bus.hpp"

namespace nf::dsp::app {

struct NoCap {
  std::uint32_t operator()(std::uint32_t timeout_us) const { return timeout_us; }
};

template <class Firmware, class Stop, class AfterWait, class CapTimeout = NoCap>
std::uint64_t run_main_loop(Firmware& fw, hal::Bus& bus, Stop&& stop, AfterWait&& after_wait,
                            CapTimeout&& cap_timeout_us = {}) {
  std::uint64_t polls = 0;
  while (!stop()) {
    fw.poll();
    ++polls;
    bus.wait_for_interrupt(cap_timeout_us(static_cast<std::uint32_t>(fw.next_timeout_us())));
    after_wait();
  }
  return polls;
}

// The board's main program: for ever.
template <class Firmware>
[[noreturn]] void run_main_loop_forever(Firmware& fw, hal::Bus& bus) {
  run_main_loop(
      fw, bus, [] { return false; }, [] {});
  for (;;) {
  }
}

}  // namespace nf::dsp::app
