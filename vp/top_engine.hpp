#pragma once
// The Verilated nf_top inside the virtual platform, bound to the pins (top_pins.hpp). Two engines
// with the same pins, chosen at build time (each links its own Verilator run-time, so one per
// executable):
//   - fast (fast_top.cpp, Vnf_top in C++ mode): one SC_THREAD clocks the model in a plain C++ loop
//     and meets SystemC only where something happens. It runs clock after clock until either an
//     output pin changes (it then publishes the outputs at that clock and yields) or the next
//     instant at which any other process is scheduled (sc_time_to_pending_activity()), so no
//     device's input change is ever missed or seen late: cycle-equivalent to a clocked model whose
//     inputs are sampled at the rising edge, with outputs visible one clock after the edge that
//     made them (a clock-to-output delay under one period; every external interface is
//     asynchronous to the FPGA clock anyway). No sc_clock exists: devices use time, not the clock.
//   - sc (sc_top.cpp, Vnf_top_sc in SystemC mode): the model's ports bound to the pins and an
//     sc_clock; Verilator's own SystemC evaluation. Simple, and slower (two SystemC evaluations of
//     the model per clock).

#include <cstdint>
#include <memory>
#include <string>

#include "vp/top_pins.hpp"

namespace nf::vp {

struct EngineStats {
  std::uint64_t cycles = 0;       // FPGA clocks simulated
  std::uint64_t sync_points = 0;  // fast engine: times it yielded to SystemC
};

class TopEngine {
 public:
  virtual ~TopEngine() = default;
  virtual EngineStats stats() const = 0;
  virtual const char* name() const = 0;
};

// `fst_path` non-empty: dump an FST waveform of the whole top there (GTKWave).
std::unique_ptr<TopEngine> make_top_engine(TopPins& pins, const std::string& fst_path);

}  // namespace nf::vp
