#pragma once
// The base's tilt over time: the nominal pitch and roll plus small disturbances,
//   pitch(t) = pitch0 + A sin(2 pi f t + phi_p) + j_p(t),  roll(t) = roll0 + A sin(2 pi f t + phi_r) + j_r(t),
// a sway of amplitude A and frequency f with phases drawn from the seed, and a first-order
// Gauss-Markov jitter j (1-sigma jitter_rad, correlation time jitter_tau_s) advanced by its exact
// AR(1) step at every sample boundary and straight between them. The heading is not disturbed:
// it is the answer, and the truth stays the nominal heading.
//
// The jitter is not differentiable (a first-order process); its rate over a sample interval is
// its change over the interval divided by dt, so its rate noise grows as sqrt(rate_hz). Use the
// sway for a smooth disturbance.

#include <cstdint>

#include "sim/instrument.hpp"
#include "sim/random.hpp"

namespace nf::sim {

class BaseMotion {
 public:
  BaseMotion(const BaseSpec& spec, double rate_hz, std::uint64_t seed);

  bool is_static() const { return static_; }

  struct Interval {
    double pitch_mid, roll_mid;    // tilt at the middle of the sample interval
    double pitch_rate, roll_rate;  // mean rates over the interval (change / dt)
  };
  // The current sample interval [t_n, t_n+1).
  Interval interval() const;
  // Tilt at time `t_s` in [t_n-1, t_n] (an instrument reads its sensors at t_n).
  double pitch_at(double t_s) const { return spec_.pitch_rad + sway(t_s, phase_pitch_) + jitter_at(t_s, 0); }
  double roll_at(double t_s) const { return spec_.roll_rad + sway(t_s, phase_roll_) + jitter_at(t_s, 1); }
  // Move to the next sample interval.
  void advance();

 private:
  double sway(double t, double phase) const;
  double jitter_at(double t, int k) const;

  BaseSpec spec_;
  double rate_hz_, dt_;
  bool static_;
  NormalStream normal_;
  double phase_pitch_ = 0.0, phase_roll_ = 0.0;
  double phi_ = 0.0, innovation_ = 0.0;
  std::uint64_t n_ = 0;                                      // current interval [t_n, t_n+1)
  double jm_[2] = {0, 0}, j0_[2] = {0, 0}, j1_[2] = {0, 0};  // jitter at t_n-1, t_n, t_n+1
};

}  // namespace nf::sim
