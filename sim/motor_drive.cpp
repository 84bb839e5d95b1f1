#include "sim/motor_drive.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace nf::sim {

namespace ref = nf::ref;

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
}  // namespace

EncoderSignalSpec MotorDriveSpec::default_encoder() {
  EncoderSignalSpec e;
  e.lines_per_rev = 2048;
  e.amplitude_lsb = 24000;
  e.sin_offset_lsb = 40;
  e.cos_offset_lsb = -25;
  e.gain_mismatch = 0.004;
  e.quadrature_rad = 0.002;
  e.harmonic3 = 0.002;
  e.noise_lsb = 3;
  e.adc_bits = 14;
  return e;
}

namespace {

dsp::PositionLoop first_sample_loop(const MotorDriveSpec& spec, EncoderSignal& enc, ref::encoder::EncoderInterp& interp,
                                    const ref::encoder::Config& cfg) {
  // The first conversion fixes the count's origin: the firmware's angle frame is the dial angle
  // (a real firmware takes it from the index mark; the simulation knows the truth).
  ref::encoder::Input in;
  in.valid = true;
  const EncoderSample s = enc.sample(spec.initial_dial_rad);
  in.sample = {s.sin, s.cos, s.index};
  in.cfg = cfg;
  const std::int32_t p0 = interp.step(in).out.position;
  const double turns = spec.initial_dial_rad / kTwoPi * spec.encoder.lines_per_rev * 65536.0;
  dsp::EncoderAngleSpec a;
  a.lines_per_rev = spec.encoder.lines_per_rev;
  dsp::EncoderAngle angle(a);
  angle.set_reference(static_cast<std::int32_t>(p0 - std::llround(turns)));
  return dsp::PositionLoop(spec.loop, angle);
}

ref::encoder::Config interp_config(const MotorDriveSpec& spec) {
  ref::encoder::Config c;
  c.amp_min = spec.encoder_amp_min;
  c.amp_max = spec.encoder_amp_max;
  return c;
}

}  // namespace

MotorDrive::MotorDrive(const MotorDriveSpec& spec)
    : spec_(spec),
      plant_(spec.plant, spec.initial_dial_rad),
      encoder_(spec.encoder, spec.seed),
      interp_cfg_(interp_config(spec)),
      loop_(first_sample_loop(spec, encoder_, interp_, interp_cfg_)),
      period_s_(2.0 * std::max(spec.loop.pwm_top, 1) / spec.clock_hz) {
  assert(spec.loop.pwm_top >= 1 && spec.loop.pwm_top <= 65535);
  assert(spec.loop.deadtime_clocks >= 0 && spec.loop.deadtime_clocks <= 255);
  assert(std::abs(spec.loop.rate_hz * period_s_ - 1.0) < 1e-9);  // one interrupt per period
  assert(spec.substeps >= 1 && spec.firmware_write_clock < 2u * static_cast<unsigned>(spec.loop.pwm_top));
}

void MotorDrive::step() {
  const auto top = static_cast<std::uint16_t>(spec_.loop.pwm_top);
  const auto dead = static_cast<std::uint8_t>(spec_.loop.deadtime_clocks);

  // 1. Period start: the watchdog (no write since N period starts), the shadow duty; gates off
  //    for the whole period if turned off at its start.
  if (spec_.pwm_watchdog != 0 && wd_count_ >= spec_.pwm_watchdog) watchdog_ = true;
  wd_count_ = std::min(wd_count_ + 1, 255);
  const std::int16_t duty = pending_duty_;
  const bool off_at_start = !enable_ || fault_latched_ || watchdog_;

  // 2. The encoder conversion at the period start.
  EncoderSample s = encoder_.sample(plant_.dial_rad());
  if (break_ == EncoderBreak::kSinOpen || break_ == EncoderBreak::kBothOpen) s.sin = 0;
  if (break_ == EncoderBreak::kBothOpen) s.cos = 0;
  ref::encoder::Input ein;
  ein.valid = true;
  ein.sample = {s.sin, s.cos, s.index};
  ein.cfg = interp_cfg_;
  ein.clear = encoder_clear_;
  encoder_clear_ = false;
  const ref::encoder::Output& eo = interp_.step(ein).out;

  // 3. The firmware's interrupt; its writes land at firmware_write_clock.
  std::uint32_t off_from = off_at_start ? 0 : ref::pwm::PwmPeriod::kNoTurnOff;
  std::int16_t written = 0;
  if (!halted_) {
    dsp::LoopInput in;
    in.encoder_position = eo.position;
    in.encoder_fault = eo.fault_amplitude || eo.fault_overspeed;
    in.pwm_fault = fault_latched_;
    in.pwm_watchdog = watchdog_;
    const dsp::LoopOutput out = loop_.update(in);
    written = out.duty;
    pending_duty_ = out.duty;
    wd_count_ = 0;
    if (!off_at_start && !out.enable) off_from = spec_.firmware_write_clock;
    enable_ = out.enable;
    if (out.fault_clear) {
      if (!plant_.over_current()) fault_latched_ = false;
      watchdog_ = false;
    }
    encoder_clear_ = out.encoder_clear;
  }

  // 4. The period's gates drive the plant; an over-current inside it turns them off.
  const MotorPlant plant_at_start = plant_;
  const BridgePeriod r = run_bridge_period(plant_, pwm_, duty, top, dead, off_from, fault_latched_,
                                           BridgeTiming{spec_.clock_hz, spec_.substeps});
  if (r.trip_offset_s >= 0 && trip_ < 0) trip_ = time_ + r.trip_offset_s;
  if (r.latched) fault_latched_ = true;
  const bool on = r.gates_on;
  if (on) last_gate_on_ = std::max(last_gate_on_, time_ + r.last_gate_on_offset_s);
  if (trace_ != nullptr) {
    DriveSample d;
    d.t_s = time_;
    d.dial_rad = plant_at_start.dial_rad();
    d.rate_radps = plant_at_start.rate_radps();
    d.current_a = plant_at_start.current_a();
    d.measured_rad = loop_.status().angle_rad;
    d.duty = written;
    d.gates_on = on;
    d.state = loop_.status().state;
    trace_->push_back(d);
  }
  time_ += period_s_;
}

