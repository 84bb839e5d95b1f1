#pragma once
// The gyro's noise beyond white (its Allan figures) as the covariance it gives the dwell means,
// so that the solver's 1-sigma counts it (docs/solver.md section "Honest sigma").
//
// Flicker (bias instability B, IEEE Std 952: two-sided PSD B^2 / (2 pi |f|), Allan floor
// sqrt(2 ln 2 / pi) B = 0.664 B) and rate random walk (q: two-sided PSD q^2 / (2 pi f)^2) have no
// finite variance, only finite variances of contrasts (combinations whose weights sum to zero).
// Their generalized autocovariances R(tau) = -(B^2 / pi) ln|tau| (the Fourier transform of the
// PSD, a Frullani integral) and -(q^2 / 2) |tau| (any constant added is harmless) give every
// contrast of interval means exactly; the solver's heading and latitude are
// such contrasts, because a bias per axis is estimated beside them.

namespace nf::dsp {

struct DriftNoise {
  double bias_instability_radps = 0.0;  // B, as a data sheet states it (the Allan floor / 0.664)
  double rrw_radps_per_rts = 0.0;       // q, rad/s/sqrt(s)
  // Sum of the two, for contrasts only. Means over [a, b] and [c, d] (seconds, a < b, c < d).
  double mean_covariance(double a, double b, double c, double d) const;
};

// Allan variance at cluster time tau of white noise `arw_radprs` (rad/sqrt(s)) plus `drift`:
// arw^2 / tau + (2 ln 2 / pi) B^2 + q^2 tau / 3, the sum of the textbook terms.
double allan_variance(double arw_radprs, const DriftNoise& drift, double tau_s);

}  // namespace nf::dsp
