#include "sim/encoder_signal.hpp"

#include <cassert>
#include <cmath>

namespace nf::sim {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
}

EncoderSignal::EncoderSignal(const EncoderSignalSpec& spec, std::uint64_t seed) : spec_(spec), noise_(seed) {
  assert(spec.lines_per_rev > 0);
  assert(spec.adc_bits >= 8 && spec.adc_bits <= 16);
  assert(spec.index_width_periods > 0 && spec.noise_lsb >= 0);
}

double EncoderSignal::electrical_rad(double dial_rad) const {
  return spec_.lines_per_rev * dial_rad + spec_.phase0_rad;
}

double EncoderSignal::sin_analog(double dial_rad) const {
  const double t = electrical_rad(dial_rad);
  return spec_.sin_offset_lsb +
         spec_.amplitude_lsb * (std::sin(t) + spec_.harmonic2 * std::sin(2 * t + spec_.harmonic2_phase_rad) +
                                spec_.harmonic3 * std::sin(3 * t + spec_.harmonic3_phase_rad));
}

double EncoderSignal::cos_analog(double dial_rad) const {
  const double t = electrical_rad(dial_rad) + spec_.quadrature_rad;
  return spec_.cos_offset_lsb + spec_.amplitude_lsb * (1 + spec_.gain_mismatch) *
                                    (std::cos(t) + spec_.harmonic2 * std::cos(2 * t + spec_.harmonic2_phase_rad) +
                                     spec_.harmonic3 * std::cos(3 * t + spec_.harmonic3_phase_rad));
}

bool EncoderSignal::index_at(double dial_rad) const {
  // Dial angle past the mark's start, wrapped to one revolution, in signal periods.
  const double rev = std::fmod(dial_rad - spec_.index_dial_rad, kTwoPi);
  const double past = (rev < 0 ? rev + kTwoPi : rev) / kTwoPi * spec_.lines_per_rev;
  return past < spec_.index_width_periods;
}

std::int16_t EncoderSignal::quantize(double v) const {
  const double lsb = std::ldexp(1.0, 16 - spec_.adc_bits);
  const double code = std::nearbyint(v / lsb) * lsb;
  const double hi = 32768.0 - lsb;
  return static_cast<std::int16_t>(code > hi ? hi : (code < -32768.0 ? -32768.0 : code));
}

EncoderSample EncoderSignal::sample(double dial_rad) {
  EncoderSample s;
  const double ns = spec_.noise_lsb > 0 ? spec_.noise_lsb * noise_() : 0.0;
  const double nc = spec_.noise_lsb > 0 ? spec_.noise_lsb * noise_() : 0.0;
  s.sin = quantize(sin_analog(dial_rad) + ns);
  s.cos = quantize(cos_analog(dial_rad) + nc);
  s.index = index_at(dial_rad);
  return s;
}

EncoderSample EncoderSignal::sample_noiseless(double dial_rad) const {
  return EncoderSample{quantize(sin_analog(dial_rad)), quantize(cos_analog(dial_rad)), index_at(dial_rad)};
}

double EncoderSignal::ideal_counts(double dial_rad) const { return electrical_rad(dial_rad) / kTwoPi * 65536.0; }

}  // namespace nf::sim
