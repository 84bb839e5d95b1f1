#include "dsp/control/encoder_angle.hpp"

#include <cassert>
#include <cmath>

namespace nf::dsp {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;

double wrap_2pi(double a) {
  const double r = std::fmod(a, kTwoPi);
  return r < 0 ? r + kTwoPi : r;
}
}  // namespace

EncoderAngle::EncoderAngle(const EncoderAngleSpec& spec)
    : spec_(spec), counts_per_rev_(static_cast<std::int64_t>(spec.lines_per_rev) * kCountsPerPeriod) {
  assert(spec.lines_per_rev > 0 && (spec.direction == 1 || spec.direction == -1));
}

double EncoderAngle::count_rad() const { return kTwoPi / static_cast<double>(counts_per_rev_); }

double EncoderAngle::dial_unwrapped_rad(std::int32_t position) const {
  // The counter's difference modulo 2^32, as a signed value.
  const auto diff =
      static_cast<std::int32_t>(static_cast<std::uint32_t>(position) - static_cast<std::uint32_t>(reference_));
  return spec_.direction * static_cast<double>(diff) * count_rad();
}

double EncoderAngle::dial_rad(std::int32_t position) const {
  // Reduce the count modulo one revolution first, so the angle keeps its full resolution.
  const auto diff =
      static_cast<std::int32_t>(static_cast<std::uint32_t>(position) - static_cast<std::uint32_t>(reference_));
  std::int64_t in_rev = (spec_.direction * static_cast<std::int64_t>(diff)) % counts_per_rev_;
  if (in_rev < 0) in_rev += counts_per_rev_;
  return wrap_2pi(spec_.zero_rad + static_cast<double>(in_rev) * count_rad());
}

double EncoderAngle::dial_rad(std::int64_t periods, std::uint16_t phase) const {
  const std::int64_t position = periods * kCountsPerPeriod + phase;
  return dial_rad(static_cast<std::int32_t>(static_cast<std::uint32_t>(position)));
}

std::int32_t EncoderAngle::position_of(double dial_rad) const {
  // Angle from zero_rad, into (-pi, pi], in counts.
  double rel = std::remainder(dial_rad - spec_.zero_rad, kTwoPi);
  const auto counts = static_cast<std::int64_t>(std::llround(rel / count_rad())) * spec_.direction;
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(reference_) + static_cast<std::uint32_t>(counts));
}

}  // namespace nf::dsp
