#pragma once
// The turntable encoder's analogue signals as the FPGA's dual simultaneous-sampling ADC sees them:
// a sin/cos incremental encoder with `lines_per_rev` signal periods per dial revolution (2048 by
// default), with the usual errors of such a sensor and its front end:
//   sin = o_s + B [sin(t) + h2 sin(2t + p2) + h3 sin(3t + p3)]
//   cos = o_c + B (1 + g) [cos(t + q) + h2 cos(2(t + q) + p2) + h3 cos(3(t + q) + p3)]
// with t = lines_per_rev * (dial angle) + phase0 the electrical angle (it rises, sin first, when
// the dial turns counter-clockwise seen from above: DESIGN.md's positive eta), B the amplitude,
// o the offsets, g the gain mismatch, q the quadrature (phase) error, h2, h3 the relative 2nd and
// 3rd harmonics. Then white Gaussian ADC noise per channel, quantization to adc_bits (left-aligned
// in the signed 16-bit sample, as the FPGA receives it) and clipping at full scale.
// The reference mark (index) is high while the dial is within index_width_periods signal periods
// after index_dial_rad (once per revolution).
// All amplitudes are in 16-bit ADC LSB (full scale +-32768).

#include <cstdint>

#include "sim/random.hpp"

namespace nf::sim {

struct EncoderSignalSpec {
  int lines_per_rev = 2048;
  double amplitude_lsb = 24000;    // B: sin channel amplitude
  double sin_offset_lsb = 0;       // o_s
  double cos_offset_lsb = 0;       // o_c
  double gain_mismatch = 0;        // g: cos amplitude is B (1 + g)
  double quadrature_rad = 0;       // q: cos channel leads by q
  double harmonic2 = 0;            // h2, relative to the fundamental
  double harmonic2_phase_rad = 0;  // p2
  double harmonic3 = 0;            // h3
  double harmonic3_phase_rad = 0;  // p3
  double noise_lsb = 0;            // ADC noise, 1 sigma per channel
  int adc_bits = 16;               // 8..16: the LSB of the sample is 2^(16 - adc_bits)
  double phase0_rad = 0;           // electrical angle at dial angle 0
  double index_dial_rad = 0;       // dial angle where the reference mark starts
  double index_width_periods = 0.5;
};

struct EncoderSample {
  std::int16_t sin = 0;
  std::int16_t cos = 0;
  bool index = false;
};

class EncoderSignal {
 public:
  // `seed` seeds the ADC noise (one stream per encoder).
  EncoderSignal(const EncoderSignalSpec& spec, std::uint64_t seed);

  const EncoderSignalSpec& spec() const { return spec_; }

  // The electrical angle t (rad, not wrapped) of a dial angle.
  double electrical_rad(double dial_rad) const;
  // The analogue channel values before noise and quantization (LSB).
  double sin_analog(double dial_rad) const;
  double cos_analog(double dial_rad) const;
  // Whether the reference mark is on at this dial angle.
  bool index_at(double dial_rad) const;

  // One ADC conversion at this dial angle: noise, quantization, clipping.
  EncoderSample sample(double dial_rad);
  // The same without noise (quantization and clipping only).
  EncoderSample sample_noiseless(double dial_rad) const;

  // The ideal interpolator count of a dial angle: 2^16 per signal period (position units of
  // nf_encoder_interp), not wrapped.
  double ideal_counts(double dial_rad) const;

 private:
  std::int16_t quantize(double v) const;

  EncoderSignalSpec spec_;
  NormalStream noise_;
};

}  // namespace nf::sim
