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
// sample up to a third of the record (distinct integers round(10^(k / points_per_decade))).
// `clusters` is the number of non-overlapping clusters N / m; adev_error = adev / sqrt(clusters)
// (IEEE 952's 1/sqrt(2 (N/m - 1)) for non-overlapping clusters, rounded up: the overlapping estimate
// is better, so this errs on the safe side). O(N) per cluster size, from cumulative sums.
// Refuses fewer than 3 samples, a non-finite sample ("rate[i]"), tau0 <= 0, points_per_decade < 1.
Expected<std::vector<AllanPoint>> overlapping_allan_deviation(const std::vector<double>& rate, double tau0_s,
                                                              int points_per_decade = 10);

struct NoiseFigures {
  double arw = 0.0;               // angle random walk: rate unit * sqrt(s), from the -1/2 slope at tau = 1 s
  double bias_instability = 0.0;  // minimum of the curve / 0.664, rate unit
  double tau_at_minimum_s = 0.0;
};

// Reads ARW and bias instability off an Allan deviation curve.
// ARW: the local log-log slope at each point is fitted (least squares weighted by clusters) over the
// points within +-half a decade of it; the points whose slope is -1/2 +- 0.1 (white rate noise) give
// the line adev = ARW / sqrt(tau) by a cluster-weighted least-squares fit of log(adev) + log(tau)/2,
// i.e. its value at tau = 1 s. BI: the curve's minimum / 0.664 (flicker floor), and where it is; on
// a curve that still falls at its end this is only an upper bound.
// Refuses an empty curve, a point with non-positive or non-finite tau or adev ("curve[i]"), and a
// curve without a -1/2 region.
Expected<NoiseFigures> read_noise_figures(const std::vector<AllanPoint>& curve);

}  // namespace nf::dsp
