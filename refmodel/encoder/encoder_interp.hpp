#pragma once
// Bit-accurate reference model of the sin/cos encoder interpolator nf_encoder_interp
// (rtl/encoder/nf_encoder_interp.sv, contract in DESIGN.md "Block contracts"). This is the
// specification: the RTL under Verilator and the HLS kernel in C simulation must produce exactly
// what this code produces. It is written to be read by the firmware team; every arithmetic step is
// an integer operation on stated widths (encoder_traits.hpp), with no hidden rounding.
//
// What the block does to one sample (sin, cos) from the ADC:
//   1. correct():        offset and gain per channel, then first-order quadrature correction;
//   2. cordic_vector():  CORDIC vectoring: the phase atan2(sin, cos) as 2^16 per period, and x, the
//                        vector length times the CORDIC gain;
//      magnitude():      x with the CORDIC gain divided out, in input LSB units;
//   3. Tracker:          period counting by signed phase steps (absolute position), index latching,
//                        amplitude window and overspeed faults, sticky until clear;
//   4. StatsTracker:     per-channel extremes of the corrected signals (and of their sum and
//                        difference), which the DSP reads to calibrate offsets, gains and quadrature
//                        (dsp/control/encoder_calibration.hpp).
// Two ways to run it:
//   - EncoderInterp:      one call per sample, results at once (the HLS kernel's semantics);
//   - EncoderInterpCycle: one call per clock, ports as the RTL has them, with its pipeline latency
//                         and the clock edges at which each configuration input is used.

#include <cstdint>

#include "refmodel/common/delay_line.hpp"
#include "refmodel/encoder/encoder_traits.hpp"

namespace nf::ref::encoder {

// Configuration registers (cfg_*_i).
struct Config {
  std::int16_t sin_offset = 0;  // subtracted from the sin sample
  std::int16_t cos_offset = 0;
  std::uint16_t sin_gain = 16384;  // Q2.14, 16384 = 1.0
  std::uint16_t cos_gain = 16384;
  std::int16_t quad = 0;      // Q1.15: cos'' = cos' - quad * sin'
  std::uint16_t amp_min = 0;  // amplitude window on the magnitude (inclusive), input LSB
  std::uint16_t amp_max = 0xFFFF;
};

struct Sample {
  std::int16_t sin = 0;
  std::int16_t cos = 0;
  bool index = false;  // reference mark, sampled with sin and cos
};

// ---- 1. Correction --------------------------------------------------------------------------

struct Corrected {
  std::int32_t sin_g = 0;  // (sin - sin_offset) * sin_gain, 17 bits signed (the statistics see these)
  std::int32_t cos_g = 0;  // (cos - cos_offset) * cos_gain, 17 bits signed
  std::int32_t sin = 0;    // CORDIC input: sin_g
  std::int32_t cos = 0;    // CORDIC input: cos_g - quad * sin_g, saturated to 17 bits
};

Corrected correct(const Sample& s, const Config& cfg);

// ---- 2. CORDIC ------------------------------------------------------------------------------

struct Polar {
  std::uint16_t phase = 0;  // atan2(sin, cos) / (2 pi) * 2^16, rounded, modulo 2^16
  std::int32_t x = 0;       // after the last iteration: K * sqrt(sin^2 + cos^2) * 2^kGuardBits
};

// sin, cos: 17-bit signed (the corrected values).
Polar cordic_vector(std::int32_t sin, std::int32_t cos);

// x of cordic_vector() to input LSB units, saturated to 16 bits.
std::uint16_t magnitude(std::int32_t x);

// ---- 3. Period counting, index, faults --------------------------------------------------------

struct Output {
  bool valid = false;       // m_valid_o: this cycle carries a new sample
  std::uint16_t phase = 0;  // the other fields hold the last sample's values
  std::int32_t position = 0;
  std::uint16_t magnitude = 0;
  std::int32_t index_position = 0;  // position at the last rising edge of the index
  bool index_seen = false;          // an index edge since the last clear (sticky)
  bool fault_amplitude = false;     // magnitude outside [amp_min, amp_max] (sticky)
  bool fault_overspeed = false;     // |step| > kMaxStep (sticky)
};

class Tracker {
 public:
  // One clock of the output stage: `valid` says a sample (phase, magnitude, index) arrives.
  // `clear` clears the sticky flags; an event in the same clock sets them again (no fault is lost).
  const Output& update(bool valid, std::uint16_t phase, std::uint16_t mag, bool index, std::uint16_t amp_min,
                       std::uint16_t amp_max, bool clear);
  const Output& output() const { return out_; }

