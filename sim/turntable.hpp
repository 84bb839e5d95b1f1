#pragma once
// The turntable's motion in one turn: a trapezoidal velocity profile (accelerate at accel_radps2,
// cruise at max_rate_radps, decelerate; a triangle when the turn is too short to reach the rate)
// that stops an overshoot A = settle_amplitude_rad past the target, then the ring-down of a
// damped oscillator released from rest there:
//     eta(t) = target + s A exp(-t/tau) (cos(w t) + sin(w t) / (w tau)),  w = 2 pi f,
// s the direction of the turn (position and rate are continuous at the stop; with f = 0 the
// bracket is 1 + t/tau). The ring-down is followed until its envelope is below kSettledRad;
// after that the dial is exactly at the target.

#include "sim/instrument.hpp"

namespace nf::sim {

inline constexpr double kSettledRad = 1e-9;  // 0.0002 arcsec

class TurnProfile {
 public:
  // A turn from `start_rad` to `target_rad` (no wrap); equal angles: no motion at all.
  TurnProfile(double start_rad, double target_rad, const TurntableSpec& spec);

  bool moves() const { return distance_ > 0.0; }
  double move_s() const { return move_s_; }      // the trapezoid, to the overshoot
  double settle_s() const { return settle_s_; }  // the ring-down after the stop
  double total_s() const { return move_s_ + settle_s_; }
  double peak_rate_radps() const { return peak_rate_; }
  double start_rad() const { return start_; }
  double target_rad() const { return target_; }

  // Dial angle `t_s` after the start: start_rad for t <= 0, target_rad from total_s() on.
  double angle(double t_s) const;

 private:
  double start_, target_, sign_, overshoot_, distance_;
  double accel_, peak_rate_, accel_s_, cruise_s_, move_s_, settle_s_;
  double tau_, omega_;
};

}  // namespace nf::sim
