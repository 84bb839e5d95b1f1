#include "dsp/protocol/inclinometer_frame.hpp"

#include <cstdlib>
#include <string>

#include "dsp/math/units.hpp"
#include "dsp/protocol/binary_frame.hpp"
#include "dsp/protocol/byte_order.hpp"

namespace nf::dsp::protocol {
namespace {

Expected<double> angle_rad(std::uint32_t raw, const char* field) {
  const double deg = (static_cast<double>(raw) - kInclinometerZero) * kInclinometerLsbDeg;
  if (std::abs(deg) > 90.0)
    return make_error(field, "raw " + std::to_string(raw) + " is " + std::to_string(deg) + " deg, beyond +-90 deg");
  return deg_to_rad(deg);
}

}  // namespace

Expected<InclinometerFrame> decode_inclinometer_frame(const std::uint8_t* frame, std::size_t n) {
  if (auto e = check_binary_frame(ref::kInclinometerProfile, frame, n)) return *e;
  const Expected<double> x = angle_rad(read_u24_be(frame + 2), "x");
  if (!x) return x.error();
  const Expected<double> y = angle_rad(read_u24_be(frame + 5), "y");
  if (!y) return y.error();
  InclinometerFrame f;
  f.pitch_rad = *x;
  f.roll_rad = *y;
  f.temperature_c = read_i16_be(frame + 8) * 0.01;
  f.status = frame[10];
  return f;
}

}  // namespace nf::dsp::protocol
