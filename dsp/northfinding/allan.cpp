// Overlapping Allan deviation from cumulative sums (see allan.hpp).
#include "dsp/northfinding/allan.hpp"

#include <cmath>
#include <string>

namespace nf::dsp {
namespace {

std::vector<std::size_t> cluster_sizes(std::size_t max_m, int points_per_decade) {
  std::vector<std::size_t> sizes;
  for (int k = 0;; ++k) {
    const auto m = static_cast<std::size_t>(std::llround(std::pow(10.0, static_cast<double>(k) / points_per_decade)));
    if (m > max_m) break;
    if (sizes.empty() || m != sizes.back()) sizes.push_back(m);
  }
  return sizes;
}

}  // namespace

Expected<std::vector<AllanPoint>> overlapping_allan_deviation(const std::vector<double>& rate, double tau0_s,
                                                              int points_per_decade) {
  const std::size_t n = rate.size();
  if (n < 3) return make_error("rate", "needs at least 3 samples, got " + std::to_string(n));
  if (!(std::isfinite(tau0_s) && tau0_s > 0.0)) return make_error("tau0_s", "must be positive");
  if (points_per_decade < 1) return make_error("points_per_decade", "must be at least 1");
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(rate[i])) return make_error("rate[" + std::to_string(i) + "]", "not a finite number");
    mean += rate[i];
  }
  mean /= static_cast<double>(n);

  // s[k] = sum of the first k samples, mean removed (the deviation ignores a constant; removing it
  // keeps the sums small, so differences of them lose no precision).
  std::vector<double> s(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) s[i + 1] = s[i] + (rate[i] - mean);

  std::vector<AllanPoint> curve;
  for (std::size_t m : cluster_sizes(n / 3, points_per_decade)) {
    // Difference of adjacent cluster means, times m: s[j+2m] - 2 s[j+m] + s[j].
    double sum = 0.0;
    const std::size_t terms = n - 2 * m + 1;
    for (std::size_t j = 0; j < terms; ++j) {
      const double d = s[j + 2 * m] - 2.0 * s[j + m] + s[j];
      sum += d * d;
    }
    const double md = static_cast<double>(m);
    AllanPoint p;
    p.tau_s = md * tau0_s;
    p.adev = std::sqrt(sum / (2.0 * md * md * static_cast<double>(terms)));
    p.clusters = n / m;
    p.adev_error = p.adev / std::sqrt(static_cast<double>(p.clusters));
    curve.push_back(p);
  }
  return curve;
}

}  // namespace nf::dsp
