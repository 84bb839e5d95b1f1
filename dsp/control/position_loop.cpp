#include "dsp/control/position_loop.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace nf::dsp {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
double sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }
}  // namespace

const char* to_string(MotorFault f) {
  switch (f) {
    case MotorFault::kNone: return "none";
    case MotorFault::kStall: return "stall";
    case MotorFault::kTimeout: return "timeout";
    case MotorFault::kEncoder: return "encoder";
    case MotorFault::kOverCurrent: return "over-current";
    case MotorFault::kWatchdog: return "watchdog";
  }
  return "?";
}

const char* to_string(LoopState s) {
  switch (s) {
    case LoopState::kReleased: return "released";
    case LoopState::kMoving: return "moving";
    case LoopState::kSettling: return "settling";
    case LoopState::kHolding: return "holding";
    case LoopState::kFault: return "fault";
  }
  return "?";
}

PositionLoop::PositionLoop(const PositionLoopSpec& spec, const EncoderAngle& encoder)
    : spec_(spec), encoder_(encoder), dt_(1.0 / spec.rate_hz) {
  assert(spec.rate_hz > 0 && spec.inertia_kgm2 > 0 && spec.torque_constant_nm_per_a > 0 && spec.supply_v > 0);
  assert(spec.pwm_top > 0 && spec.duty_limit > 0 && spec.duty_limit <= 1);
  const double w = kTwoPi * spec.bandwidth_hz;
  kp_ = spec.inertia_kgm2 * w * w;
  kd_ = 2.0 * spec.damping * spec.inertia_kgm2 * w;
  ki_ = kp_ * kTwoPi * spec.integral_hz;
  rate_alpha_ = 1.0 - std::exp(-kTwoPi * spec.rate_filter_hz * dt_);
}

bool PositionLoop::turn_to(double dial_rad) { return turn_to(dial_rad, spec_.limits); }

bool PositionLoop::turn_to(double dial_rad, const MotionLimits& limits) {
  if (st_.state == LoopState::kFault) return false;
  assert(limits.max_rate_radps > 0 && limits.accel_radps2 > 0);
  pending_ = Pending{Cmd::kTurnTo, dial_rad, limits};
  return true;
}

bool PositionLoop::turn_by(double delta_rad) {
  if (st_.state == LoopState::kFault) return false;
  pending_ = Pending{Cmd::kTurnBy, delta_rad, spec_.limits};
  return true;
}

bool PositionLoop::hold() {
  if (st_.state == LoopState::kFault) return false;
  pending_ = Pending{Cmd::kHold, 0.0, spec_.limits};
  return true;
}

bool PositionLoop::release() {
  if (st_.state == LoopState::kFault) return false;
  pending_ = Pending{Cmd::kRelease, 0.0, spec_.limits};
  return true;
}

void PositionLoop::clear_fault() {
  if (st_.state != LoopState::kFault) return;
  st_.fault = MotorFault::kNone;
  enter(LoopState::kReleased);
  clear_pending_ = true;
}

bool PositionLoop::set_encoder(const EncoderAngle& encoder) {
  // Settling, the profile has ended at its target: the target, the angle and the reference move
  // together, the error stays (the firmware leaves the loop settling when it disengages at DONE).
  if (st_.state == LoopState::kMoving) return false;
  // The old frame's zero, in the new frame: the shift of every angle.
  const double shift = encoder.dial_unwrapped_rad(encoder_.reference());
  encoder_ = encoder;
  st_.angle_rad += shift;
  prev_angle_ += shift;
  st_.target_rad += shift;
  st_.reference_rad += shift;
  profile_ = MotionProfile(st_.target_rad, 0.0, st_.target_rad, spec_.limits);
  profile_t_ = 0;
  if (pending_ && pending_->cmd == Cmd::kTurnTo) pending_->angle += shift;
  return true;
}

void PositionLoop::enter(LoopState s) {
  if (s != LoopState::kMoving && s != LoopState::kSettling) stall_t_ = 0;
  st_.state = s;
  state_t_ = 0;
  in_band_t_ = 0;
}

void PositionLoop::fail(MotorFault f) {
  st_.fault = f;
  st_.integral_nm = 0;
  pending_.reset();
  enter(LoopState::kFault);
}

void PositionLoop::start_turn(double target, const MotionLimits& limits) {
  const bool moving = st_.state == LoopState::kMoving;
  const MotionState now = moving ? profile_.at(profile_t_) : MotionState{st_.angle_rad, 0.0, 0.0};
  if (!moving) st_.integral_nm = 0;
  profile_ = MotionProfile(now.position_rad, now.rate_radps, target, limits);
  profile_t_ = 0;
  command_t_ = 0;
  st_.target_rad = target;
  st_.hold_corrections = 0;
  st_.hold_active = false;
  enter(LoopState::kMoving);
}

