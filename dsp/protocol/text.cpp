#include "dsp/protocol/text.hpp"

#include <charconv>
#include <cmath>

namespace nf::dsp::protocol {
namespace {
constexpr char kHex[] = "0123456789ABCDEF";
}

std::string hex2(std::uint8_t b) { return hex_n(b, 1); }

std::string hex_n(std::uint32_t v, std::size_t bytes) {
  std::string s = "0x";
  for (std::size_t i = 2 * bytes; i-- > 0;) s += kHex[(v >> (4 * i)) & 0xFu];
  return s;
}

std::optional<double> parse_decimal(std::string_view f) {
  // Only digits, one point and a leading sign: NMEA and the compass never send exponents.
  if (f.empty() || f.size() > 24) return std::nullopt;
  std::size_t i = (f[0] == '-' || f[0] == '+') ? 1 : 0;
  bool digit = false, point = false;
  for (std::size_t k = i; k < f.size(); ++k) {
    if (f[k] >= '0' && f[k] <= '9')
      digit = true;
    else if (f[k] == '.' && !point)
      point = true;
    else
      return std::nullopt;
  }
  if (!digit) return std::nullopt;
  if (f[0] == '+') f.remove_prefix(1);
  double v = 0.0;
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
  if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long> parse_count(std::string_view f) {
  if (f.empty() || f.size() > 9) return std::nullopt;
  for (char c : f)
    if (c < '0' || c > '9') return std::nullopt;
  long v = 0;
  std::from_chars(f.data(), f.data() + f.size(), v);
  return v;
}

std::string printable(std::string_view f) {
  std::string s;
  for (char c : f.substr(0, 24)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7F)
      s += c;
    else
      s += std::string("\\x") + kHex[u >> 4] + kHex[u & 0xF];
  }
  if (f.size() > 24) s += "...";
  return s;
}

}  // namespace nf::dsp::protocol
