// Throughput of the sensor simulation: GyroModel samples per second (white noise only, the
// f120h-m preset with every error term, the tactical preset) and a SimulatedInstrument dwell of
// 60 s at 1 kHz with the f120h-m gyro on g_y. The requirement is 20 M gyro samples/s on one core
// in a Release build. Run:
//   cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DNF_BUILD_TESTS=OFF
//   cmake --build build/release -j2 --target bench_sim && build/release/bench/sim/bench_sim
// items_per_second is gyro samples per second (one core; the benchmark is single-threaded).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "dsp/math/units.hpp"
#include "sim/gyro_model.hpp"
#include "sim/instrument.hpp"
#include "sim/random.hpp"

namespace {

using nf::sim::GyroModel;
using nf::sim::GyroSpec;

constexpr std::size_t kBlock = 4096;  // samples per generate() call

GyroSpec spec_of(int which) {
  if (which == 1) return *nf::sim::gyro_preset("f120h-m");
  if (which == 2) return *nf::sim::gyro_preset("tactical");
  GyroSpec s;
  s.name = "white";
  s.arw_dprh = 0.00035;
  return s;
}

// Normal deviates: sim/random.hpp's stream (Boost mt19937_64 + ziggurat) against libstdc++'s
// std::normal_distribution on the same engine.
void BM_NormalStream(benchmark::State& state) {
  nf::sim::NormalStream normal(7);
  for (auto _ : state) {
    double acc = 0.0;
    for (std::size_t i = 0; i < kBlock; ++i) acc += normal();
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kBlock));
}
BENCHMARK(BM_NormalStream);

void BM_StdNormalDistribution(benchmark::State& state) {
  boost::random::mt19937_64 engine(7);
  std::normal_distribution<double> normal;
  for (auto _ : state) {
    double acc = 0.0;
    for (std::size_t i = 0; i < kBlock; ++i) acc += normal(engine);
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kBlock));
}
BENCHMARK(BM_StdNormalDistribution);

// GyroModel::generate in blocks of kBlock samples at 1 kHz, Earth rate in, 1.5 deg C offset.
void BM_GyroGenerate(benchmark::State& state) {
  const GyroSpec spec = spec_of(static_cast<int>(state.range(0)));
  GyroModel g(spec, 1000.0, 42);
  const std::vector<double> in(kBlock, 5.7e-5);
  std::vector<double> out(kBlock);
  for (auto _ : state) {
    g.generate(in.data(), 1.5, out.data(), kBlock);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kBlock));
  state.SetLabel(spec.name);
}
BENCHMARK(BM_GyroGenerate)->Arg(0)->Arg(1)->Arg(2);

// GyroModel::sample, one call per sample.
void BM_GyroSample(benchmark::State& state) {
  const GyroSpec spec = spec_of(static_cast<int>(state.range(0)));
  GyroModel g(spec, 1000.0, 42);
  for (auto _ : state) {
    double acc = 0.0;
    for (std::size_t i = 0; i < kBlock; ++i) acc += g.sample(5.7e-5, 1.5);
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kBlock));
  state.SetLabel(spec.name);
}
BENCHMARK(BM_GyroSample)->Arg(0)->Arg(1)->Arg(2);

// A 60 s dwell at 1 kHz of the whole instrument: f120h-m on g_y, tilted base, inclinometer and
// thermal model on; arg 1 adds base sway and jitter (the truth is then computed every sample).
void BM_InstrumentDwell60s(benchmark::State& state) {
  nf::sim::InstrumentConfig c;
  c.latitude_rad = nf::dsp::deg_to_rad(39.1);
  c.base.pitch_rad = nf::dsp::deg_to_rad(4.0);
  c.base.roll_rad = nf::dsp::deg_to_rad(-3.0);
  if (state.range(0) == 1) {
    c.base.sway_amplitude_rad = 1e-5;
    c.base.sway_frequency_hz = 0.7;
    c.base.jitter_rad = 2e-6;
    c.base.jitter_tau_s = 0.2;
  }
  c.gyro[nf::dsp::axis_index(nf::dsp::GyroAxis::Y)] = nf::sim::gyro_preset("f120h-m");
  c.inclinometer.noise_rad = nf::dsp::deg_to_rad(0.001);
  c.thermal.initial_offset_c = -5.0;
  c.rate_hz = 1000.0;
  nf::sim::SimulatedInstrument inst(c);
  nf::dsp::SampleLog log;
  log.reserve(60'000, {false, true, false});
  for (auto _ : state) {
    log.t_s.clear();
    log.dial_rad.clear();
    log.pitch_rad.clear();
    log.roll_rad.clear();
    for (auto& r : log.rate_radps) r.clear();
    inst.dwell(60.0, log);
    benchmark::DoNotOptimize(log.rate_radps[1].data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 60'000);
  state.SetLabel(state.range(0) == 1 ? "swaying base" : "static base");
}
BENCHMARK(BM_InstrumentDwell60s)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
