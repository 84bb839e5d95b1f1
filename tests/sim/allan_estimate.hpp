#pragma once
// Test-side statistics of a rate series, computed here so that the simulation's tests depend on
// nothing else being written in parallel (dsp/northfinding/allan is the firmware's own).

#include <cmath>
#include <cstddef>
#include <vector>

namespace nf::sim::test {

// Overlapping Allan variance of a series `y` (any rate unit) at averaging times of m samples:
// sigma^2(m) = sum_k (S[k+2m] - 2 S[k+m] + S[k])^2 / (2 m^2 (N - 2m + 1)), S the running sum of
// y minus its mean (so that S stays small and double precision is ample).
class OverlappingAllan {
 public:
  explicit OverlappingAllan(const std::vector<double>& y) : s_(y.size() + 1, 0.0) {
    double mean = 0.0;
    for (double v : y) mean += v;
    mean /= static_cast<double>(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) s_[i + 1] = s_[i] + (y[i] - mean);
  }
  double variance(std::size_t m) const {
    const std::size_t n = s_.size() - 1;
    if (m == 0 || 2 * m > n) return NAN;
    double acc = 0.0;
    for (std::size_t k = 0; k + 2 * m <= n; ++k) {
      const double d = s_[k + 2 * m] - 2.0 * s_[k + m] + s_[k];
      acc += d * d;
    }
    const double md = static_cast<double>(m);
    return acc / (2.0 * md * md * static_cast<double>(n - 2 * m + 1));
  }
  double deviation(std::size_t m) const { return std::sqrt(variance(m)); }

 private:
  std::vector<double> s_;
};

// Means of consecutive, non-overlapping blocks of m samples.
inline std::vector<double> block_means(const std::vector<double>& y, std::size_t m) {
  std::vector<double> out;
  for (std::size_t i = 0; i + m <= y.size(); i += m) {
    double s = 0.0;
    for (std::size_t j = 0; j < m; ++j) s += y[i + j];
    out.push_back(s / static_cast<double>(m));
  }
  return out;
}

inline double mean_of(const std::vector<double>& y) {
  double s = 0.0;
  for (double v : y) s += v;
  return s / static_cast<double>(y.size());
}

inline double variance_of(const std::vector<double>& y) {
  const double m = mean_of(y);
  double s = 0.0;
  for (double v : y) s += (v - m) * (v - m);
  return s / static_cast<double>(y.size() - 1);
}

}  // namespace nf::sim::test
