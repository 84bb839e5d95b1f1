#pragma once
// The gyro's temperature offset from its reference during the warm-up (ThermalSpec):
// dT(t) = final + (initial - final) exp(-t / tau).

#include <cmath>

#include "sim/instrument.hpp"

namespace nf::sim {

inline double thermal_offset_c(const ThermalSpec& s, double t_s) {
  return s.final_offset_c + (s.initial_offset_c - s.final_offset_c) * std::exp(-t_s / s.tau_s);
}

}  // namespace nf::sim
