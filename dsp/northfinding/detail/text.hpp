#pragma once
// Internal: numbers and field names in refusal messages (std::to_chars: no I/O, no locale).

#include <array>
#include <charconv>
#include <cstddef>
#include <string>

#include "dsp/math/frames.hpp"
#include "dsp/math/units.hpp"

namespace nf::dsp::detail {

// Shortest general form with `digits` significant digits, e.g. 15, 0.0021, 1.5e-07.
inline std::string number(double v, int digits = 6) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, digits);
  return std::string(buf.data(), res.ptr);
}

inline std::string degrees(double rad) { return number(rad_to_deg(rad)) + " deg"; }

// "positions[3].pitch", "positions[0].rate.y".
inline std::string position_field(std::size_t i, const std::string& member) {
  return "positions[" + std::to_string(i) + "]." + member;
}
inline std::string axis_member(const char* what, GyroAxis a) { return std::string(what) + "." + axis_name(a); }

}  // namespace nf::dsp::detail
