#pragma once
// Error statistics of a Monte Carlo campaign.

#include <vector>

namespace nf::app {

struct ErrorStats {
  int n = 0;
  double mean = 0.0;
  double rms = 0.0;
  double rms_low = 0.0;  // 95 % confidence interval of the RMS (errors taken as zero-mean normal)
  double rms_high = 0.0;
  double max_abs = 0.0;
};

ErrorStats error_stats(const std::vector<double>& errors);

// Quantile p of the chi-square distribution with k degrees of freedom (Wilson-Hilferty; relative
// error below 1e-3 for k >= 30, which is all a campaign uses).
double chi_square_quantile(double p, double k);

// Quantile p of the standard normal distribution (Acklam's rational approximation, |error| < 1.2e-9).
double normal_quantile(double p);

}  // namespace nf::app
