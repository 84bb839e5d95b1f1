#include "encoder_interp.hpp"

namespace nf::hls::encoder {
namespace {

// Saturate to a signed 17-bit value.
template <int W>
corrected_t sat17(const int_t<W>& v) {
  if (v > 65535) return corrected_t(65535);
  if (v < -65536) return corrected_t(-65536);
  return corrected_t(v);
}

// y after iteration i keeps Traits::y_bits(i) bits: shift them to the top and back (arithmetic).
xy_t wrap_y(xy_t y, int i) {
  const int drop = Traits::kCordicBits - Traits::y_bits(i);
  return (y << drop) >> drop;
}

template <int W>
void widen(int_t<W>& lo, int_t<W>& hi, const int_t<W>& v) {
  if (v < lo) lo = v;
  if (v > hi) hi = v;
}

}  // namespace
}  // namespace nf::hls::encoder

void encoder_interp(bool s_valid, nf::hls::encoder::sample_t s_sin, nf::hls::encoder::sample_t s_cos, bool s_index,
                    const nf::hls::encoder::Config& cfg, bool clear, bool stat_clear, nf::hls::encoder::Output& m,
                    nf::hls::encoder::Stats& stats) {
// The vendor tool's pragma syntax (no spaces around =): not clang-format's.
// clang-format off
#pragma HLS INTERFACE mode=ap_ctrl_none port=return
#pragma HLS INTERFACE mode=ap_none port=s_valid
#pragma HLS INTERFACE mode=ap_none port=s_sin
#pragma HLS INTERFACE mode=ap_none port=s_cos
#pragma HLS INTERFACE mode=ap_none port=s_index
#pragma HLS INTERFACE mode=ap_stable port=cfg
#pragma HLS INTERFACE mode=ap_none port=clear
#pragma HLS INTERFACE mode=ap_none port=stat_clear
#pragma HLS INTERFACE mode=ap_none port=m
#pragma HLS INTERFACE mode=ap_none port=stats
#pragma HLS DISAGGREGATE variable=cfg
#pragma HLS DISAGGREGATE variable=m
#pragma HLS DISAGGREGATE variable=stats
#pragma HLS PIPELINE II=1
  // clang-format on
  using namespace nf::hls::encoder;
  using nf::hls::int_t;
  using nf::hls::uint_t;

  // State across samples (registers after reset).
  static position_t position = 0;
  static position_t index_position = 0;
  static phase_t prev_phase = 0;
  static phase_t last_phase = 0;
  static magnitude_t last_magnitude = 0;
  static bool has_prev = false;
  static bool prev_index = false;
  static bool index_seen = false;
  static bool fault_amplitude = false;
  static bool fault_overspeed = false;
  static corrected_t sin_min = 65535, sin_max = -65536, cos_min = 65535, cos_max = -65536;
  static sum_t sum_min = 131071, sum_max = -131072, diff_min = 131071, diff_max = -131072;

  // ---- correction ----
  const int_t<17> sin_d = s_sin - cfg.sin_offset;
  const int_t<17> cos_d = s_cos - cfg.cos_offset;
  const int_t<33> sin_p = sin_d * cfg.sin_gain;
  const int_t<33> cos_p = cos_d * cfg.cos_gain;
  const corrected_t sin_g = sat17(int_t<34>(sin_p + (1 << (Traits::kGainFracBits - 1))) >> Traits::kGainFracBits);
  const corrected_t cos_g = sat17(int_t<34>(cos_p + (1 << (Traits::kGainFracBits - 1))) >> Traits::kGainFracBits);
  const int_t<33> quad_p = cfg.quad * sin_g;
  const int_t<34> quad_r = int_t<34>(quad_p + (1 << (Traits::kQuadFracBits - 1))) >> Traits::kQuadFracBits;
  const corrected_t sin_c = sin_g;
  const corrected_t cos_c = sat17(int_t<35>(cos_g - quad_r));

  // ---- statistics ----
  if (stat_clear) {
    sin_min = 65535, sin_max = -65536, cos_min = 65535, cos_max = -65536;
    sum_min = 131071, sum_max = -131072, diff_min = 131071, diff_max = -131072;
  }
  if (s_valid) {
    widen(sin_min, sin_max, sin_g);
    widen(cos_min, cos_max, cos_g);
    widen(sum_min, sum_max, sum_t(sin_g + cos_g));
    widen(diff_min, diff_max, sum_t(sin_g - cos_g));
  }

  // ---- CORDIC vectoring ----
  xy_t x = xy_t(cos_c) << Traits::kGuardBits;
  xy_t y = xy_t(sin_c) << Traits::kGuardBits;
  angle_t z = 0;
  if (cos_c < 0) {  // left half-plane: one's complement negation, half a period
    x = ~x;
    y = ~y;
    z = angle_t(1) << (Traits::kAngleBits - 1);
  }
cordic:
  for (int i = 0; i < Traits::kIterations; ++i) {
// clang-format off
#pragma HLS UNROLL
    // clang-format on
    const xy_t xs = x >> i;
    const xy_t ys = y >> i;
    const angle_t a = Traits::kAtan[static_cast<unsigned>(i)];
    if (y >= 0) {
      x += ys;
      y -= xs;
      z += a;
    } else {
      x -= ys;
      y += xs;
      z -= a;
    }
    y = wrap_y(y, i);
  }
  angle_t z_r = z;
  z_r += 1 << (Traits::kAngleFracBits - 1);
  const phase_t phase = phase_t(z_r >> Traits::kAngleFracBits);
  const int_t<42> mag_p = x * uint_t<17>(Traits::kInvGain);
  constexpr int kMagShift = Traits::kInvGainFracBits + Traits::kGuardBits;
  const int_t<42> mag_r = int_t<43>(mag_p + (1 << (kMagShift - 1))) >> kMagShift;
  const magnitude_t mag = mag_r > 65535 ? magnitude_t(65535) : (mag_r < 0 ? magnitude_t(0) : magnitude_t(mag_r));

  // ---- period counting, index, faults ----
  bool amplitude_event = false, overspeed_event = false, index_event = false;
  if (s_valid) {
    if (!has_prev) {
      position = phase;
    } else {
      const int_t<16> step = phase - prev_phase;  // wraps to the signed 16-bit step
      overspeed_event = step > Traits::kMaxStep || step < -Traits::kMaxStep;
      position += step;
    }
    has_prev = true;
    prev_phase = phase;
    amplitude_event = mag < cfg.amp_min || mag > cfg.amp_max;
    index_event = s_index && !prev_index;
    prev_index = s_index;
    if (index_event) index_position = position;
    last_phase = phase;
    last_magnitude = mag;
  }
  index_seen = (index_seen && !clear) || index_event;
  fault_amplitude = (fault_amplitude && !clear) || amplitude_event;
  fault_overspeed = (fault_overspeed && !clear) || overspeed_event;

  m.valid = s_valid;
  m.phase = last_phase;
  m.position = position;
  m.magnitude = last_magnitude;
  m.index_position = index_position;
  m.index_seen = index_seen;
  m.fault_amplitude = fault_amplitude;
  m.fault_overspeed = fault_overspeed;
  stats = Stats{sin_min, sin_max, cos_min, cos_max, sum_min, sum_max, diff_min, diff_max};
}
