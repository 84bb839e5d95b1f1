#pragma once
// A Monte Carlo campaign over one scenario: many runs with independent seeds, the error statistics
// of the general solver (and of the paper's formulas beside it), and the Cramer-Rao bound of the
// scenario's geometry for the gyro's white noise.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "apps/northfinder/scenario.hpp"
#include "apps/northfinder/statistics.hpp"

namespace nf::app {

// What the statistics of a campaign are printed with: which scenario, which seed.
struct CampaignLabel {
  std::string scenario;  // scenario_line()
  dsp::Mode mode = dsp::Mode::TwoPosition;
  int positions = 2;
  double dwell_s = 0.0;
  std::uint64_t seed = 0;
};
CampaignLabel campaign_label(const Scenario& scenario);

// One run's raw result (a campaign's statistics are made from these, in run order).
struct RunOutcome {
  bool ok = false;
  std::string failure;
  double error = 0.0, sigma = 0.0, crb = 0.0;
  bool has_crb = false;
  std::optional<double> paper, paper_uncompensated, uncompensated;
  double gyro_time = 0.0, duration = 0.0;
};

struct MonteCarloOptions {
  int runs = 1000;
  int threads = 0;  // 0: one per core
};

struct MonteCarloResult {
  int runs = 0;
  int failures = 0;                               // runs that gave no heading (counted, never dropped silently)
  std::vector<std::string> failure_reasons;       // the first few
  ErrorStats general;                             // the general solver, tilt-compensated
  std::optional<ErrorStats> uncompensated;        // general solver told the base is level
  std::optional<ErrorStats> paper;                // eq. (15) or eq. (8)
  std::optional<ErrorStats> paper_uncompensated;  // eq. (2) or eq. (8)
  std::optional<double> crb_rad;                  // RMS over runs of the white-noise Cramer-Rao bound
  double mean_sigma_rad = 0.0;                    // RMS of the solver's reported 1-sigma
  double normalized_rms = 0.0;                    // RMS of error / reported sigma (1 when sigma is honest)
  double wall_s = 0.0;
  double gyro_time_s = 0.0;  // per run
  double duration_s = 0.0;   // per run, mean instrument time
};

using ProgressFn = std::function<void(int done, int total)>;

MonteCarloResult run_montecarlo(const Scenario& scenario, const MonteCarloOptions& options,
                                const ProgressFn& progress = {});

// Runs [first, last) of a campaign (what a shard runs), in run order.
std::vector<RunOutcome> run_outcomes(const Scenario& scenario, int first, int last, int threads,
                                     const ProgressFn& progress = {});

// The statistics of outcomes in run order (wall_s is left 0): run_montecarlo's, and a merge's.
MonteCarloResult summarize_outcomes(const std::vector<RunOutcome>& outcomes);

// Seed of run `index` of a campaign with base seed `seed` (splitmix64, so runs are independent).
std::uint64_t run_seed(std::uint64_t seed, int index);

}  // namespace nf::app
