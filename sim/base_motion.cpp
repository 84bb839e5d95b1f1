#include "sim/base_motion.hpp"

#include <cassert>
#include <cmath>

#include "dsp/math/units.hpp"

namespace nf::sim {

BaseMotion::BaseMotion(const BaseSpec& spec, double rate_hz, std::uint64_t seed)
    : spec_(spec), rate_hz_(rate_hz), dt_(1.0 / rate_hz), normal_(seed) {
  assert(rate_hz > 0.0 && spec.sway_amplitude_rad >= 0.0 && spec.sway_frequency_hz >= 0.0 && spec.jitter_rad >= 0.0);
  if (!(spec_.sway_amplitude_rad > 0.0 && spec_.sway_frequency_hz > 0.0)) spec_.sway_amplitude_rad = 0.0;
  static_ = spec_.sway_amplitude_rad == 0.0 && !(spec_.jitter_rad > 0.0);
  if (spec_.sway_amplitude_rad > 0.0) {
    // Uniform phases: the angle of a pair of independent normals.
    phase_pitch_ = std::atan2(normal_(), normal_());
    phase_roll_ = std::atan2(normal_(), normal_());
  }
  if (spec_.jitter_rad > 0.0) {
    assert(spec_.jitter_tau_s > 0.0);
    phi_ = std::exp(-dt_ / spec_.jitter_tau_s);
    innovation_ = spec_.jitter_rad * std::sqrt(-std::expm1(-2.0 * dt_ / spec_.jitter_tau_s));
    for (int k = 0; k < 2; ++k) {
      j0_[k] = jm_[k] = spec_.jitter_rad * normal_();  // stationary start
      j1_[k] = phi_ * j0_[k] + innovation_ * normal_();
    }
  }
}

double BaseMotion::sway(double t, double phase) const {
  if (spec_.sway_amplitude_rad == 0.0) return 0.0;
  return spec_.sway_amplitude_rad * std::sin(dsp::kTwoPi * spec_.sway_frequency_hz * t + phase);
}

double BaseMotion::jitter_at(double t, int k) const {
  if (!(spec_.jitter_rad > 0.0)) return 0.0;
  const double frac = t * rate_hz_ - static_cast<double>(n_) + 1.0;  // 0 at t_n-1, 1 at t_n
  return jm_[k] + (j0_[k] - jm_[k]) * frac;
}

BaseMotion::Interval BaseMotion::interval() const {
  const double t0 = static_cast<double>(n_) / rate_hz_;
  const double t1 = static_cast<double>(n_ + 1) / rate_hz_;
  const double tm = 0.5 * (t0 + t1);
  Interval iv;
  iv.pitch_mid = spec_.pitch_rad + sway(tm, phase_pitch_) + 0.5 * (j0_[0] + j1_[0]);
  iv.roll_mid = spec_.roll_rad + sway(tm, phase_roll_) + 0.5 * (j0_[1] + j1_[1]);
  iv.pitch_rate = (sway(t1, phase_pitch_) - sway(t0, phase_pitch_) + j1_[0] - j0_[0]) * rate_hz_;
  iv.roll_rate = (sway(t1, phase_roll_) - sway(t0, phase_roll_) + j1_[1] - j0_[1]) * rate_hz_;
  return iv;
}

void BaseMotion::advance() {
  ++n_;
  if (!(spec_.jitter_rad > 0.0)) return;
  for (int k = 0; k < 2; ++k) {
    jm_[k] = j0_[k];
    j0_[k] = j1_[k];
    j1_[k] = phi_ * j0_[k] + innovation_ * normal_();
  }
}

}  // namespace nf::sim
