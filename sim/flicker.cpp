#include "sim/flicker.hpp"

#include <cmath>

#include "dsp/math/units.hpp"

namespace nf::sim {

std::array<GaussMarkovTerm, kFlickerTermCount> flicker_terms(double bias_instability) {
  const double sigma = bias_instability * std::sqrt(std::log(kFlickerTauRatio) / dsp::kPi);
  std::array<GaussMarkovTerm, kFlickerTermCount> terms{};
  double tau = kFlickerShortestTauS;
  for (GaussMarkovTerm& t : terms) {
    t = {tau, sigma};
    tau *= kFlickerTauRatio;
  }
  return terms;
}

}  // namespace nf::sim
