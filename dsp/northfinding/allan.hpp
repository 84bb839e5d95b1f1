#pragma once
// Overlapping Allan deviation of a rate log, and the noise figures read off it (IEEE Std 952).

#include <cstddef>
#include <vector>

#include "dsp/common/expected.hpp"

namespace nf::dsp {

struct AllanPoint {
  double tau_s = 0.0;
  double adev = 0.0;        // same unit as the input rate
  double adev_error = 0.0;  // approximate 1-sigma of the estimate, adev / sqrt(number of clusters)
  std::size_t clusters = 0;
};

// Overlapping Allan deviation at cluster sizes spaced about `points_per_decade` per decade, from one
// sample up to a third of the record. Refuses fewer than 3 samples or tau0 <= 0.
Expected<std::vector<AllanPoint>> overlapping_allan_deviation(const std::vector<double>& rate,
                                                              double tau0_s, int points_per_decade = 10);

struct NoiseFigures {
  double arw = 0.0;               // angle random walk: rate unit * sqrt(s), from the -1/2 slope at tau = 1 s
  double bias_instability = 0.0;  // minimum of the curve / 0.664, rate unit
  double tau_at_minimum_s = 0.0;
};

// Reads ARW and bias instability off an Allan deviation curve. Refuses an empty curve.
Expected<NoiseFigures> read_noise_figures(const std::vector<AllanPoint>& curve);

}  // namespace nf::dsp
