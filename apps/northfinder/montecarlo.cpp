#include "apps/northfinder/montecarlo.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "apps/northfinder/report.hpp"
#include "apps/northfinder/simulated_run.hpp"
#include "dsp/math/units.hpp"

namespace nf::app {
namespace {

RunOutcome one_run(const Scenario& base, int index) {
  Scenario s = base;
  s.seed = run_seed(base.seed, index);
  RunOutcome o;
  try {
    const RunResult r = simulate_run(s, RunOptions{false, true});
    o.ok = true;
    o.error = r.error_rad;
    o.sigma = r.solution.sigma_heading_rad;
    o.paper = r.paper_error_rad;
    o.paper_uncompensated = r.paper_uncompensated_error_rad;
    o.uncompensated = r.uncompensated_error_rad;
    o.gyro_time = r.gyro_time_s;
    o.duration = r.duration_s;
    if (s.gyro.arw_dprh > 0.0) {
      // The bound for this run's geometry (measured dials, tilts, durations) and white noise.
      const double arw = dsp::arw_dprh_to_radprs(s.gyro.arw_dprh);
      std::vector<dsp::PositionMeasurement> geometry = r.positions;
      for (dsp::PositionMeasurement& p : geometry)
        for (std::size_t a = 0; a < 3; ++a)
          if (p.rate_radps[a]) p.sigma_radps[a] = arw / std::sqrt(p.duration_s);
      const auto crb = dsp::cramer_rao_heading_sigma(geometry, r.truth_heading_rad, s.latitude_rad,
                                                     solver_options(s, r.coarse_heading_rad));
      if (crb) {
        o.crb = *crb;
        o.has_crb = true;
      }
    }
  } catch (const RunFailure& e) {
    o.failure = e.what();
  }
  return o;
}

std::optional<ErrorStats> optional_stats(const std::vector<RunOutcome>& outcomes,
                                         std::optional<double> RunOutcome::*field) {
  std::vector<double> e;
  for (const RunOutcome& o : outcomes)
    if (o.ok && (o.*field)) e.push_back(*(o.*field));
  if (e.empty()) return std::nullopt;
  return error_stats(e);
}

}  // namespace

std::uint64_t run_seed(std::uint64_t seed, int index) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(index) + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

CampaignLabel campaign_label(const Scenario& s) {
  CampaignLabel c;
  c.scenario = scenario_line(s);
  c.mode = s.plan.mode;
  c.positions =
      s.plan.mode == dsp::Mode::NPosition ? s.plan.positions : (s.plan.mode == dsp::Mode::TwoPosition ? 2 : 4);
  c.dwell_s = s.dwell_s;
  c.seed = s.seed;
  return c;
}

std::vector<RunOutcome> run_outcomes(const Scenario& scenario, int first, int last, int threads_wanted,
                                     const ProgressFn& progress) {
  const int runs = std::max(last - first, 0);
  std::vector<RunOutcome> outcomes(static_cast<std::size_t>(runs));
  if (runs == 0) return outcomes;
  int threads = threads_wanted > 0 ? threads_wanted : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::clamp(threads, 1, runs);
  std::atomic<int> next{0}, done{0};
  std::mutex progress_mutex;
  auto worker = [&] {
    for (int i = next++; i < runs; i = next++) {
      outcomes[static_cast<std::size_t>(i)] = one_run(scenario, first + i);
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(d, runs);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return outcomes;
}

MonteCarloResult run_montecarlo(const Scenario& scenario, const MonteCarloOptions& options,
                                const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  MonteCarloResult m =
      summarize_outcomes(run_outcomes(scenario, 0, std::max(options.runs, 1), options.threads, progress));
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return m;
}

MonteCarloResult summarize_outcomes(const std::vector<RunOutcome>& outcomes) {
  MonteCarloResult m;
  m.runs = static_cast<int>(outcomes.size());
  std::vector<double> errors;
  double crb2 = 0.0, sigma2 = 0.0, z2 = 0.0, gyro_time = 0.0, duration = 0.0;
  int n_crb = 0;
  for (const RunOutcome& o : outcomes) {
    if (!o.ok) {
      ++m.failures;
      if (m.failure_reasons.size() < 5) m.failure_reasons.push_back(o.failure);
      continue;
    }
    errors.push_back(o.error);
    sigma2 += o.sigma * o.sigma;
    if (o.sigma > 0.0) z2 += (o.error / o.sigma) * (o.error / o.sigma);
    gyro_time += o.gyro_time;
    duration += o.duration;
    if (o.has_crb) {
      crb2 += o.crb * o.crb;
      ++n_crb;
    }
  }
  m.general = error_stats(errors);
  const double n_ok = std::max<double>(1.0, static_cast<double>(errors.size()));
  m.mean_sigma_rad = std::sqrt(sigma2 / n_ok);
  m.normalized_rms = std::sqrt(z2 / n_ok);
  m.gyro_time_s = gyro_time / n_ok;
  m.duration_s = duration / n_ok;
  if (n_crb > 0) m.crb_rad = std::sqrt(crb2 / n_crb);
  m.paper = optional_stats(outcomes, &RunOutcome::paper);
  m.paper_uncompensated = optional_stats(outcomes, &RunOutcome::paper_uncompensated);
  m.uncompensated = optional_stats(outcomes, &RunOutcome::uncompensated);
  return m;
}

}  // namespace nf::app
