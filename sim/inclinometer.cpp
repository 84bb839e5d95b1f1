#include "sim/inclinometer.hpp"

#include <cassert>
#include <cmath>

namespace nf::sim {

Inclinometer::Inclinometer(const InclinometerSpec& spec, std::uint64_t seed) : spec_(spec), normal_(seed) {
  assert(spec.noise_rad >= 0.0 && spec.resolution_rad >= 0.0 && spec.rate_hz > 0.0);
}

double Inclinometer::measure(double angle, double bias) {
  double v = angle + bias;
  if (spec_.noise_rad > 0.0) v += spec_.noise_rad * normal_();
  if (spec_.resolution_rad > 0.0) v = spec_.resolution_rad * std::round(v / spec_.resolution_rad);
  return v;
}

std::array<double, 2> Inclinometer::read(double pitch_rad, double roll_rad) {
  const double p = measure(pitch_rad, spec_.bias_pitch_rad);
  const double r = measure(roll_rad, spec_.bias_roll_rad);
  return {p, r};
}

}  // namespace nf::sim
