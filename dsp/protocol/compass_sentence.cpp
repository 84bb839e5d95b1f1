#include "dsp/protocol/compass_sentence.hpp"

#include <array>
#include <cmath>
#include <string>

#include "dsp/math/units.hpp"
#include "dsp/protocol/text.hpp"

namespace nf::dsp::protocol {

Expected<CompassReading> decode_compass_sentence(std::string_view line) {
  if (line.size() > 40) return make_error("length", std::to_string(line.size()) + " characters, expected at most 40");
  if (line.size() >= 2 && line.substr(line.size() - 2) == "\r\n") line.remove_suffix(2);
  std::array<std::string_view, 3> f;
  std::size_t begin = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t comma = line.find(',', begin);
    if ((i < 2) != (comma != std::string_view::npos))
      return make_error("fields", "'" + printable(line) + "': expected heading,roll,pitch");
    f[i] = line.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin);
    begin = comma + 1;
  }
  static constexpr const char* kNames[3] = {"heading", "roll", "pitch"};
  std::array<double, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::optional<double> x = parse_decimal(f[i]);
    if (!x) return make_error(kNames[i], "'" + printable(f[i]) + "' is not a number of degrees");
    v[i] = *x;
  }
  if (!(v[0] >= 0.0 && v[0] < 360.0)) return make_error("heading", std::to_string(v[0]) + " deg is outside [0, 360)");
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(v[i]) > 180.0) return make_error(kNames[i], std::to_string(v[i]) + " deg is outside [-180, 180]");
  return CompassReading{deg_to_rad(v[0]), deg_to_rad(v[1]), deg_to_rad(v[2])};
}

}  // namespace nf::dsp::protocol