double MotorDrive::run_until_settled(double max_s) {
  const double t0 = time_;
  const auto n = static_cast<std::uint64_t>(std::ceil(max_s / period_s_ - 1e-9));
  for (std::uint64_t i = 0; i < n; ++i) {
    step();
    const dsp::LoopState s = loop_.status().state;
    if (s == dsp::LoopState::kHolding || s == dsp::LoopState::kFault) break;
  }
  return time_ - t0;
}

TurnMetrics measure_turn(MotorDrive& drive, double target_rad, double max_s, double hold_check_s) {
  TurnMetrics m;
  const double start = drive.plant().dial_rad();
  const double dir = target_rad >= start ? 1.0 : -1.0;
  drive.loop().turn_to(target_rad);
  const double t0 = drive.time_s();
  const auto n = static_cast<std::uint64_t>(std::ceil(max_s / drive.period_s() - 1e-9));
  for (std::uint64_t i = 0; i < n; ++i) {
    drive.step();
    const MotorPlant& p = drive.plant();
    m.overshoot_rad = std::max(m.overshoot_rad, dir * (p.dial_rad() - target_rad));
    m.peak_rate_radps = std::max(m.peak_rate_radps, std::abs(p.rate_radps()));
    m.peak_current_a = std::max(m.peak_current_a, std::abs(p.current_a()));
    const dsp::LoopState s = drive.loop().status().state;
    if (s == dsp::LoopState::kMoving || s == dsp::LoopState::kSettling) {
      m.max_following_error_rad =
          std::max(m.max_following_error_rad, std::abs(drive.loop().status().reference_rad - p.dial_rad()));
    }
    if (s == dsp::LoopState::kFault) {
      m.fault = drive.loop().status().fault;
      m.elapsed_s = drive.time_s() - t0;
      return m;
    }
    if (s == dsp::LoopState::kHolding) {
      m.settled = true;
      break;
    }
  }
  m.elapsed_s = drive.time_s() - t0;
  m.settle_s = drive.loop().status().turn_s;
  m.final_error_rad = drive.plant().dial_rad() - target_rad;
  m.measured_error_rad = drive.loop().status().angle_rad - target_rad;
  m.max_hold_error_rad = std::abs(m.final_error_rad);
  if (m.settled) {
    const auto k = static_cast<std::uint64_t>(std::llround(hold_check_s / drive.period_s()));
    for (std::uint64_t i = 0; i < k; ++i) {
      drive.step();
      m.max_hold_error_rad = std::max(m.max_hold_error_rad, std::abs(drive.plant().dial_rad() - target_rad));
      if (drive.loop().status().state == dsp::LoopState::kFault) m.fault = drive.loop().status().fault;
    }
    m.hold_corrections = drive.loop().status().hold_corrections;
  }
  return m;
}

void MotorDrive::run_for(double seconds) {
  const auto n = static_cast<std::uint64_t>(std::llround(seconds / period_s_));
  for (std::uint64_t i = 0; i < n; ++i) step();
}

}  // namespace nf::sim
