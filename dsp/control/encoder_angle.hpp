#pragma once
// Dial angle from the FPGA encoder interpolator's position count (nf_encoder_interp m_position_o:
// signed 32 bits, 2^16 counts per signal period, lines_per_rev periods per revolution).
//
//   eta = zero_rad + direction * 2 pi * (position - reference) / (lines_per_rev * 2^16)
//
// reference is the count at which the dial is at zero_rad: the latched index position
// (m_index_position_o) once the reference mark has been seen, else the count at power-up.
// direction is +1 when the count rises as the dial turns counter-clockwise seen from above (the
// positive dial angle of DESIGN.md), -1 for an encoder mounted the other way.
// The difference position - reference is taken modulo 2^32, as the FPGA's counter wraps: the
// angle is right while the dial is within 2^31 counts (16 revolutions at 2048 lines) of the
// reference.

#include <cstdint>

namespace nf::dsp {

struct EncoderAngleSpec {
  int lines_per_rev = 2048;
  int direction = +1;   // +1 or -1
  double zero_rad = 0;  // dial angle at the reference count
};

class EncoderAngle {
 public:
  static constexpr std::int64_t kCountsPerPeriod = 65536;

  explicit EncoderAngle(const EncoderAngleSpec& spec = {});

  // The reference count (the latched index position, typically).
  void set_reference(std::int32_t position) { reference_ = position; }
  std::int32_t reference() const { return reference_; }

  std::int64_t counts_per_rev() const { return counts_per_rev_; }

  // Dial angle in [0, 2 pi).
  double dial_rad(std::int32_t position) const;
  // Dial angle relative to zero_rad, not wrapped: turns are counted (within +-16 revolutions).
  double dial_unwrapped_rad(std::int32_t position) const;
  // The same from whole signal periods and the 16-bit phase (position = periods * 2^16 + phase).
  double dial_rad(std::int64_t periods, std::uint16_t phase) const;

  // The count at which the dial is at `dial_rad` (the nearest one within half a revolution of the
  // reference): the inverse of dial_rad(), for position set points.
  std::int32_t position_of(double dial_rad) const;

  // One count as an angle (rad).
  double count_rad() const;

 private:
  EncoderAngleSpec spec_;
  std::int64_t counts_per_rev_;
  std::int32_t reference_ = 0;
};

}  // namespace nf::dsp
