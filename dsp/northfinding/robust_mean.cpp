// Median/MAD outlier rejection and the mean of what is left (see dwell.hpp).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dsp/northfinding/dwell.hpp"

namespace nf::dsp {
namespace {

constexpr double kMadToSigma = 1.4826;         // 1 / Phi^-1(3/4): MAD of a Gaussian is 0.6745 sigma
constexpr double kMeanAbsDevToSigma = 1.2533;  // sqrt(pi/2): E|x - mu| of a Gaussian is 0.7979 sigma

double median_in_place(std::vector<double>& v) {
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  const double lower = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

}  // namespace

Expected<RobustMean> robust_mean(const double* x, std::size_t n, double outlier_k) {
  if (n == 0 || x == nullptr) return make_error("samples", "no samples");
  if (!(std::isfinite(outlier_k) && outlier_k > 0.0)) return make_error("outlier_k", "must be positive");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return make_error("samples[" + std::to_string(i) + "]", "not a finite number");

  std::vector<double> work(x, x + n);
  const double median = median_in_place(work);
  double abs_dev_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    work[i] = std::abs(x[i] - median);
    abs_dev_sum += work[i];
  }
  double scale = kMadToSigma * median_in_place(work);
  if (scale == 0.0) scale = kMeanAbsDevToSigma * abs_dev_sum / static_cast<double>(n);
  const double limit = outlier_k * scale;

  RobustMean out;
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(x[i] - median) <= limit) {
      sum += x[i];
      ++out.kept;
    }
  out.rejected = n - out.kept;
  out.mean = sum / static_cast<double>(out.kept);
  if (out.kept >= 2) {
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (std::abs(x[i] - median) <= limit) ss += (x[i] - out.mean) * (x[i] - out.mean);
    out.sigma_of_mean = std::sqrt(ss / static_cast<double>(out.kept - 1) / static_cast<double>(out.kept));
  }
  return out;
}

}  // namespace nf::dsp
