#pragma once
// Generated from refmodel/encoder/encoder_consts.json by scripts/gen_consts.py: do not edit
// (change the json, then cmake --build --preset ci --target consts_files).
// The constants of the sin/cos encoder interpolator nf_encoder_interp (docs/encoder.md says where
// each comes from): the refmodel and, through it, the HLS kernel take them from here, and the RTL
// reads the same numbers from the package nf_encoder_pkg (rtl/encoder/generated/nf_encoder_pkg.sv).

#include <array>
#include <cstdint>

namespace nf::ref::encoder {

struct Consts {
  // s_sin_i, s_cos_i: signed ADC samples
  static constexpr int kInputBits = 16;
  // m_phase_o: 2^16 per signal period
  static constexpr int kPhaseBits = 16;
  // m_position_o: signed, 2^16 per period
  static constexpr int kPositionBits = 32;
  // m_magnitude_o: unsigned, input LSB units
  static constexpr int kMagnitudeBits = 16;
  // cfg_*_gain_i: unsigned Q2.14, 16384 = 1.0
  static constexpr int kGainFracBits = 14;
  // cfg_quad_i: signed Q1.15
  static constexpr int kQuadFracBits = 15;
  // corrected sin/cos (signed, saturated): the CORDIC's input
  static constexpr int kCorrectedBits = 17;
  // sin' + cos', sin' - cos' of the statistics
  static constexpr int kSumBits = 18;
  // fraction bits appended to x, y in the CORDIC
  static constexpr int kGuardBits = 5;
  // x, y inside the CORDIC (signed)
  static constexpr int kCordicBits = 24;
  // fraction bits of the CORDIC angle z below the phase LSB
  static constexpr int kAngleFracBits = 4;
  // z: 2^20 per period, wraps
  static constexpr int kAngleBits = kPhaseBits + kAngleFracBits;
  // CORDIC iterations i = 0..iterations-1 (shift i)
  static constexpr int kIterations = 16;
  // Width of y after iteration 0; after iteration i it is y_bits_first - i, at most cordic_bits.
  // The residual angle after iteration i is below atan(2^-i) and x < 2^23, so |y| < 2^(23 - i); one
  // bit of margin gives 25 - i bits. The hardware keeps only these bits; the model wraps y to them
  // the same way.
  static constexpr int kYBitsFirst = 25;
  // atan(2^-i) / (2 pi) * 2^20, rounded to nearest: the angle step of iteration i.
  static constexpr std::array<std::int32_t, kIterations> kAtan = {
      131072, 77376, 40884, 20753, 10417, 5213, 2607, 1304, 652, 326, 163, 81, 41, 20, 10, 5};
  // fraction bits of inv_gain
  static constexpr int kInvGainFracBits = 17;
  // Magnitude: x_final = K * r * 2^guard_bits with K = prod sqrt(1 + 2^-2i) = 1.6467602578...;
  // magnitude = round(x_final * inv_gain / 2^(inv_gain_frac_bits + guard_bits)), inv_gain =
  // round(2^17 / K).
  static constexpr std::int64_t kInvGain = 79594;
  // Schedule (RTL): a sample accepted with s_valid_i at clock edge t leaves on the outputs after
  // edge t + latency - 1, i.e. m_valid_o is high latency cycles after s_valid_i (correction 12
  // edges, iterative CORDIC 16, magnitude and tracking 4: docs/encoder.md).
  static constexpr int kLatency = 32;
  // The statistics registers take the sample at edge t + stats_latency - 1.
  static constexpr int kStatsLatency = 10;
  // Throughput: a sample is taken at edge t only if none was taken at edges t - min_interval + 1 ..
  // t - 1 (the CORDIC's 16 iterations); one presented earlier is dropped (s_ready_o low, s_drop_o
  // high the clock after). The dual ADC converts at most every 68 clocks.
  static constexpr int kMinInterval = 16;
  // |step| above this (a quarter period) is overspeed.
  static constexpr int kMaxStep = 16384;
};

}  // namespace nf::ref::encoder
