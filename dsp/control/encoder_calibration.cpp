#include "dsp/control/encoder_calibration.hpp"

#include <cmath>
#include <string>

namespace nf::dsp {

namespace {

double centre(std::int32_t lo, std::int32_t hi) { return 0.5 * (static_cast<double>(lo) + hi); }
double half_range(std::int32_t lo, std::int32_t hi) { return 0.5 * (static_cast<double>(hi) - lo); }

template <class T>
T register_value(double v, double lo, double hi) {
  const double r = std::nearbyint(v);
  return static_cast<T>(r < lo ? lo : (r > hi ? hi : r));
}

}  // namespace

Expected<EncoderCalibration> calibrate(const EncoderExtremes& x, const EncoderCorrection& current,
                                       const EncoderCalibrationOptions& options) {
  const double g_s = current.sin_gain / 16384.0;
  const double g_c = current.cos_gain / 16384.0;
  if (current.sin_gain == 0 || current.cos_gain == 0) {
    return make_error("current.gain", "a channel gain of 0 leaves nothing to measure");
  }
  const double b = half_range(x.sin_min, x.sin_max);
  const double a = half_range(x.cos_min, x.cos_max);
  const double s = half_range(x.sum_min, x.sum_max);
  const double d = half_range(x.diff_min, x.diff_max);
  if (!(a >= options.min_amplitude_lsb && b >= options.min_amplitude_lsb && s > 0 && d > 0)) {
    return make_error("extremes", "signal half-range below " + std::to_string(options.min_amplitude_lsb) +
                                      " LSB (did the dial turn a full signal period, is the signal there?)");
  }
  const double sin_q = (d * d - s * s) / (4 * a * b);
  if (!(std::fabs(sin_q) <= std::sin(options.max_quadrature_rad))) {
    return make_error("extremes", "sum and difference extremes give a quadrature error above " +
                                      std::to_string(options.max_quadrature_rad) + " rad");
  }
  EncoderCalibration c;
  c.quadrature_rad = std::asin(sin_q);
  c.sin_offset_lsb = current.sin_offset + centre(x.sin_min, x.sin_max) / g_s;
  c.cos_offset_lsb = current.cos_offset + centre(x.cos_min, x.cos_max) / g_c;
  c.sin_amplitude_lsb = b / g_s;
  c.cos_amplitude_lsb = a / g_c;
  c.target_amplitude_lsb = options.target_amplitude_lsb > 0 ? options.target_amplitude_lsb
                                                            : 0.5 * (c.sin_amplitude_lsb + c.cos_amplitude_lsb);
  const double t = c.target_amplitude_lsb;
  c.correction.sin_offset = register_value<std::int16_t>(c.sin_offset_lsb, -32768, 32767);
  c.correction.cos_offset = register_value<std::int16_t>(c.cos_offset_lsb, -32768, 32767);
  c.correction.sin_gain = register_value<std::uint16_t>(t / c.sin_amplitude_lsb * 16384, 1, 65535);
  c.correction.cos_gain =
      register_value<std::uint16_t>(t / (c.cos_amplitude_lsb * std::cos(c.quadrature_rad)) * 16384, 1, 65535);
  c.correction.quad = register_value<std::int16_t>(-std::tan(c.quadrature_rad) * 32768, -32768, 32767);
  return c;
}

}  // namespace nf::dsp
