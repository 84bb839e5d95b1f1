#pragma once
// Bias instability (flicker, 1/f rate noise) as a sum of first-order Gauss-Markov terms.
//
// A first-order Gauss-Markov (GM) term of variance s^2 and correlation time T has the PSD
// 2 s^2 T / (1 + (2 pi f T)^2) (IEEE Std 952 convention: the variance of a mean over a long time
// t is S(0) / t). Terms whose T are spaced by a constant ratio r and that share one variance s^2
// sum, in the limit of dense spacing, to
//     integral 2 s^2 T / (1 + (2 pi f T)^2) dT / (T ln r) = s^2 / (2 f ln r),
// a 1/f PSD. The IEEE flicker rate noise with bias instability B has the PSD B^2 / (2 pi f) and
// the flat Allan deviation sqrt(2 ln 2 / pi) B = 0.664 B. Equating gives s^2 = B^2 ln r / pi.
// With one term a decade (r = 10) from T = 0.3 s to 3e4 s the Allan deviation of the sum stays
// within -5.5 %..+1.2 % of 0.664 B from tau = 1 s to 1.6e4 s and within +-2.5 % from 3 s to
// 3000 s (tests/sim/flicker_test.cpp; the table is in docs/simulation.md). No weight is fitted.

#include <array>
#include <cstddef>

namespace nf::sim {

struct GaussMarkovTerm {
  double tau_s = 0.0;  // correlation time
  double sigma = 0.0;  // stationary 1-sigma, in the unit of the bias instability given
};

inline constexpr std::size_t kFlickerTermCount = 6;
inline constexpr double kFlickerShortestTauS = 0.3;
inline constexpr double kFlickerTauRatio = 10.0;

// The terms for bias instability `bias_instability` (any rate unit; the sigmas come out in it).
std::array<GaussMarkovTerm, kFlickerTermCount> flicker_terms(double bias_instability);

}  // namespace nf::sim
