#pragma once
// One simulated north-finding run at model fidelity, following the workflow of paper section 2.2
// (DESIGN.md "Workflow"): read the compass for a coarse heading, choose the positions, turn and
// dwell at each, reduce the log to position means, solve.

#include <optional>
#include <stdexcept>
#include <vector>

#include "apps/northfinder/scenario.hpp"
#include "dsp/northfinding/general_solver.hpp"
#include "dsp/northfinding/measurement.hpp"
#include "dsp/northfinding/sample_log.hpp"

namespace nf::app {

// A run that could not give a heading (e.g. the dwells could not be found): not a user error.
class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunResult {
  double truth_heading_rad = 0.0;
  double coarse_heading_rad = 0.0;
  std::vector<double> planned_dials_rad;
  std::vector<dsp::PositionMeasurement> positions;
  dsp::Solution solution;
  double error_rad = 0.0;    // solution - truth, wrapped to [-pi, pi)
  double duration_s = 0.0;   // instrument time from the first compass reading to the last sample
  double gyro_time_s = 0.0;  // gyro time that went into the means
  // The paper's formulas on the same data, where they apply (2 or 4 positions): with the tilt
  // compensation of eq. (15) and without (eq. 2); eq. (8) for four positions.
  std::optional<double> paper_error_rad;
  std::optional<double> paper_uncompensated_error_rad;
  // The general solver told the base is level (tilt ignored), for contrast.
  std::optional<double> uncompensated_error_rad;
  dsp::SampleLog log;  // kept only when asked
};

struct RunOptions {
  bool keep_log = false;
  bool compare = false;  // also compute the paper and uncompensated solutions
};

// Throws RunFailure when the run gives no heading. The scenario must be valid (validate()).
RunResult simulate_run(const Scenario& scenario, const RunOptions& options = {});

// The solver options the run uses for this scenario and coarse heading.
dsp::SolverOptions solver_options(const Scenario& scenario, double coarse_heading_rad);

}  // namespace nf::app
