#pragma once
// What the instrument knows about one dwell once it has been reduced to numbers: the solver's input.

#include <array>
#include <optional>

#include "dsp/math/frames.hpp"

namespace nf::dsp {

struct PositionMeasurement {
  double dial_rad = 0.0;    // dial angle the encoder measured during the dwell (not the nominal one)
  double pitch_rad = 0.0;   // base pitch the inclinometer measured during the dwell
  double roll_rad = 0.0;    // base roll the inclinometer measured during the dwell
  double duration_s = 0.0;  // gyro time that went into the means (after settling was discarded)
  double mid_time_s = 0.0;  // time centroid of the samples used, from the start of the run

  // Mean rate per gyro axis, rad/s, indexed by axis_index(); any subset may be present.
  std::array<std::optional<double>, 3> rate_radps{};
  // 1-sigma of each mean, rad/s, when the dwell itself or the gyro spec tells it.
  std::array<std::optional<double>, 3> sigma_radps{};

  bool has(GyroAxis a) const { return rate_radps[axis_index(a)].has_value(); }
};

}  // namespace nf::dsp
