#include "refmodel/encoder/encoder_interp.hpp"

namespace nf::ref::encoder {

using T = Traits;

std::int64_t saturate(std::int64_t v, int bits) {
  const std::int64_t hi = (std::int64_t{1} << (bits - 1)) - 1;
  const std::int64_t lo = -(std::int64_t{1} << (bits - 1));
  return v > hi ? hi : (v < lo ? lo : v);
}

std::int64_t wrap(std::int64_t v, int bits) {
  const std::uint64_t m = (std::uint64_t{1} << bits) - 1;
  const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
  return static_cast<std::int64_t>(((static_cast<std::uint64_t>(v) & m) ^ sign) - sign);
}

std::int64_t round_shift(std::int64_t v, int n) {
  // >> of a negative value is arithmetic in GCC and Clang (and guaranteed from C++20).
  return (v + (std::int64_t{1} << (n - 1))) >> n;
}

// ---- 1. Correction --------------------------------------------------------------------------

Corrected correct(const Sample& s, const Config& cfg) {
  Corrected c;
  // Offset: 16 - 16 bits -> 17 bits, exact. Gain: 17 x 16 bits -> 33 bits, exact; back to input
  // units by a rounded shift of 14 (Q2.14), saturated to 17 bits.
  const std::int64_t sin_d = std::int64_t{s.sin} - cfg.sin_offset;
  const std::int64_t cos_d = std::int64_t{s.cos} - cfg.cos_offset;
  c.sin_g = static_cast<std::int32_t>(saturate(round_shift(sin_d * cfg.sin_gain, T::kGainFracBits), T::kCorrectedBits));
  c.cos_g = static_cast<std::int32_t>(saturate(round_shift(cos_d * cfg.cos_gain, T::kGainFracBits), T::kCorrectedBits));
  // Quadrature: cos'' = cos' - quad * sin' (Q1.15 x 17 bits -> 33 bits, rounded shift of 15),
  // saturated to 17 bits. sin is the reference channel and passes unchanged.
  const std::int64_t quad_term = round_shift(std::int64_t{cfg.quad} * c.sin_g, T::kQuadFracBits);
  c.sin = c.sin_g;
  c.cos = static_cast<std::int32_t>(saturate(c.cos_g - quad_term, T::kCorrectedBits));
  return c;
}

// ---- 2. CORDIC ------------------------------------------------------------------------------

Polar cordic_vector(std::int32_t sin, std::int32_t cos) {
  // x, y: the vector with kGuardBits fraction bits (22 bits used of kCordicBits = 24; the CORDIC
  // gain K < 1.65 and the sqrt(2) of a corner leave x below 2^23).
  std::int32_t x = cos * (1 << T::kGuardBits);
  std::int32_t y = sin * (1 << T::kGuardBits);
  // z: the angle rotated so far, 2^20 per period, taken modulo 2^20 at the end.
  std::int32_t z = 0;
  // Left half-plane: rotate by half a period so that x >= 0. The negation is the one's complement
  // (-v - 1, one LSB of the guard bits: an inverter in hardware, no carry chain).
  if (cos < 0) {
    x = ~x;
    y = ~y;
    z = 1 << (T::kAngleBits - 1);
  }
  // Vectoring: rotate towards y = 0 by +-atan(2^-i); z collects the rotation. >> is arithmetic
  // (floor), as the RTL's >>>. y keeps Traits::y_bits(i) bits after iteration i, as the register
  // does (the bound makes the wrap a no-op; the accuracy tests would show it if it were not).
  for (int i = 0; i < T::kIterations; ++i) {
    const std::int32_t xs = x >> i;
    const std::int32_t ys = y >> i;
    if (y >= 0) {
      x += ys;
      y -= xs;
      z += T::kAtan[static_cast<std::size_t>(i)];
    } else {
      x -= ys;
      y += xs;
      z -= T::kAtan[static_cast<std::size_t>(i)];
    }
    y = static_cast<std::int32_t>(wrap(y, T::y_bits(i)));
  }
  Polar p;
  p.x = x;
  // Round the 20-bit angle to the 16-bit phase; the modulo is the wrap of the 16-bit port.
  p.phase = static_cast<std::uint16_t>(round_shift(z, T::kAngleFracBits) & 0xFFFF);
  return p;
}

std::uint16_t magnitude(std::int32_t x) {
  const std::int64_t m = round_shift(std::int64_t{x} * T::kInvGain, T::kInvGainFracBits + T::kGuardBits);
  return static_cast<std::uint16_t>(m > 0xFFFF ? 0xFFFF : (m < 0 ? 0 : m));
}

// ---- 3. Period counting, index, faults --------------------------------------------------------

const Output& Tracker::update(bool valid, std::uint16_t phase, std::uint16_t mag, bool index, std::uint16_t amp_min,
                              std::uint16_t amp_max, bool clear) {
  bool amplitude_event = false;
  bool overspeed_event = false;
  bool index_event = false;
  out_.valid = valid;
  if (valid) {
    if (!has_prev_) {
      out_.position = phase;  // position[0] = phase[0]
    } else {
      // The signed step from the last phase: the shorter way round, -32768..32767.
      const auto step = static_cast<std::int16_t>(static_cast<std::uint16_t>(phase - prev_phase_));
      overspeed_event = step > T::kMaxStep || step < -T::kMaxStep;
      // 32-bit wrap-around addition, as the hardware adder.
      out_.position = static_cast<std::int32_t>(static_cast<std::uint32_t>(out_.position) +
                                                static_cast<std::uint32_t>(std::int32_t{step}));
    }
    has_prev_ = true;
    prev_phase_ = phase;
    amplitude_event = mag < amp_min || mag > amp_max;
    index_event = index && !prev_index_;  // rising edge between consecutive samples
    prev_index_ = index;
    if (index_event) out_.index_position = out_.position;
    out_.phase = phase;
    out_.magnitude = mag;
  }
  out_.index_seen = (out_.index_seen && !clear) || index_event;
  out_.fault_amplitude = (out_.fault_amplitude && !clear) || amplitude_event;
  out_.fault_overspeed = (out_.fault_overspeed && !clear) || overspeed_event;
  return out_;
}

// ---- 4. Calibration statistics -----------------------------------------------------------------

Stats StatsTracker::empty() {
  const std::int32_t hi17 = (1 << (T::kCorrectedBits - 1)) - 1;
  const std::int32_t hi18 = (1 << (T::kSumBits - 1)) - 1;
  Stats s;
  s.sin = s.cos = Extremes{hi17, -hi17 - 1};
  s.sum = s.diff = Extremes{hi18, -hi18 - 1};
  return s;
}

namespace {
void widen(Extremes& e, std::int32_t v) {
  if (v < e.min) e.min = v;
  if (v > e.max) e.max = v;
}
}  // namespace

const Stats& StatsTracker::update(bool valid, std::int32_t sin_g, std::int32_t cos_g, bool clear) {
  if (clear) stats_ = empty();
  if (valid) {
    widen(stats_.sin, sin_g);
    widen(stats_.cos, cos_g);
    widen(stats_.sum, sin_g + cos_g);
    widen(stats_.diff, sin_g - cos_g);
  }
  return stats_;
}

// ---- Whole block ----------------------------------------------------------------------------

Result EncoderInterp::step(const Input& in) {
  Result r;
  if (in.valid) {
    const Corrected c = correct(in.sample, in.cfg);
    const Polar p = cordic_vector(c.sin, c.cos);
    r.stats = stats_.update(true, c.sin_g, c.cos_g, in.stat_clear);
    r.out = tracker_.update(true, p.phase, magnitude(p.x), in.sample.index, in.cfg.amp_min, in.cfg.amp_max, in.clear);
  } else {
    r.stats = stats_.update(false, 0, 0, in.stat_clear);
    r.out = tracker_.update(false, 0, 0, false, in.cfg.amp_min, in.cfg.amp_max, in.clear);
  }
  return r;
}

void EncoderInterpCycle::reset() {
  to_stats_.reset();
  to_output_.reset();
  busy_ = 0;
  tracker_ = Tracker();
  stats_ = StatsTracker();
}

Result EncoderInterpCycle::tick(const Input& in) {
  // The sample entering at this edge, computed with this edge's configuration, if the block is
  // not busy with the one before.
  const bool take = in.valid && busy_ == 0;
  busy_ = take ? Traits::kMinInterval - 1 : (busy_ > 0 ? busy_ - 1 : 0);
  InFlight f;
  if (take) {
    const Corrected c = correct(in.sample, in.cfg);
    const Polar p = cordic_vector(c.sin, c.cos);
    f = InFlight{true, in.sample.index, c.sin_g, c.cos_g, p.phase, magnitude(p.x)};
  }
  // push() returns the sample that entered N-1 edges ago: kStatsLatency - 1 = 9 for the
  // statistics registers, kLatency - 1 = 31 for the output registers.
  const InFlight s = to_stats_.push(f);
  const InFlight o = to_output_.push(f);
  Result r;
  r.stats = stats_.update(s.valid, s.sin_g, s.cos_g, in.stat_clear);
  r.out = tracker_.update(o.valid, o.phase, o.mag, o.index, in.cfg.amp_min, in.cfg.amp_max, in.clear);
  r.ready = busy_ == 0;
  r.dropped = in.valid && !take;
  return r;
}

}  // namespace nf::ref::encoder
