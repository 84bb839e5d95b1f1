#include "dsp/control/motion_profile.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace nf::dsp {

void MotionProfile::add(double duration, double a) {
  if (!(duration > 0.0)) return;
  assert(count_ < static_cast<int>(pieces_.size()));
  pieces_[static_cast<std::size_t>(count_++)] = Piece{duration_, end_p_, end_v_, a};
  end_p_ += end_v_ * duration + 0.5 * a * duration * duration;
  end_v_ += a * duration;
  duration_ += duration;
  peak_rate_ = std::max(peak_rate_, std::abs(end_v_));
}

// From rest at end_p_ over `d` (signed) to rest: accelerate, cruise, decelerate.
void MotionProfile::rest_to_rest(double d, const MotionLimits& lim) {
  const double s = d >= 0 ? 1.0 : -1.0;
  const double dist = std::abs(d);
  if (dist == 0.0) return;
  const double a = lim.accel_radps2, vmax = lim.max_rate_radps;
  const double vp = std::min(vmax, std::sqrt(a * dist));
  const double t_ramp = vp / a;
  const double cruise = (dist - vp * vp / a) / vp;
  add(t_ramp, s * a);
  add(cruise > 0 ? cruise : 0.0, 0.0);
  add(t_ramp, -s * a);
}

MotionProfile::MotionProfile(double start_rad, double start_rate_radps, double target_rad, const MotionLimits& lim)
    : start_(start_rad), start_rate_(start_rate_radps), target_(target_rad) {
  assert(lim.max_rate_radps > 0 && lim.accel_radps2 > 0);
  assert(std::isfinite(start_rad) && std::isfinite(start_rate_radps) && std::isfinite(target_rad));
  end_p_ = start_rad;
  end_v_ = start_rate_radps;
  peak_rate_ = std::abs(start_rate_radps);
  const double a = lim.accel_radps2, vmax = lim.max_rate_radps;
  const double d = target_rad - start_rad;
  const double s = d > 0 ? 1.0 : (d < 0 ? -1.0 : (start_rate_radps > 0 ? 1.0 : -1.0));
  const double u0 = s * start_rate_radps;  // speed toward the target
  const double dist = std::abs(d);
  if (u0 < 0.0 || u0 * u0 / (2 * a) > dist) {
    // Away from the target, or too fast to stop before it: brake to rest, then turn from there.
    add(std::abs(start_rate_radps) / a, start_rate_radps > 0 ? -a : a);
    rest_to_rest(target_rad - end_p_, lim);
  } else {
    // Toward it: from u0 to the peak vp (accelerating, or braking down to the rate limit), cruise,
    // decelerate. 2 vp^2 = 2 a dist + u0^2 for a triangle.
    const double vp = std::min(vmax, std::sqrt(a * dist + 0.5 * u0 * u0));
    const double x1 = (vp * vp - u0 * u0) / (2 * (vp >= u0 ? a : -a));
    const double x3 = vp * vp / (2 * a);
    add(std::abs(vp - u0) / a, vp >= u0 ? s * a : -s * a);
    if (vp > 0) add(std::max(0.0, (dist - x1 - x3) / vp), 0.0);
    add(vp / a, -s * a);
  }
  // The pieces end at the target at rest up to rounding; the reference is exactly the target after.
}

MotionState MotionProfile::at(double t) const {
  if (count_ == 0) return MotionState{target_, 0.0, 0.0};
  if (t <= 0.0) return MotionState{start_, start_rate_, 0.0};
  if (t >= duration_) return MotionState{target_, 0.0, 0.0};
  int i = count_ - 1;
  while (i > 0 && t < pieces_[static_cast<std::size_t>(i)].t0) --i;
  const Piece& p = pieces_[static_cast<std::size_t>(i)];
  const double u = t - p.t0;
  return MotionState{p.p0 + p.v0 * u + 0.5 * p.a * u * u, p.v0 + p.a * u, p.a};
}

}  // namespace nf::dsp
