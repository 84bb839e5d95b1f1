#include "apps/northfinder/simulated_run.hpp"

#include <cmath>

#include <fmt/format.h>

#include "apps/northfinder/gyro_spec_file.hpp"

#include "dsp/math/units.hpp"
#include "dsp/northfinding/dwell.hpp"
#include "dsp/northfinding/paper_formulas.hpp"
#include "dsp/northfinding/plan.hpp"
#include "sim/instrument.hpp"

namespace nf::app {
namespace {

// Circular mean of compass readings (a plain mean fails across north).
double mean_heading(sim::SimulatedInstrument& instrument, int readings) {
  double s = 0.0, c = 0.0;
  for (int i = 0; i < readings; ++i) {
    const double h = instrument.read_compass_rad();
    s += std::sin(h);
    c += std::cos(h);
  }
  return dsp::wrap_two_pi(std::atan2(s, c));
}

std::optional<double> paper_error(const std::vector<dsp::PositionMeasurement>& positions, const Scenario& s,
                                  double coarse, bool compensated, double truth) {
  if (s.plan.drift_cancelling || !s.axes[dsp::axis_index(dsp::GyroAxis::Y)]) return std::nullopt;
  const auto k = dsp::paper::paper_heading(positions, s.latitude_rad, coarse, compensated);
  if (!k) return std::nullopt;
  return dsp::wrap_pi(*k - truth);
}

}  // namespace

dsp::SolverOptions solver_options(const Scenario& s, double coarse_heading_rad) {
  dsp::SolverOptions o;
  // With --estimate-latitude the site latitude (what the GPS or the host gives) is only the start:
  // on a tilted base the mirror image of the Earth rate in the table plane fits as well as the
  // truth, and the start picks the right one (docs/solver.md).
  o.latitude_rad = s.latitude_rad;
  o.estimate_latitude = s.estimate_latitude;
  o.coarse_heading_rad = coarse_heading_rad;
  o.use_axes = s.axes;
  o.estimate_drift = s.estimate_drift;
  o.drift_noise = drift_noise_of(s.gyro);  // the 1-sigma counts the gyro's drift
  return o;
}

RunResult simulate_run(const Scenario& s, const RunOptions& options) {
  sim::SimulatedInstrument instrument(instrument_config(s));
  RunResult r;
  r.truth_heading_rad = instrument.true_heading_rad();
  r.coarse_heading_rad = mean_heading(instrument, s.compass_readings);

  auto plan = dsp::plan_dial_angles(s.plan, r.coarse_heading_rad);
  if (!plan) throw RunFailure("plan: " + plan.error().message);
  r.planned_dials_rad = *plan;

  dsp::SampleLog log;
  const std::size_t expected =
      static_cast<std::size_t>((s.dwell_s + 5.0) * s.rate_hz * static_cast<double>(r.planned_dials_rad.size()));
  log.reserve(expected, s.axes);
  for (std::size_t i = 0; i < r.planned_dials_rad.size(); ++i) {
    instrument.turn_to(r.planned_dials_rad[i], log);
    instrument.dwell(s.dwell_s, log);
    log.mark_position(static_cast<int>(i));  // a dwell at the dial of the one before stays its own
  }
  r.duration_s = instrument.time_s();

  auto positions = dsp::reduce_log(log, s.dwell_options);
  if (!positions) throw RunFailure("dwell preprocessing: " + positions.error().message);
  r.positions = std::move(*positions);
  if (r.positions.size() != r.planned_dials_rad.size())
    throw RunFailure(fmt::format("the log holds {} dwells but {} positions were planned", r.positions.size(),
                                 r.planned_dials_rad.size()));
  for (const dsp::PositionMeasurement& p : r.positions) r.gyro_time_s += p.duration_s;

  auto solution = dsp::solve_heading(r.positions, solver_options(s, r.coarse_heading_rad));
  if (!solution) {
    const dsp::Error& e = solution.error();
    throw RunFailure("solver: " + (e.field.empty() ? "" : e.field + ": ") + e.message);
  }
  r.solution = std::move(*solution);
  r.error_rad = dsp::wrap_pi(r.solution.heading_rad - r.truth_heading_rad);

  if (options.compare) {
    r.paper_error_rad = paper_error(r.positions, s, r.coarse_heading_rad, true, r.truth_heading_rad);
    r.paper_uncompensated_error_rad = paper_error(r.positions, s, r.coarse_heading_rad, false, r.truth_heading_rad);
    std::vector<dsp::PositionMeasurement> level = r.positions;
    for (dsp::PositionMeasurement& p : level) p.pitch_rad = p.roll_rad = 0.0;
    if (auto u = dsp::solve_heading(level, solver_options(s, r.coarse_heading_rad)))
      r.uncompensated_error_rad = dsp::wrap_pi(u->heading_rad - r.truth_heading_rad);
  }
  if (options.keep_log) r.log = std::move(log);
  return r;
}

}  // namespace nf::app
