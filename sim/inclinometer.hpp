#pragma once
// The inclinometer on the base: each reading is the base's actual pitch and roll at the reading's
// time plus a constant bias and white noise, quantized to its resolution (1e-5 deg, the frame's
// LSB in DESIGN.md; 0 leaves it unquantized).

#include <array>
#include <cstdint>

#include "sim/instrument.hpp"
#include "sim/random.hpp"

namespace nf::sim {

class Inclinometer {
 public:
  Inclinometer(const InclinometerSpec& spec, std::uint64_t seed);

  // One reading {pitch, roll} of the actual tilt.
  std::array<double, 2> read(double pitch_rad, double roll_rad);

 private:
  double measure(double angle, double bias);

  InclinometerSpec spec_;
  NormalStream normal_;
};

}  // namespace nf::sim
