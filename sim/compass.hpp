#pragma once
// One electronic-compass reading of the base heading (CompassSpec): heading + bias + noise,
// wrapped to [0, 2 pi).

#include "dsp/math/units.hpp"
#include "sim/instrument.hpp"
#include "sim/random.hpp"

namespace nf::sim {

inline double compass_reading_rad(const CompassSpec& c, double heading_rad, NormalStream& normal) {
  return dsp::wrap_two_pi(heading_rad + c.bias_rad + c.noise_rad * normal());
}

}  // namespace nf::sim
