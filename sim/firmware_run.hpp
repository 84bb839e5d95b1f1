#pragma once
// Runs the firmware's main program (dsp/app/main_loop.hpp, the same loop as on the board) against
// the FPGA model until `done()` says so or `max_sim_s` of FPGA time have passed. The firmware is
// anything with poll() and next_timeout_us() (nf::dsp::app::Firmware, or a test's scripted
// stand-in); a host hook runs after every wait (a host model that sends commands at given times).

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dsp/app/main_loop.hpp"
#include "sim/fpga_model.hpp"

namespace nf::sim {

struct RunResult {
  double sim_s = 0.0;   // FPGA time at the end
  double wall_s = 0.0;  // host time the loop took
  std::uint64_t polls = 0;
  bool done = false;  // done() ended it (not the time limit)
};

template <class Firmware, class Done, class Host>
RunResult run_firmware(FpgaModel& bus, Firmware& fw, Done&& done, Host&& host, double max_sim_s) {
  RunResult r;
  const auto t0 = std::chrono::steady_clock::now();
  r.polls = dsp::app::run_main_loop(
      fw, bus, [&] { return (r.done = done()) || bus.time_s() >= max_sim_s; }, [&] { host(bus); },
      [&](std::uint32_t timeout) {  // no sleep past the time limit
        const double left_us = (max_sim_s - bus.time_s()) * 1e6;
        return static_cast<double>(timeout) > left_us ? static_cast<std::uint32_t>(left_us) + 1 : timeout;
      });
  r.sim_s = bus.time_s();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// Everything the firmware has sent is on the host's side of the output port: nothing left in the
// firmware's transmit queue (its driver's, fw.fpga().tx_pending()), the FPGA's transmit FIFO empty
// and its UART idle. A run that stops at the answer to its seek stops here, not before: the
// sentences sent with the answer ($PNSKHDG, then $HEHDT) are then all in (DESIGN.md: every
// sentence reaches the host, the last one included).
template <class Firmware>
bool output_drained(Firmware& fw, const FpgaModel& bus) {
  return fw.fpga().tx_pending() == 0 && bus.tx_idle();
}

// A host that sends each line at its time (seconds of FPGA time), in order.
class ScriptedHost {
 public:
  void at(double t_s, std::string line) { script_.push_back({t_s, std::move(line)}); }
  void operator()(FpgaModel& bus) {
    while (next_ < script_.size() && bus.time_s() >= script_[next_].t) bus.host_send(script_[next_++].line);
  }
  // The FPGA time of the next line (none: a large value), for a firmware timeout that wakes it.
  double next_s() const { return next_ < script_.size() ? script_[next_].t : 1e300; }

 private:
  struct Line {
    double t;
    std::string line;
  };
  std::vector<Line> script_;
  std::size_t next_ = 0;
};

}  // namespace nf::sim
