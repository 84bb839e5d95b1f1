// Wall time of one whole north-finding run by the real firmware on the FPGA model and plant (model
// fidelity): power-on, built-in test, GPS position, coarse step, turns, dwells, solve, answer.
// Issue 6 asks for a 2-position run with 60 s dwells in under a second.

#include <benchmark/benchmark.h>

#include "apps/northfinder/firmware_sim.hpp"

namespace {

void run(benchmark::State& state, const char* mode, double dwell_s) {
  nf::app::ScenarioFile s;
  s.name = "bench";
  s.flags.mode = mode;
  s.flags.dwell_s = dwell_s;
  double instrument_s = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    s.flags.seed = seed++;
    const nf::app::FirmwareRun r = nf::app::run_model_fidelity(s);
    if (!r.as_expected) state.SkipWithError(r.verdict.c_str());
    instrument_s = r.sim_s;
  }
  state.counters["instrument_s"] = instrument_s;
}

void BM_TwoPosition60s(benchmark::State& state) { run(state, "2pos", 60.0); }
void BM_FourPosition60s(benchmark::State& state) { run(state, "4pos", 60.0); }

}  // namespace

BENCHMARK(BM_TwoPosition60s)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FourPosition60s)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
