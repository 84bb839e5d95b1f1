#include "sim/turntable.hpp"

#include <cassert>
#include <cmath>

#include "dsp/math/units.hpp"

namespace nf::sim {

TurnProfile::TurnProfile(double start_rad, double target_rad, const TurntableSpec& spec)
    : start_(start_rad), target_(target_rad), sign_(target_rad >= start_rad ? 1.0 : -1.0) {
  assert(std::isfinite(start_rad) && std::isfinite(target_rad));
  assert(spec.max_rate_radps > 0.0 && spec.accel_radps2 > 0.0 && spec.settle_amplitude_rad >= 0.0);
  const double d = std::abs(target_rad - start_rad);
  overshoot_ = d > 0.0 ? spec.settle_amplitude_rad : 0.0;
  distance_ = d > 0.0 ? d + overshoot_ : 0.0;
  accel_ = spec.accel_radps2;
  const double v = spec.max_rate_radps;
  if (distance_ >= v * v / accel_) {
    accel_s_ = v / accel_;
    cruise_s_ = (distance_ - v * v / accel_) / v;
    peak_rate_ = v;
  } else {
    accel_s_ = std::sqrt(distance_ / accel_);
    cruise_s_ = 0.0;
    peak_rate_ = accel_ * accel_s_;
  }
  move_s_ = 2.0 * accel_s_ + cruise_s_;

  tau_ = spec.settle_tau_s;
  omega_ = dsp::kTwoPi * spec.settle_frequency_hz;
  settle_s_ = 0.0;
  if (overshoot_ > 0.0) {
    assert(tau_ > 0.0 && spec.settle_frequency_hz >= 0.0);
    // Envelope of cos + sin / (w tau) is sqrt(1 + 1/(w tau)^2); for f = 0, (1 + x) e^-x is
    // below 1.214 e^(-x/2).
    settle_s_ = omega_ > 0.0 ? tau_ * std::log(overshoot_ * std::hypot(1.0, 1.0 / (omega_ * tau_)) / kSettledRad)
                             : 2.0 * tau_ * std::log(1.214 * overshoot_ / kSettledRad);
    if (settle_s_ < 0.0) settle_s_ = 0.0;
  }
}

double TurnProfile::angle(double t) const {
  if (t <= 0.0 || distance_ == 0.0) return start_;
  if (t < move_s_) {
    double p;
    if (t < accel_s_) {
      p = 0.5 * accel_ * t * t;
    } else if (t < accel_s_ + cruise_s_) {
      p = 0.5 * accel_ * accel_s_ * accel_s_ + peak_rate_ * (t - accel_s_);
    } else {
      const double r = move_s_ - t;
      p = distance_ - 0.5 * accel_ * r * r;
    }
    return start_ + sign_ * p;
  }
  const double u = t - move_s_;
  if (u >= settle_s_) return target_;
  const double e = std::exp(-u / tau_);
  const double bracket = omega_ > 0.0 ? std::cos(omega_ * u) + std::sin(omega_ * u) / (omega_ * tau_) : 1.0 + u / tau_;
  return target_ + sign_ * overshoot_ * e * bracket;
}

}  // namespace nf::sim
