#pragma once
// HLS kernel of the sin/cos encoder interpolator: the same block as rtl/encoder/nf_encoder_interp.sv
// and the refmodel nf::ref::encoder::EncoderInterp, written for Vitis HLS (xc7a35t, 10 ns): a
// free-running kernel (ap_ctrl_none) that takes one sample per clock (PIPELINE II=1). Widths come
// from the refmodel's traits (refmodel/encoder/encoder_traits.hpp); the integer types are
// nf::hls::int_t / uint_t (ap_int / ap_uint under the vendor tool).
//
// One call is one clock: with s_valid the sample goes through correction, CORDIC and tracking and
// its results are on `m` at once (HLS schedules the pipeline; its latency is the tool's report, not
// the RTL's 32 clocks). clear and stat_clear act in the same call. The RTL takes one sample per 16
// clocks (docs/encoder.md); this kernel keeps II=1, the same arithmetic bit for bit. C simulation:
// encoder_interp_test.cpp, against the refmodel, bit for bit.

#include "nf_hls/int.hpp"
#include "refmodel/encoder/encoder_traits.hpp"

namespace nf::hls::encoder {

using Traits = nf::ref::encoder::Traits;

using sample_t = int_t<Traits::kInputBits>;
using corrected_t = int_t<Traits::kCorrectedBits>;
using sum_t = int_t<Traits::kSumBits>;
using phase_t = uint_t<Traits::kPhaseBits>;
using position_t = int_t<Traits::kPositionBits>;
using magnitude_t = uint_t<Traits::kMagnitudeBits>;
using xy_t = int_t<Traits::kCordicBits>;
using angle_t = uint_t<Traits::kAngleBits>;

struct Config {
  int_t<16> sin_offset;
  int_t<16> cos_offset;
  uint_t<16> sin_gain;  // Q2.14
  uint_t<16> cos_gain;
  int_t<16> quad;  // Q1.15
  uint_t<16> amp_min;
  uint_t<16> amp_max;
};

struct Output {
  bool valid;
  phase_t phase;
  position_t position;
  magnitude_t magnitude;
  position_t index_position;
  bool index_seen;
  bool fault_amplitude;
  bool fault_overspeed;
};

struct Stats {
  corrected_t sin_min, sin_max, cos_min, cos_max;
  sum_t sum_min, sum_max, diff_min, diff_max;
};

}  // namespace nf::hls::encoder

// Top function (global name for the vendor flow).
void encoder_interp(bool s_valid, nf::hls::encoder::sample_t s_sin, nf::hls::encoder::sample_t s_cos, bool s_index,
                    const nf::hls::encoder::Config& cfg, bool clear, bool stat_clear, nf::hls::encoder::Output& m,
                    nf::hls::encoder::Stats& stats);
