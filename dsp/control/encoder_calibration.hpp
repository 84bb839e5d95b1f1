#pragma once
// Self-calibration of the encoder interpolator's signal corrections from what the FPGA reports
// while the dial turns (nf_encoder_interp stat_*_o, docs/encoder.md "Calibration").
//
// The FPGA keeps, since the last stat_clear, the extremes of the offset- and gain-corrected
// channels v = g_s (sin - off_s) and u = g_c (cos - off_c), and of u + v and v - u. With the
// signals sin = o_s + B sin t, cos = o_c + A cos(t + q) (q the quadrature error), over whole
// periods:
//   centre of v = g_s (o_s - off_s), half-range b = g_s B; likewise u: centre, a = g_c A;
//   half-range of v + u: S = sqrt(a^2 + b^2 - 2 a b sin q), of v - u: D = sqrt(a^2 + b^2 + 2 a b sin q)
// so sin q = (D^2 - S^2) / (4 a b), whatever correction was programmed while the extremes were
// taken. The new registers make both corrected channels T sin t and T cos t:
//   off_s = o_s, off_c = o_c, gain_s = T / B, gain_c = T / (A cos q), quad = -tan q
// (cos'' = cos' - quad sin' with cos' = (T / cos q) cos(t + q) = T cos t - T tan q sin t).
// Extremes see the noise peaks (a few sigma on every half-range alike, which cancels in the
// ratios to first order); a few turns at constant speed give enough periods (2048 per turn) for
// the extremes to be reached. Harmonic distortion is not a first-order error and stays.

#include <cstdint>

#include "dsp/common/expected.hpp"

namespace nf::dsp {

// The interpolator's correction registers (cfg_*_i of nf_encoder_interp).
struct EncoderCorrection {
  std::int16_t sin_offset = 0;
  std::int16_t cos_offset = 0;
  std::uint16_t sin_gain = 16384;  // Q2.14
  std::uint16_t cos_gain = 16384;
  std::int16_t quad = 0;  // Q1.15
};

struct EncoderExtremes {
  std::int32_t sin_min = 0, sin_max = 0;    // of v (17 bits)
  std::int32_t cos_min = 0, cos_max = 0;    // of u
  std::int32_t sum_min = 0, sum_max = 0;    // of v + u (18 bits)
  std::int32_t diff_min = 0, diff_max = 0;  // of v - u
};

// What calibrate() found, in signal units (input LSB) and radians, besides the new registers.
struct EncoderCalibration {
  EncoderCorrection correction;
  double sin_offset_lsb = 0, cos_offset_lsb = 0;
  double sin_amplitude_lsb = 0, cos_amplitude_lsb = 0;
  double quadrature_rad = 0;
  double target_amplitude_lsb = 0;
};

struct EncoderCalibrationOptions {
  // T: the corrected amplitude; 0 keeps the mean of the two measured amplitudes.
  double target_amplitude_lsb = 0;
  // Refuse extremes whose half-range is below this (a dial that did not turn, a lost signal).
  double min_amplitude_lsb = 1000;
  // Refuse a quadrature error above this (not a sin/cos pair).
  double max_quadrature_rad = 0.35;  // 20 deg
};

// New correction registers from the extremes taken with `current` programmed.
Expected<EncoderCalibration> calibrate(const EncoderExtremes& extremes, const EncoderCorrection& current,
                                       const EncoderCalibrationOptions& options = {});

}  // namespace nf::dsp
