// Timings of the north-finding library on the host (docs/solver.md quotes them):
//   solve_heading for 2/4/8/32 positions, g_y only and x/y/z, latitude known and estimated;
//   reduce_log of a 120 s, 1 kHz sample log (four dwells with turns and settling);
//   overlapping Allan deviation of 1e6 samples.
// Inputs are noisy (fixed seeds) so the solver iterates as it does on real data.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "dsp/math/units.hpp"
#include "dsp/northfinding/allan.hpp"
#include "dsp/northfinding/dwell.hpp"
#include "dsp/northfinding/general_solver.hpp"

namespace {

using namespace nf::dsp;

constexpr double kLatitude = deg_to_rad(39.1);
constexpr double kHeading = deg_to_rad(123.4);
constexpr double kPitch = deg_to_rad(4.0);
constexpr double kRoll = deg_to_rad(-3.0);
constexpr double kSigma = 7e-8;  // rad/s per mean: 60 s of a 0.0019 deg/sqrt(h) gyro

std::vector<PositionMeasurement> positions(int n, bool xyz, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<double> noise(0.0, kSigma);
  std::vector<PositionMeasurement> out;
  for (int i = 0; i < n; ++i) {
    PositionMeasurement p;
    p.dial_rad = kTwoPi * i / n;
    p.pitch_rad = kPitch;
    p.roll_rad = kRoll;
    p.duration_s = 60.0;
    for (GyroAxis a : kAllGyroAxes) {
      if (!xyz && a != GyroAxis::Y) continue;
      p.rate_radps[axis_index(a)] =
          model_rate(a, kHeading, kLatitude, p.dial_rad, kPitch, kRoll) + 1e-6 + noise(engine);
      p.sigma_radps[axis_index(a)] = kSigma;
    }
    out.push_back(p);
  }
  return out;
}

// Args: positions, axes (0 = g_y, 1 = x/y/z), latitude (0 = known, 1 = estimated).
void BM_SolveHeading(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool xyz = state.range(1) != 0, estimate = state.range(2) != 0;
  const std::vector<PositionMeasurement> pos = positions(n, xyz, 7);
  SolverOptions o;
  if (!estimate) o.latitude_rad = kLatitude;
  o.coarse_heading_rad = kHeading + deg_to_rad(0.5);
  if (!solve_heading(pos, o)) {
    state.SkipWithError("solve_heading refused this set");
    return;
  }
  for (auto _ : state) {
    Expected<Solution> s = solve_heading(pos, o);
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel(std::string(xyz ? "xyz" : "y") + (estimate ? ", latitude estimated" : ", latitude known"));
}
BENCHMARK(BM_SolveHeading)
    ->ArgNames({"positions", "xyz", "est_lat"})
    ->ArgsProduct({{2, 4, 8, 32}, {0, 1}, {0}})
    ->Args({4, 0, 1})
    ->Args({8, 0, 1})
    ->Args({32, 0, 1})
    ->Args({2, 1, 1})
    ->Args({4, 1, 1})
    ->Args({8, 1, 1})
    ->Args({32, 1, 1})
    ->Unit(benchmark::kMicrosecond);

// 120 s at 1 kHz: four 28 s dwells at 0/90/180/270 deg separated by 2 s turns, g_y with white noise.
SampleLog sample_log() {
  std::mt19937_64 engine(11);
  std::normal_distribution<double> noise(0.0, 1e-6);
  SampleLog log;
  const std::size_t n = 120000;
  log.reserve(n, {false, true, false});
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * 1e-3;
    const int segment = static_cast<int>(t / 30.0);  // 0..3: each 2 s turn, then 28 s at rest
    const double in_segment = t - 30.0 * segment;
    const double turned = std::min(in_segment / 2.0, 1.0);
    const double dial = kPi / 2.0 * (segment - 1 + turned);
    log.t_s.push_back(t);
    log.dial_rad.push_back(segment == 0 ? 0.0 : dial);
    log.pitch_rad.push_back(kPitch);
    log.roll_rad.push_back(kRoll);
    log.rate_radps[1].push_back(model_rate(GyroAxis::Y, kHeading, kLatitude, log.dial_rad.back(), kPitch, kRoll) +
                                noise(engine));
  }
  return log;
}

void BM_ReduceLog(benchmark::State& state) {
  const SampleLog log = sample_log();
  const DwellOptions o;
  const auto check = reduce_log(log, o);
  if (!check || check->size() != 4) {
    state.SkipWithError("reduce_log did not find the four dwells");
    return;
  }
  for (auto _ : state) {
    auto r = reduce_log(log, o);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(log.size()));
  state.SetLabel("120 s at 1 kHz, 4 dwells");
}
BENCHMARK(BM_ReduceLog)->Unit(benchmark::kMillisecond);

void BM_OverlappingAllanDeviation(benchmark::State& state) {
  std::mt19937_64 engine(13);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> rate(static_cast<std::size_t>(state.range(0)));
  for (double& r : rate) r = noise(engine);
  for (auto _ : state) {
    auto curve = overlapping_allan_deviation(rate, 1e-3, 10);
    benchmark::DoNotOptimize(curve);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
  state.SetLabel("10 points per decade");
}
BENCHMARK(BM_OverlappingAllanDeviation)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