double PositionLoop::control(const MotionState& ref, bool& saturated) {
  const PositionLoopSpec& s = spec_;
  const double e = ref.position_rad - st_.angle_rad;
  const double edot = ref.rate_radps - st_.rate_radps;
  st_.reference_rad = ref.position_rad;
  st_.error_rad = e;
  const double ff = s.inertia_kgm2 * ref.accel_radps2 + s.viscous_nm_per_radps * ref.rate_radps +
                    s.friction_feedforward * s.coulomb_nm * sign(ref.rate_radps);
  const double torque = ff + kp_ * e + kd_ * edot + st_.integral_nm;
  const double volts = s.resistance_ohm / s.torque_constant_nm_per_a * torque + s.back_emf_v_per_radps * ref.rate_radps;
  double duty = volts / s.supply_v * s.pwm_top;
  if (duty != 0.0) duty += sign(duty) * 0.5 * s.deadtime_clocks;
  const double limit = s.duty_limit * s.pwm_top;
  saturated = std::abs(duty) >= limit;
  duty = std::clamp(duty, -limit, limit);
  // Anti-windup: no integration that would push a saturated output further; a clamp besides.
  if (!(saturated && sign(e) == sign(duty))) {
    st_.integral_nm = std::clamp(st_.integral_nm + ki_ * e * dt_, -s.integral_limit_nm, s.integral_limit_nm);
  }
  return duty;
}

LoopOutput PositionLoop::update(const LoopInput& in) {
  LoopOutput out;
  ++st_.updates;

  // Measurement.
  const double angle = encoder_.dial_unwrapped_rad(in.encoder_position);
  if (!have_angle_) {
    have_angle_ = true;
    prev_angle_ = angle;
    st_.rate_radps = 0;
  } else {
    st_.rate_radps += rate_alpha_ * ((angle - prev_angle_) / dt_ - st_.rate_radps);
  }
  prev_angle_ = angle;
  st_.angle_rad = angle;

  // A fault clear goes out with this update; the flags read now are from before it.
  if (clear_pending_) {
    out.fault_clear = true;
    out.encoder_clear = true;
    clear_pending_ = false;
  } else if (st_.state != LoopState::kFault) {
    if (in.pwm_fault)
      fail(MotorFault::kOverCurrent);
    else if (in.encoder_fault)
      fail(MotorFault::kEncoder);
    else if (in.pwm_watchdog)
      fail(MotorFault::kWatchdog);
  }

  // Commands.
  if (pending_ && st_.state != LoopState::kFault) {
    const Pending p = *pending_;
    pending_.reset();
    const bool has_target =
        st_.state == LoopState::kMoving || st_.state == LoopState::kSettling || st_.state == LoopState::kHolding;
    switch (p.cmd) {
      case Cmd::kTurnTo: start_turn(p.angle, p.limits); break;
      case Cmd::kTurnBy: start_turn((has_target ? st_.target_rad : angle) + p.angle, p.limits); break;
      case Cmd::kHold:
        st_.target_rad = angle;
        st_.hold_corrections = 0;
        st_.hold_active = false;
        st_.integral_nm = 0;
        profile_ = MotionProfile(angle, 0.0, angle, spec_.limits);
        profile_t_ = 0;
        command_t_ = 0;
        enter(LoopState::kSettling);
        break;
      case Cmd::kRelease: enter(LoopState::kReleased); break;
    }
  }

  // The state machine.
  state_t_ += dt_;
  command_t_ += dt_;
  double duty = 0;
  bool drive = false, saturated = false;
  const MotionState at_target{st_.target_rad, 0.0, 0.0};
  switch (st_.state) {
    case LoopState::kReleased:
    case LoopState::kFault: st_.error_rad = 0; break;
    case LoopState::kMoving:
      profile_t_ += dt_;
      duty = control(profile_.at(profile_t_), saturated);
      drive = true;
      if (profile_t_ >= profile_.duration_s()) enter(LoopState::kSettling);
      break;
    case LoopState::kSettling: {
      duty = control(at_target, saturated);
      drive = true;
      const bool in_band = std::abs(st_.error_rad) <= spec_.settle_band_rad;
      in_band_t_ = in_band ? in_band_t_ + dt_ : 0.0;
      if (in_band_t_ >= spec_.settle_hold_s - 0.5 * dt_) {
        st_.turn_s = command_t_;
        enter(LoopState::kHolding);
        st_.hold_active = spec_.hold_mode == HoldMode::kActive || st_.hold_corrections >= spec_.passive_hold_retries;
        if (!st_.hold_active) {
          drive = false;  // off from this very update
          duty = 0;
        }
      } else if (state_t_ > spec_.settle_timeout_s) {
        fail(MotorFault::kTimeout);
        drive = false;
      }
      break;
    }
    case LoopState::kHolding:
      if (st_.hold_active) {
        duty = control(at_target, saturated);
        drive = true;
      } else {
        st_.error_rad = st_.target_rad - angle;
        st_.reference_rad = st_.target_rad;
        if (std::abs(st_.error_rad) > spec_.hold_band_rad) {
          ++st_.hold_corrections;
          st_.integral_nm = 0;
          enter(LoopState::kSettling);
          duty = control(at_target, saturated);  // driving again from this update
          drive = true;
        }
      }
      break;
  }

  // Stall: saturated and not moving, for stall_time_s.
  if (drive && (st_.state == LoopState::kMoving || st_.state == LoopState::kSettling)) {
    const bool stuck = std::abs(duty) >= spec_.stall_duty * spec_.duty_limit * spec_.pwm_top &&
                       std::abs(st_.rate_radps) < spec_.stall_rate_radps;
    stall_t_ = stuck ? stall_t_ + dt_ : 0.0;
    if (stall_t_ >= spec_.stall_time_s - 0.5 * dt_) {
      fail(MotorFault::kStall);
      drive = false;
    }
  }

  if (!drive) duty = 0;
  st_.duty = duty;
  out.duty = static_cast<std::int16_t>(std::lround(duty));
  out.enable = drive;
  return out;
}

}  // namespace nf::dsp
