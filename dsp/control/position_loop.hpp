#pragma once
// The turntable's position loop: the firmware of the PWM period interrupt (nf_pwm period_start_o,
// 20 kHz). Each update() reads what the FPGA reports (the encoder interpolator's position count and
// fault flags, the PWM block's fault and watchdog flags) and returns what to write back (duty,
// enable, fault clear). No I/O: the caller (the interrupt handler on the DSP, or a simulation)
// moves the values to and from the FPGA registers (dsp/hal).
//
// Commands (from the workflow, at any time; taken at the next update()):
//   turn_to(angle)  turn to an absolute dial angle (no wrap: the turntable is cabled);
//   turn_to(angle, limits)  the same with other motion limits for this turn (the home's slow
//                   approach to the index mark);
//   turn_by(delta)  turn by delta from the current target (from the measured angle when released);
//   hold()          hold where the dial is now;
//   release()       gates off, no position control (faults are still watched).
// A command in a fault state is refused until clear_fault().
//
// Control law (torque units, then volts, then PWM counts), every interrupt:
//   reference r, r', r'' from the trapezoidal MotionProfile (motion_profile.hpp);
//   e = r - angle, angle from the encoder count; rate from the count's differences through a
//   first-order low-pass;
//   torque = J r'' + b r' + c Tc sign(r')                   feed-forward (nominal inertia, viscous
//                                                            and a fraction c of Coulomb friction)
//          + Kp e + Kd (r' - rate) + I,  I += Ki e dt       PID, Kp = J w^2, Kd = 2 zeta J w,
//                                                            Ki = Kp wi (w = 2 pi bandwidth_hz)
//   anti-windup: I is not integrated while the output is saturated in the direction of e, and is
//   clamped to +-integral_limit_nm;
//   volts = R / Kt torque + Ke r'                           (nominal motor constants)
//   duty  = volts / supply * top, plus sign(duty) D / 2     (dead-time compensation: a switching
//                                                            leg's high side is on 2|duty| - D
//                                                            clocks), limited to +-duty_limit top.
//
// Settling and holding: after the profile ends the loop is "settling"; it is settled when |e| has
// stayed within settle_band_rad for settle_hold_s (which bounds the rate too: the dial cannot
// cross more than the band in that time; a rate estimate from single counts is too noisy for an
// arcsecond band). Then it holds:
//   HoldMode::kPassive (default): the gates are switched off (enable low). No current flows, so the
//     FOG sees no motor field, no PWM current ripple or switching noise and no winding heat; the
//     dial is held by the bearing and slip-ring friction, which must exceed the cable torque over
//     the travel (docs/motor.md, the plant's figures). The encoder is still watched: should the
//     dial move beyond hold_band_rad the loop re-engages (settling again, counted in
//     hold_corrections) so a dwell can be recognised as disturbed. After passive_hold_retries
//     re-engagements in one hold (the friction does not hold this dial here), it holds actively
//     for the rest of that hold (LoopStatus::hold_active).
//   HoldMode::kActive: the PID stays on at the target (a turntable with too little friction).
//
// Faults (named, latched until clear_fault(); every one turns the gates off at once, enable low,
// duty 0):
//   kStall        the output saturated (|duty| >= stall_duty of the limit) with |rate| below
//                 stall_rate_radps for stall_time_s (a jammed dial, a motor open circuit);
//   kTimeout      not settled settle_timeout_s after the profile ended;
//   kEncoder      the encoder interpolator's amplitude or overspeed flag (a broken signal);
//   kOverCurrent  nf_pwm's fault_latched_o (the power stage's over-current comparator; the FPGA
//                 has already turned the gates off by itself within 4 clocks);
//   kWatchdog     nf_pwm's watchdog_o (this interrupt stopped refreshing the duty for too long).

#include <cstdint>
#include <optional>

#include "dsp/control/encoder_angle.hpp"
#include "dsp/control/motion_profile.hpp"

namespace nf::dsp {

enum class MotorFault : std::uint8_t { kNone = 0, kStall, kTimeout, kEncoder, kOverCurrent, kWatchdog };
const char* to_string(MotorFault f);

enum class LoopState : std::uint8_t { kReleased = 0, kMoving, kSettling, kHolding, kFault };
const char* to_string(LoopState s);

enum class HoldMode : std::uint8_t { kPassive = 0, kActive };

struct PositionLoopSpec {
  double rate_hz = 20000.0;  // update() calls per second: the PWM period rate

  // The firmware's model of the plant (nominal values; the real ones spread around them).
  double inertia_kgm2 = 2.5e-3;
  double torque_constant_nm_per_a = 0.1;
  double back_emf_v_per_radps = 0.1;
  double resistance_ohm = 4.0;
  double supply_v = 24.0;
  double coulomb_nm = 0.03;
  double viscous_nm_per_radps = 2e-3;
  double friction_feedforward = 0.7;  // c: the fraction of Coulomb friction fed forward in motion

