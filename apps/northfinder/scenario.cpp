#include "apps/northfinder/scenario.hpp"

#include <cmath>

#include <fmt/format.h>

#include "apps/northfinder/input_error.hpp"
#include "dsp/northfinding/general_solver.hpp"

namespace nf::app {
namespace {

[[noreturn]] void refuse(const char* flag, const std::string& message) { throw InputError("", 0, flag, message); }

}  // namespace

const char* mode_name(dsp::Mode mode) {
  switch (mode) {
    case dsp::Mode::TwoPosition: return "2pos";
    case dsp::Mode::FourPosition: return "4pos";
    case dsp::Mode::NPosition: return "npos";
  }
  return "?";
}

void validate(const Scenario& s) {
  const double max_tilt = dsp::SolverOptions{}.max_tilt_rad;
  if (!(std::abs(s.latitude_rad) <= dsp::deg_to_rad(90.0)))
    refuse("--latitude-deg",
           fmt::format("{} deg is not a latitude (expected -90..90)", dsp::rad_to_deg(s.latitude_rad)));
  if (!(std::abs(s.pitch_rad) <= max_tilt))
    refuse("--pitch-deg", fmt::format("{} deg is beyond the compensable tilt range (+-{} deg)",
                                      dsp::rad_to_deg(s.pitch_rad), dsp::rad_to_deg(max_tilt)));
  if (!(std::abs(s.roll_rad) <= max_tilt))
    refuse("--roll-deg", fmt::format("{} deg is beyond the compensable tilt range (+-{} deg)",
                                     dsp::rad_to_deg(s.roll_rad), dsp::rad_to_deg(max_tilt)));
  if (!std::isfinite(s.heading_rad)) refuse("--heading-deg", "expected a finite angle");
  const double min_dwell = s.dwell_options.settle_s + s.dwell_options.min_dwell_s;
  if (!(s.dwell_s >= min_dwell))
    refuse("--dwell-s", fmt::format("{} s is too short: the first {} s after a turn are discarded and a dwell "
                                    "needs at least {} s more",
                                    s.dwell_s, s.dwell_options.settle_s, s.dwell_options.min_dwell_s));
  if (!(s.rate_hz >= 1.0 && s.rate_hz <= 100000.0)) refuse("--rate-hz", "expected a gyro rate of 1..100000 Hz");
  if (s.dwell_s * s.rate_hz < 10.0) refuse("--dwell-s", "a dwell needs at least 10 gyro samples");
  if (!s.axes[0] && !s.axes[1] && !s.axes[2]) refuse("--axes", "expected at least one gyro axis");
  if (s.plan.mode == dsp::Mode::NPosition && (s.plan.positions < 2 || s.plan.positions > 72))
    refuse("--positions", fmt::format("{} positions: expected 2..72", s.plan.positions));
  if (s.compass_readings < 1) refuse("--compass-readings", "expected at least one reading");
}

sim::InstrumentConfig instrument_config(const Scenario& s) {
  sim::InstrumentConfig c;
  c.latitude_rad = s.latitude_rad;
  c.base = s.disturbance;
  c.base.heading_rad = s.heading_rad;
  c.base.pitch_rad = s.pitch_rad;
  c.base.roll_rad = s.roll_rad;
  for (std::size_t a = 0; a < 3; ++a)
    if (s.axes[a]) c.gyro[a] = s.gyro;
  c.inclinometer = s.inclinometer;
  c.compass = s.compass;
  c.turntable = s.turntable;
  c.rate_hz = s.rate_hz;
  c.gyro_on_s = s.gyro_on_s;
  c.seed = s.seed;
  return c;
}

}  // namespace nf::app
