#pragma once
// The reference trajectory of a turn: a trapezoidal velocity profile (accelerate at accel_radps2,
// cruise at max_rate_radps, decelerate to rest at the target; a triangle when the turn is too
// short to reach the rate). It may start moving (a new command during a turn): a start velocity
// toward the target is carried into the acceleration phase (or brought down to the rate limit); a
// start velocity away from the target, or one too fast to stop before it, is first braked to rest
// at accel_radps2 and the rest is a turn from there. At most four constant-acceleration pieces;
// position and rate are continuous, the acceleration is piecewise constant.

#include <array>

namespace nf::dsp {

struct MotionLimits {
  double max_rate_radps = 0;
  double accel_radps2 = 0;
};

struct MotionState {
  double position_rad = 0;
  double rate_radps = 0;
  double accel_radps2 = 0;
};

class MotionProfile {
 public:
  // At rest at 0 for ever.
  MotionProfile() = default;
  // From (start_rad, start_rate_radps) to target_rad, at rest there. Limits must be > 0.
  MotionProfile(double start_rad, double start_rate_radps, double target_rad, const MotionLimits& limits);

  // The reference `t_s` after the start (the start state before 0, the target at rest from
  // duration_s() on).
  MotionState at(double t_s) const;
  double duration_s() const { return duration_; }
  double target_rad() const { return target_; }
  // The largest |rate| of the profile.
  double peak_rate_radps() const { return peak_rate_; }

 private:
  struct Piece {
    double t0 = 0, p0 = 0, v0 = 0, a = 0;  // from t0 on: p0 + v0 (t - t0) + a (t - t0)^2 / 2
  };
  void add(double duration, double a);
  void rest_to_rest(double distance_signed, const MotionLimits& limits);

  std::array<Piece, 4> pieces_{};
  int count_ = 0;
  double start_ = 0, start_rate_ = 0;
  double duration_ = 0, target_ = 0, peak_rate_ = 0;
  // The running end of the pieces while they are added.
  double end_p_ = 0, end_v_ = 0;
};

}  // namespace nf::dsp