 private:
  Output out_;
  bool has_prev_ = false;  // a sample has been seen since reset (position[0] = phase[0])
  std::uint16_t prev_phase_ = 0;
  bool prev_index_ = false;
};

// ---- 4. Calibration statistics -----------------------------------------------------------------

struct Extremes {
  std::int32_t min = 0;
  std::int32_t max = 0;
};

// Extremes since the last stat_clear (or reset) of sin_g, cos_g (17 bits) and of sin_g + cos_g,
// sin_g - cos_g (18 bits). With no sample since the clear, min is the largest value of the width
// and max the smallest (an empty range).
struct Stats {
  Extremes sin, cos, sum, diff;
};

class StatsTracker {
 public:
  StatsTracker() { stats_ = empty(); }
  // One clock of the statistics stage: `valid` says (sin_g, cos_g) arrive; `clear` empties the
  // extremes first, so a sample in the clearing clock is the first of the new range.
  const Stats& update(bool valid, std::int32_t sin_g, std::int32_t cos_g, bool clear);
  const Stats& stats() const { return stats_; }
  static Stats empty();

 private:
  Stats stats_;
};

// ---- Whole block, one sample per call (HLS kernel semantics) --------------------------------

struct Input {
  bool valid = false;  // s_valid_i
  Sample sample;
  Config cfg;
  bool clear = false;       // clear_i: clears the sticky faults and index_seen
  bool stat_clear = false;  // stat_clear_i: empties the statistics
};

struct Result {
  Output out;
  Stats stats;
  // EncoderInterpCycle only (s_ready_o, s_drop_o after the edge): a sample in the next clock
  // would be taken; this clock's sample was dropped because the block was busy.
  bool ready = true;
  bool dropped = false;
};

class EncoderInterp {
 public:
  // One call: the sample (if valid) goes through every step, `clear` and `stat_clear` act on it.
  Result step(const Input& in);

 private:
  Tracker tracker_;
  StatsTracker stats_;
};

// ---- Whole block, one clock per call (RTL semantics) ----------------------------------------
//
// tick() is one rising clock edge with `in` at the inputs; it returns the registered outputs after
// the edge. The block takes a sample at edge t only if it took none at edges t - 15 .. t - 1
// (kMinInterval = 16: its CORDIC iterates 16 clocks per sample); a sample presented earlier is
// dropped (Result::dropped after that edge; Result::ready says whether the next edge would take
// one). A sample taken at edge t uses the offsets, gains and quadrature of edge t; the statistics
// take it at edge t + 9 (kStatsLatency = 10) with stat_clear of that edge; the outputs show it
// after edge t + 31 (kLatency = 32 cycles), where amp_min, amp_max and clear of edge t + 31 act
// on it.

class EncoderInterpCycle {
 public:
  EncoderInterpCycle() { reset(); }
  void reset();  // rst_ni low
  Result tick(const Input& in);

 private:
  struct InFlight {
    bool valid = false;
    bool index = false;
    std::int32_t sin_g = 0, cos_g = 0;
    std::uint16_t phase = 0;
    std::uint16_t mag = 0;
  };
  DelayLine<InFlight, Traits::kStatsLatency> to_stats_;
  DelayLine<InFlight, Traits::kLatency> to_output_;
  int busy_ = 0;  // edges until the next sample can be taken
  Tracker tracker_;
  StatsTracker stats_;
};

// ---- Helpers (also used by the tests) ----------------------------------------------------------

// v wrapped (two's complement) to `bits` bits, sign-extended back.
std::int64_t wrap(std::int64_t v, int bits);
// v saturated to a signed `bits`-bit range.
std::int64_t saturate(std::int64_t v, int bits);
// v / 2^n rounded half up (floor(v / 2^n + 1/2)), n >= 1: what an adder of 2^(n-1) and an
// arithmetic right shift by n do.
std::int64_t round_shift(std::int64_t v, int n);

}  // namespace nf::ref::encoder
