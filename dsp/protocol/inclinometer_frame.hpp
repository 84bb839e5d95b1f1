#pragma once
// The inclinometer's 12-byte frame (DESIGN.md "Serial protocols", refmodel kInclinometerProfile).

#include <cstddef>
#include <cstdint>

#include "dsp/common/expected.hpp"

namespace nf::dsp::protocol {

struct InclinometerFrame {
  double pitch_rad = 0.0;  // X: (raw - 3000000) * 1e-5 deg
  double roll_rad = 0.0;   // Y
  double temperature_c = 0.0;
  std::uint8_t status = 0;
};

inline constexpr std::uint32_t kInclinometerZero = 3000000;  // raw value of 0 deg
inline constexpr double kInclinometerLsbDeg = 1e-5;

// Refuses length, header and checksum errors, and a raw angle beyond +-90 deg ("x", "y").
Expected<InclinometerFrame> decode_inclinometer_frame(const std::uint8_t* frame, std::size_t n);

}  // namespace nf::dsp::protocol
