#pragma once
// Widths and constants of the sin/cos encoder interpolator, in one place. The refmodel, the HLS
// kernel (hls/encoder_interp) and the RTL (rtl/encoder, as localparams) use exactly these numbers;
// docs/encoder.md explains where each one comes from.

#include <array>
#include <cstdint>

namespace nf::ref::encoder {

struct Traits {
  // Ports.
  static constexpr int kInputBits = 16;       // s_sin_i, s_cos_i: signed ADC samples
  static constexpr int kPhaseBits = 16;       // m_phase_o: 2^16 per signal period
  static constexpr int kPositionBits = 32;    // m_position_o: signed, 2^16 per period
  static constexpr int kMagnitudeBits = 16;   // m_magnitude_o: unsigned, input LSB units
  static constexpr int kGainFracBits = 14;    // cfg_*_gain_i: unsigned Q2.14, 16384 = 1.0
  static constexpr int kQuadFracBits = 15;    // cfg_quad_i: signed Q1.15

  // Inside.
  static constexpr int kCorrectedBits = 17;   // corrected sin/cos (signed, saturated): CORDIC input
  static constexpr int kSumBits = 18;         // sin' + cos', sin' - cos' of the statistics
  static constexpr int kGuardBits = 5;        // fraction bits appended to x, y in the CORDIC
  static constexpr int kCordicBits = 24;      // x, y inside the CORDIC (signed)
  static constexpr int kAngleFracBits = 4;    // fraction bits of the CORDIC angle z below the phase LSB
  static constexpr int kAngleBits = kPhaseBits + kAngleFracBits;  // z: 2^20 per period, wraps
  static constexpr int kIterations = 16;      // CORDIC iterations i = 0..15 (shift i)

  // Width of y after iteration i. The residual angle after iteration i is below atan(2^-i) and
  // x < 2^23, so |y| < 2^(23 - i); one bit of margin gives 25 - i bits (at most kCordicBits).
  // The hardware keeps only these bits; the model wraps y to them the same way.
  static constexpr int y_bits(int i) { return 25 - i > kCordicBits ? kCordicBits : 25 - i; }

  // atan(2^-i) / (2 pi) * 2^20, rounded to nearest: the angle step of iteration i.
  static constexpr std::array<std::int32_t, kIterations> kAtan = {
      131072, 77376, 40884, 20753, 10417, 5213, 2607, 1304, 652, 326, 163, 81, 41, 20, 10, 5};

  // Magnitude: x_final = K * r * 2^kGuardBits with K = prod sqrt(1 + 2^-2i) = 1.6467602578...;
  // magnitude = round(x_final * kInvGain / 2^(kInvGainFracBits + kGuardBits)), kInvGain = round(2^17/K).
  static constexpr int kInvGainFracBits = 17;
  static constexpr std::int64_t kInvGain = 79594;

  // Pipeline (RTL): a sample presented with s_valid_i before clock edge t leaves on the outputs
  // after edge t + kLatency - 1, i.e. m_valid_o is high kLatency cycles after s_valid_i.
  static constexpr int kLatency = 23;
  // The statistics registers take the sample at edge t + kStatsLatency - 1.
  static constexpr int kStatsLatency = 3;

  // |step| above this (a quarter period) is overspeed.
  static constexpr int kMaxStep = 16384;
};

}  // namespace nf::ref::encoder