  // PWM (the nf_pwm configuration the firmware programs).
  int pwm_top = 2500;
  int deadtime_clocks = 50;
  double duty_limit = 0.4;  // of top: 9.6 V of 24, a stall current the power stage carries

  // Motion.
  MotionLimits limits{2.0943951023931953, 6.283185307179586};  // 120 deg/s, 360 deg/s^2

  // Loop.
  double bandwidth_hz = 25.0;
  double damping = 0.8;
  double integral_hz = 5.0;
  double integral_limit_nm = 0.08;
  double rate_filter_hz = 500.0;

  // Settling and holding.
  double settle_band_rad = 1.2120342027738e-05;  // 2.5 arcsec
  double settle_hold_s = 0.05;
  HoldMode hold_mode = HoldMode::kPassive;
  double hold_band_rad = 1.9392547244381e-05;  // 4 arcsec
  std::uint32_t passive_hold_retries = 3;

  // Faults.
  double stall_duty = 0.95;                        // of duty_limit
  double stall_rate_radps = 0.017453292519943295;  // 1 deg/s
  double stall_time_s = 0.2;
  double settle_timeout_s = 1.0;
};

// What the interrupt reads from the FPGA.
struct LoopInput {
  std::int32_t encoder_position = 0;  // nf_encoder_interp m_position_o
  bool encoder_fault = false;         // fault_amplitude_o || fault_overspeed_o
  bool pwm_fault = false;             // nf_pwm fault_latched_o
  bool pwm_watchdog = false;          // nf_pwm watchdog_o
};

// What it writes back (every interrupt: the duty write also refreshes the watchdog).
struct LoopOutput {
  std::int16_t duty = 0;       // duty_i, with duty_valid_i
  bool enable = false;         // enable_i
  bool fault_clear = false;    // nf_pwm fault_clear_i (one interrupt long, after clear_fault())
  bool encoder_clear = false;  // nf_encoder_interp clear_i (likewise)
};

struct LoopStatus {
  LoopState state = LoopState::kReleased;
  MotorFault fault = MotorFault::kNone;
  double angle_rad = 0;   // measured dial angle (encoder frame, unwrapped)
  double rate_radps = 0;  // its filtered rate
  double target_rad = 0;
  double reference_rad = 0;  // the profile's position now
  double error_rad = 0;      // reference - angle
  double duty = 0;           // the last output, counts (before rounding), 0 when off
  double integral_nm = 0;
  double turn_s = 0;                   // command to settled, of the last settled turn
  std::uint32_t hold_corrections = 0;  // re-engagements during passive holds since the last turn
  bool hold_active = false;            // holding with the loop on (kActive, or passive retries used up)
  std::uint64_t updates = 0;
};

class PositionLoop {
 public:
  explicit PositionLoop(const PositionLoopSpec& spec = {}, const EncoderAngle& encoder = EncoderAngle{});

  // Commands: return false when refused (a fault is latched).
  bool turn_to(double dial_rad);
  bool turn_to(double dial_rad, const MotionLimits& limits);
  bool turn_by(double delta_rad);
  bool hold();
  bool release();
  // Clears a latched fault (and the FPGA's, with fault_clear_i at the next update): released.
  void clear_fault();
  // Counts the dial in another frame from now on (the home found the index mark, a calibration
  // moved the offset): every angle the loop holds moves with it, its state (a latched fault, a
  // passive hold) stays. Refused (false) while it moves (a profile under way).
  bool set_encoder(const EncoderAngle& encoder);

  // The PWM period interrupt.
  LoopOutput update(const LoopInput& in);

  const LoopStatus& status() const { return st_; }
  bool settled() const { return st_.state == LoopState::kHolding; }
  const PositionLoopSpec& spec() const { return spec_; }
  const MotionProfile& profile() const { return profile_; }

 private:
  enum class Cmd : std::uint8_t { kTurnTo, kTurnBy, kHold, kRelease };
  struct Pending {
    Cmd cmd;
    double angle;
    MotionLimits limits;
  };
  void start_turn(double target, const MotionLimits& limits);
  void enter(LoopState s);
  void fail(MotorFault f);
  double control(const MotionState& ref, bool& saturated);

  PositionLoopSpec spec_;
  EncoderAngle encoder_;
  double dt_;
  double kp_, kd_, ki_, rate_alpha_;
  LoopStatus st_;
  std::optional<Pending> pending_;
  bool clear_pending_ = false;  // the update that writes the clear ignores the flags it reads
  bool have_angle_ = false;
  double prev_angle_ = 0;
  MotionProfile profile_;
  double profile_t_ = 0;  // time since the profile started
  double state_t_ = 0;    // time in the current state
  double command_t_ = 0;  // time since the last turn command
  double in_band_t_ = 0;  // time the settle condition has held
  double stall_t_ = 0;    // time the stall condition has held
};

}  // namespace nf::dsp
