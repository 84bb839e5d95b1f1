#include "dsp/app/workflow.hpp"

#include <algorithm>
#include <functional>
#include <cmath>

#include "dsp/math/units.hpp"
#include "dsp/northfinding/dwell.hpp"
#include "dsp/northfinding/plan.hpp"
#include "dsp/protocol/output_sentence.hpp"

namespace nf::dsp::app {
namespace {

FaultCode motor_fault_code(MotorFault f) {
  switch (f) {
    case MotorFault::kStall: return FaultCode::kMotorStall;
    case MotorFault::kTimeout: return FaultCode::kMotorTimeout;
    case MotorFault::kEncoder: return FaultCode::kEncoderSignal;
    case MotorFault::kOverCurrent: return FaultCode::kMotorOverCurrent;
    case MotorFault::kWatchdog: return FaultCode::kWatchdog;
    case MotorFault::kNone: break;
  }
  return FaultCode::kMotorTimeout;
}

Mode plan_mode(protocol::SeekMode m) {
  switch (m) {
    case protocol::SeekMode::TwoPosition: return Mode::TwoPosition;
    case protocol::SeekMode::FourPosition: return Mode::FourPosition;
    case protocol::SeekMode::NPosition: return Mode::NPosition;
  }
  return Mode::TwoPosition;
}

// Rough time a turn and its settling take, for the progress sentence's estimate only.
constexpr double kTurnEstimateS = 2.0;

}  // namespace

Workflow::Workflow(const FirmwareConfig& config) : cfg_(config) {}

void Workflow::start(double t_s, bool bus_ok) {
  now_s_ = t_s;
  if (!bus_ok) {
    fail(t_s, FaultCode::kBus);
    return;
  }
  if (cfg_.home_to_index)
    start_home(t_s);
  else
    start_bit(t_s);
}

void Workflow::start_home(double t_s) {
  homed_ = false;
  bit_passed_ = false;
  loop_wanted_ = false;
  if (loop_ != nullptr && loop_->status().state == LoopState::kFault) loop_->clear_fault();
  fault_ = FaultCode::kNone;
  enter(t_s, State::kHoming);
}

void Workflow::on_homed(double t_s) {
  homed_ = true;
  if (state_ == State::kHoming) start_bit(t_s);
}

void Workflow::set_calibration(double t_s, const InstallationCalibration& c) {
  cfg_.calibration = c;
  // A heading made with the old calibration is not reported under the new one.
  if (state_ == State::kDone) {
    result_.reset();
    enter(t_s, latitude_ ? State::kReady : State::kWaitPosition);
  } else {
    report_progress(t_s);
  }
}

bool Workflow::busy() const {
  return state_ == State::kHoming || state_ == State::kBuiltInTest || seeking() || seek_waiting_ || loop_wanted_;
}

void Workflow::start_bit(double t_s) {
  bit_step_ = BitStep::kSensors;
  bit_gyro_ok_ = bit_gyro_bad_ = bit_tilt_ = 0;
  bit_passed_ = false;
  if (loop_ != nullptr && loop_->status().state == LoopState::kFault) loop_->clear_fault();
  fault_ = FaultCode::kNone;
  enter(t_s, State::kBuiltInTest);
}

void Workflow::enter(double t_s, State s) {
  state_ = s;
  state_s_ = t_s;
  report_progress(t_s);
}

bool Workflow::seeking() const {
  return state_ == State::kCoarse || state_ == State::kTurning || state_ == State::kDwell ||
         state_ == State::kIndexCheck || state_ == State::kSolving;
}

void Workflow::fail(double t_s, FaultCode f) {
  // Counts may have been lost: the dial's reference must be found again before the next seek
  // (also when the fault comes on top of another one, which stays the one reported).
  if (f == FaultCode::kIndexMissing || f == FaultCode::kEncoderSlip || f == FaultCode::kEncoderSignal) homed_ = false;
  if (state_ == State::kFault) return;  // the first fault is the one reported
  fault_ = f;
  release_turntable();
  seek_waiting_ = false;
  run_.recording = false;
  enter(t_s, State::kFault);
  report_heading();
}

void Workflow::release_turntable() {
  loop_wanted_ = false;
  if (loop_ != nullptr) loop_->release();  // refused (nothing to do) when the loop is in a fault
}

// ---- events -------------------------------------------------------------------------------------

void Workflow::on_gyro(const GyroSample& s) {
  ++gyro_frames_;
  last_gyro_s_ = s.t_s;
  last_dial_rad_ = s.dial_rad;
  if (state_ == State::kBuiltInTest) {
    if (s.encoder_fault) return fail(s.t_s, FaultCode::kEncoderSignal);
    if (bit_step_ == BitStep::kSensors) (s.healthy ? bit_gyro_ok_ : bit_gyro_bad_)++;
    return;
  }
  if (!seeking()) return;
  if (!s.healthy) return fail(s.t_s, FaultCode::kGyroStatus);
  if (s.encoder_fault) return fail(s.t_s, FaultCode::kEncoderSignal);
  if (state_ != State::kDwell) return;
  if (!run_.recording) {
    if (s.t_s < state_s_ + cfg_.limits.settle_s) return;
    run_.recording = true;
    run_.record_start_s = s.t_s;
    refused_ = 0;
  }
  record(s);
}

void Workflow::record(const GyroSample& s) {
  const Limits& L = cfg_.limits;
  ++run_.frames;
  run_.lost += s.lost_before;
  const double allowed = L.frame_loss_limit * run_.dwell_s * L.gyro_rate_hz;
  if (static_cast<double>(lost_in_dwell()) > allowed) return fail(s.t_s, FaultCode::kGyroFramesLost);

  if (!run_.dial_ref) run_.dial_ref = s.dial_rad;
  if (std::abs(s.dial_rad - *run_.dial_ref) > L.dial_tolerance_rad) return fail(s.t_s, FaultCode::kBaseDisturbed);

  // 0.1 s means of the rate against the dwell's first: a bump shows as a rate far above the noise.
  run_.rate_block_sum += s.rate_radps;
  if (++run_.rate_block_n >= std::max(1, static_cast<int>(std::lround(0.1 * L.gyro_rate_hz)))) {
    const double mean = run_.rate_block_sum / run_.rate_block_n;
    run_.rate_block_sum = 0;
    run_.rate_block_n = 0;
    if (!run_.rate_ref)
      run_.rate_ref = mean;
    else if (std::abs(mean - *run_.rate_ref) > L.disturbance_rate_radps)
      return fail(s.t_s, FaultCode::kBaseDisturbed);
  }

  Block& b = run_.block;
  ++b.n;
  b.t += s.t_s;
  b.rate += s.rate_radps;
  b.dial += s.dial_rad;
  b.pitch += tilt_ ? tilt_->pitch_rad : 0.0;
  b.roll += tilt_ ? tilt_->roll_rad : 0.0;
  if (b.n >= run_.block_frames) push_block();

  if (s.t_s - run_.record_start_s >= run_.dwell_s) finish_dwell(s.t_s);
}

// A frame the FPGA refused is also a gap in the FOG's counter: the larger of the two counts, not
// their sum (the counter misses gaps beyond 127, the FPGA's counters losses on the line).
unsigned long Workflow::lost_in_dwell() const { return std::max(run_.lost, refused_); }

void Workflow::push_block() {
  Block& b = run_.block;
  if (b.n == 0) return;
  const double n = b.n;
  SampleLog& log = run_.log;
  log.t_s.push_back(b.t / n);
  log.dial_rad.push_back(b.dial / n);
  log.pitch_rad.push_back(b.pitch / n);
  log.roll_rad.push_back(b.roll / n);
  log.rate_radps[static_cast<std::size_t>(axis_index(cfg_.fog_axis))].push_back(b.rate / n);
  b = Block{};
}

void Workflow::on_tilt(const TiltSample& s) {
  tilt_ = s;
  last_tilt_s_ = s.t_s;
  if (state_ == State::kBuiltInTest) {
    ++bit_tilt_;
    return;
  }
  if (!seeking()) return;
  const Limits& L = cfg_.limits;
  if (std::abs(s.pitch_rad) > L.max_tilt_rad || std::abs(s.roll_rad) > L.max_tilt_rad)
    return fail(s.t_s, FaultCode::kTiltRange);
  if (state_ == State::kDwell && run_.recording) {
    if (!run_.tilt_ref)
      run_.tilt_ref = s;
    else if (std::abs(s.pitch_rad - run_.tilt_ref->pitch_rad) > L.disturbance_tilt_rad ||
             std::abs(s.roll_rad - run_.tilt_ref->roll_rad) > L.disturbance_tilt_rad)
      return fail(s.t_s, FaultCode::kBaseDisturbed);
  }
}

void Workflow::on_compass(double t_s, double heading_rad) {
  const int i = compass_count_++ % kRecentCompass;
  compass_sin_[static_cast<std::size_t>(i)] = std::sin(heading_rad);
  compass_cos_[static_cast<std::size_t>(i)] = std::cos(heading_rad);
  last_compass_s_ = t_s;
  if (state_ != State::kCoarse || t_s < state_s_) return;
  run_.compass_s += std::sin(heading_rad);
  run_.compass_c += std::cos(heading_rad);
  ++run_.compass_n;
}

std::optional<double> Workflow::recent_compass_heading(double t_s) const {
  if (compass_count_ == 0 || t_s - last_compass_s_ > cfg_.limits.compass_timeout_s) return std::nullopt;
  const int n = std::min(compass_count_, kRecentCompass);
  double sn = 0, cs = 0;
  for (int i = 0; i < n; ++i) {
    sn += compass_sin_[static_cast<std::size_t>(i)];
    cs += compass_cos_[static_cast<std::size_t>(i)];
  }
  return wrap_two_pi(std::atan2(sn, cs) + cfg_.limits.compass_declination_rad);
}

void Workflow::on_position(double t_s, double latitude_rad, double longitude_rad) {
  latitude_ = latitude_rad;
  longitude_ = longitude_rad;
  if (state_ != State::kWaitPosition) return;
  if (seek_waiting_)
    continue_seek(t_s);
  else
    enter(t_s, State::kReady);
}

void Workflow::on_command(double t_s, const protocol::HostCommand& c) {
  now_s_ = std::max(now_s_, t_s);
  switch (c.kind) {
    case protocol::HostCommandKind::Seek:
      pending_seek_ = c;
      if (state_ != State::kPowerOn && state_ != State::kHoming && state_ != State::kBuiltInTest) begin_seek(t_s);
      return;
    case protocol::HostCommandKind::Position: on_position(t_s, c.latitude_rad, c.longitude_rad); return;
    case protocol::HostCommandKind::Abort:
      pending_seek_.reset();
      if (seeking() || seek_waiting_) {
        release_turntable();
        seek_waiting_ = false;
        run_ = Run{};
        enter(t_s, latitude_ ? State::kReady : State::kWaitPosition);
        report_heading();
      }
      return;
    case protocol::HostCommandKind::Status:
      report_heading();
      report_progress(t_s);
      return;
    case protocol::HostCommandKind::Calibration: return;  // the firmware's (it moves the dial's frame)
    case protocol::HostCommandKind::Talker:               // answered with the heading sentences under the new talker
      cfg_.heading_talker = c.talker;
      report_heading();
      return;
  }
}

// ---- the seek -----------------------------------------------------------------------------------

void Workflow::begin_seek(double t_s) {
  if (fault_ == FaultCode::kBus) {  // nothing works without the bus: no recovery but a power cycle
    pending_seek_.reset();
    report_heading();
    return;
  }
  if (cfg_.home_to_index && !homed_) {  // the reference is lost: home and test again, the SEEK waits
    start_home(t_s);
    return;
  }
  if (!bit_passed_) {  // the BIT failed before: run it again, the SEEK waits for it
    start_bit(t_s);
    return;
  }
  const protocol::HostCommand c = *pending_seek_;
  pending_seek_.reset();
  // A new SEEK restarts: a run in progress is dropped, a fault is cleared.
  if (loop_ != nullptr && loop_->status().state == LoopState::kFault) loop_->clear_fault();
  loop_wanted_ = false;
  fault_ = FaultCode::kNone;
  result_.reset();
  run_ = Run{};
  run_.mode = c.mode;
  run_.positions = c.positions;
  run_.dwell_s = c.dwell_s.value_or(cfg_.dwell_s);
  run_.seek_s = t_s;
  if (state_ == State::kFault) state_ = latitude_ ? State::kReady : State::kWaitPosition;

  const Limits& L = cfg_.limits;
  if (last_gyro_s_ < 0 || t_s - last_gyro_s_ > L.gyro_timeout_s) return fail(t_s, FaultCode::kNoGyroFrames);
  if (last_tilt_s_ < 0 || t_s - last_tilt_s_ > L.inclinometer_timeout_s)
    return fail(t_s, FaultCode::kInclinometerMissing);
  if (std::abs(tilt_->pitch_rad) > L.max_tilt_rad || std::abs(tilt_->roll_rad) > L.max_tilt_rad)
    return fail(t_s, FaultCode::kTiltRange);
  seek_waiting_ = true;
  continue_seek(t_s);
}

void Workflow::continue_seek(double t_s) {
  if (!latitude_) {
    if (t_s - run_.seek_s < cfg_.limits.position_wait_s) {
      if (state_ != State::kWaitPosition) enter(t_s, State::kWaitPosition);
      return;
    }
    // Four or more positions observe the latitude (the solver estimates it); two do not.
    if (run_.mode == protocol::SeekMode::TwoPosition) return fail(t_s, FaultCode::kPositionUnknown);
  }
  seek_waiting_ = false;
  if (run_.mode == protocol::SeekMode::TwoPosition)
    enter(t_s, State::kCoarse);
  else
    plan(t_s);
}

void Workflow::plan(double t_s) {
  PlanOptions o;
  o.mode = plan_mode(run_.mode);
  o.positions = run_.positions;
  o.first_position = cfg_.first_position;
  const Expected<std::vector<double>> dials = plan_dial_angles(o, run_.coarse_rad);
  if (!dials) return fail(t_s, FaultCode::kSolver);
  run_.dials = *dials;
  if (homed_) {
    // Each dial on the turn clockwise of the index mark (the mark's ccw edge is at the index
    // offset in the homed frame), visited clockwise from it.
    const double mark = cfg_.calibration.index_offset_rad;
    for (double& d : run_.dials) d = mark - wrap_two_pi(mark - d);
    std::sort(run_.dials.begin(), run_.dials.end(), std::greater<>());
  }
  run_.index = 0;
  start_turn(t_s);
}

void Workflow::start_turn(double t_s) {
  if (loop_ == nullptr || !loop_->turn_to(run_.dials[run_.index])) return fail(t_s, FaultCode::kMotorTimeout);
  turn_updates_ = loop_->status().updates;
  turn_start_s_ = t_s;
  loop_wanted_ = true;
  enter(t_s, State::kTurning);
}

void Workflow::start_dwell(double t_s) {
  loop_wanted_ = false;  // the loop holds passively (gates off): no interrupt during the dwell
  const double frames = run_.dwell_s * cfg_.limits.gyro_rate_hz;
  run_.block_frames = std::max(1, static_cast<int>(std::ceil(frames / static_cast<double>(cfg_.max_dwell_samples))));
  run_.recording = false;
  run_.log = SampleLog{};
  std::array<bool, 3> axes{false, false, false};
  axes[static_cast<std::size_t>(axis_index(cfg_.fog_axis))] = true;
  run_.log.reserve(static_cast<std::size_t>(frames / run_.block_frames) + 16, axes);
  run_.block = Block{};
  run_.rate_block_sum = 0;
  run_.rate_block_n = 0;
  run_.rate_ref.reset();
  run_.tilt_ref.reset();
  run_.dial_ref.reset();
  run_.frames = run_.lost = 0;
  enter(t_s, State::kDwell);
}

void Workflow::finish_dwell(double t_s) {
  push_block();
  run_.recording = false;
  const unsigned long lost = lost_in_dwell();
  if (static_cast<double>(lost) > cfg_.limits.frame_loss_limit * static_cast<double>(run_.frames + lost))
    return fail(t_s, FaultCode::kGyroFramesLost);
  DwellOptions o;
  o.outlier_k = cfg_.outlier_k;
  DwellSpan span;
  span.begin = 0;
  span.end = run_.log.size();
  Expected<PositionMeasurement> m = summarize_dwell(run_.log, span, o);
  if (!m) return fail(t_s, FaultCode::kSolver);
  m->dial_rad = wrap_two_pi(m->dial_rad);  // the dial's angle, whichever turn it was on
  // The inclinometer sits on the base, not on the dial: every position must see the base's one
  // tilt. A change between positions (the base knocked during a turn, when the dwell's own check
  // is not watching) would bias the tilt compensation, eq. (15): refuse it like a disturbance.
  if (!run_.measured.empty()) {
    const PositionMeasurement& first = run_.measured.front();
    if (std::abs(m->pitch_rad - first.pitch_rad) > cfg_.limits.disturbance_tilt_rad ||
        std::abs(m->roll_rad - first.roll_rad) > cfg_.limits.disturbance_tilt_rad)
      return fail(t_s, FaultCode::kBaseDisturbed);
  }
  run_.measured.push_back(*m);
  run_.log = SampleLog{};
  ++run_.index;
  if (run_.index < run_.dials.size())
    start_turn(t_s);
  else if (homed_)
    start_index_check(t_s);
  else
    solve(t_s);
}

void Workflow::start_index_check(double t_s) {
  // Counter-clockwise past the mark (unless the dial is already beyond it), then back clockwise
  // to rest backoff_rad before it: every path crosses an edge of the mark at least once.
  const double mark = cfg_.calibration.index_offset_rad;
  const double beside = cfg_.homing.backoff_rad;
  check_moves_.clear();
  if (last_dial_rad_ < mark + beside) check_moves_.push_back(mark + beside);
  check_moves_.push_back(mark - beside);
  check_crossings_ = index_crossings_;
  enter(t_s, State::kIndexCheck);
  if (loop_ == nullptr || !loop_->turn_to(check_moves_.front())) return fail(t_s, FaultCode::kMotorTimeout);
  turn_updates_ = loop_->status().updates;
  turn_start_s_ = t_s;
  loop_wanted_ = true;
}

void Workflow::tick_index_check(double t_s) {
  if (loop_ == nullptr) return;
  const LoopStatus& st = loop_->status();
  if (st.state == LoopState::kFault) return fail(t_s, motor_fault_code(st.fault));
  // Each move ends with its profile (the loop then holds the last one by itself): the check needs
  // the crossings, not the dial settled to arcseconds.
  if (st.updates > turn_updates_ && st.state != LoopState::kMoving) {
    check_moves_.erase(check_moves_.begin());
    if (!check_moves_.empty()) {
      if (!loop_->turn_to(check_moves_.front())) return fail(t_s, FaultCode::kMotorTimeout);
      turn_updates_ = st.updates;
      turn_start_s_ = t_s;
      return;
    }
    loop_wanted_ = false;
    // The dial went through the mark: no checked crossing means the mark went missing.
    if (index_crossings_ == check_crossings_) return fail(t_s, FaultCode::kIndexMissing);
    return solve(t_s);
  }
  if (t_s - turn_start_s_ > cfg_.limits.turn_timeout_s) fail(t_s, FaultCode::kMotorTimeout);
}

// The heading's 1-sigma from the calibration's own uncertainty: the heading again with the dials
// moved by the offset's sigma, and with the rates scaled by the scale factor's (each a 1-sigma
// error of this unit's calibration, a bias of all its headings), added in quadrature.
double Workflow::calibration_sigma(const std::vector<PositionMeasurement>& positions, const SolverOptions& o,
                                   const Solution& s) const {
  const InstallationCalibration& c = cfg_.calibration;
  const auto axis = static_cast<std::size_t>(axis_index(cfg_.fog_axis));
  double var = 0.0;
  auto moved_by = [&](double dial_rad, double scale) {
    std::vector<PositionMeasurement> p = positions;
    for (PositionMeasurement& m : p) {
      m.dial_rad += dial_rad;
      if (m.rate_radps[axis]) *m.rate_radps[axis] *= scale;
    }
    SolverOptions near = o;
    near.coarse_heading_rad = s.heading_rad;  // the same solution, not its mirror
    const Expected<Solution> q = solve_heading(p, near);
    return q ? wrap_pi(q->heading_rad - s.heading_rad) : 0.0;
  };
  if (c.sigma_index_offset_rad > 0.0) var += std::pow(moved_by(c.sigma_index_offset_rad, 1.0), 2);
  if (c.sigma_scale_factor_ppm > 0.0) var += std::pow(moved_by(0.0, 1.0 + c.sigma_scale_factor_ppm * 1e-6), 2);
  return std::sqrt(var);
}

void Workflow::solve(double t_s) {
  enter(t_s, State::kSolving);
  SolverOptions o;
  o.latitude_rad = latitude_;
  // Two positions have their coarse step; other modes take the compass when it is there: the
  // tie-break between the truth and its mirror when the latitude is estimated on a tilted base.
  o.coarse_heading_rad = run_.coarse_rad ? run_.coarse_rad : recent_compass_heading(t_s);
  o.use_axes = {false, false, false};
  o.use_axes[static_cast<std::size_t>(axis_index(cfg_.fog_axis))] = true;
  o.max_tilt_rad = cfg_.limits.max_tilt_rad;
  o.drift_noise = cfg_.gyro_drift;
  const Expected<Solution> s = solve_heading(run_.measured, o);
  if (!s) return fail(t_s, FaultCode::kSolver);
  Result r;
  r.heading_rad = s->heading_rad;
  r.sigma_rad = std::hypot(s->sigma_heading_rad, calibration_sigma(run_.measured, o, *s));
  r.coarse_heading_rad = run_.coarse_rad;
  r.solution = *s;
  r.positions = run_.measured;
  r.finished_s = t_s;
  result_ = std::move(r);
  enter(t_s, State::kDone);
  report_heading();
}

// ---- time ---------------------------------------------------------------------------------------

void Workflow::tick(double t_s) {
  now_s_ = std::max(now_s_, t_s);
  const Limits& L = cfg_.limits;
  switch (state_) {
    case State::kHoming:
      // The firmware moves the dial; a fault of the loop ends the home.
      if (loop_ != nullptr && loop_->status().state == LoopState::kFault)
        fail(t_s, motor_fault_code(loop_->status().fault));
      break;
    case State::kBuiltInTest: tick_bit(t_s); break;
    case State::kWaitPosition:
      if (seek_waiting_ && t_s - run_.seek_s >= L.position_wait_s) continue_seek(t_s);
      break;
    case State::kCoarse:
      if (run_.compass_n >= L.coarse_min_readings && t_s - state_s_ >= L.coarse_s) {
        run_.coarse_rad = wrap_two_pi(std::atan2(run_.compass_s, run_.compass_c) + L.compass_declination_rad);
        plan(t_s);
      } else if (t_s - state_s_ > L.compass_timeout_s) {
        fail(t_s, FaultCode::kCompassMissing);
      }
      break;
    case State::kTurning: tick_turn(t_s); break;
    case State::kIndexCheck: tick_index_check(t_s); break;
    default: break;
  }
  if (seeking()) {
    if (t_s - last_gyro_s_ > L.gyro_timeout_s)
      fail(t_s, FaultCode::kNoGyroFrames);
    else if (t_s - last_tilt_s_ > L.inclinometer_timeout_s)
      fail(t_s, FaultCode::kInclinometerMissing);
  }
  if (t_s >= next_report_s_) report_progress(t_s);
}

void Workflow::tick_bit(double t_s) {
  const Limits& L = cfg_.limits;
  if (bit_step_ == BitStep::kSensors) {
    if (bit_gyro_ok_ >= L.bit_gyro_frames && bit_tilt_ >= L.bit_inclinometer_frames && loop_ != nullptr) {
      bit_dial0_ = last_dial_rad_;
      if (!loop_->turn_to(bit_dial0_ + L.bit_turn_rad)) return fail(t_s, FaultCode::kMotorTimeout);
      turn_updates_ = loop_->status().updates;
      turn_start_s_ = t_s;
      loop_wanted_ = true;
      bit_step_ = BitStep::kMotorOut;
      return;
    }
    if (t_s - state_s_ <= L.bit_timeout_s) return;
    if (bit_gyro_ok_ < L.bit_gyro_frames)
      return fail(t_s, bit_gyro_bad_ > 0 ? FaultCode::kGyroStatus : FaultCode::kNoGyroFrames);
    if (bit_tilt_ < L.bit_inclinometer_frames) return fail(t_s, FaultCode::kInclinometerMissing);
    return fail(t_s, FaultCode::kEncoderSignal);  // the encoder never reported a sample
  }
  tick_turn(t_s);
}

void Workflow::tick_turn(double t_s) {
  if (loop_ == nullptr) return;
  const LoopStatus& st = loop_->status();
  if (st.state == LoopState::kFault) return fail(t_s, motor_fault_code(st.fault));
  // Settled once the loop has taken this turn's command (an update since) and holds.
  if (st.updates > turn_updates_ && loop_->settled()) {
    loop_wanted_ = false;
    if (state_ == State::kTurning) return start_dwell(t_s);
    if (bit_step_ == BitStep::kMotorOut) {
      if (!loop_->turn_to(bit_dial0_)) return fail(t_s, FaultCode::kMotorTimeout);
      turn_updates_ = st.updates;
      turn_start_s_ = t_s;
      loop_wanted_ = true;
      bit_step_ = BitStep::kMotorBack;
      return;
    }
    // The BIT passed.
    bit_passed_ = true;
    enter(t_s, latitude_ ? State::kReady : State::kWaitPosition);
    if (pending_seek_) begin_seek(t_s);
    return;
  }
  if (t_s - turn_start_s_ > cfg_.limits.turn_timeout_s) fail(t_s, FaultCode::kMotorTimeout);
}

double Workflow::next_deadline_s() const {
  const Limits& L = cfg_.limits;
  double d = next_report_s_;
  // Only deadlines still ahead: one that passed has done its work (or waits for an event).
  auto consider = [&](double t) {
    if (t > now_s_) d = std::min(d, t);
  };
  switch (state_) {
    case State::kBuiltInTest:
      consider(bit_step_ == BitStep::kSensors ? state_s_ + L.bit_timeout_s : turn_start_s_ + L.turn_timeout_s);
      break;
    case State::kWaitPosition:
      if (seek_waiting_) consider(run_.seek_s + L.position_wait_s);
      break;
    case State::kCoarse:
      consider(state_s_ + L.coarse_s);
      consider(state_s_ + L.compass_timeout_s);
      break;
    case State::kTurning:
    case State::kIndexCheck: consider(turn_start_s_ + L.turn_timeout_s); break;
    default: break;
  }
  if (seeking()) {
    consider(last_gyro_s_ + L.gyro_timeout_s);
    consider(last_tilt_s_ + L.inclinometer_timeout_s);
  }
  return d;
}

// ---- output -------------------------------------------------------------------------------------

double Workflow::seconds_left(double t_s) const {
  const double per_position = run_.dwell_s + cfg_.limits.settle_s + kTurnEstimateS;
  const double n = static_cast<double>(run_.dials.empty() ? run_.positions : static_cast<int>(run_.dials.size()));
  switch (state_) {
    case State::kCoarse: return cfg_.limits.coarse_s - (t_s - state_s_) + n * per_position;
    case State::kTurning: return (n - static_cast<double>(run_.index)) * per_position;
    case State::kDwell: {
      const double here = run_.recording ? run_.dwell_s - (t_s - run_.record_start_s)
                                         : run_.dwell_s + cfg_.limits.settle_s - (t_s - state_s_);
      return here + (n - static_cast<double>(run_.index) - 1.0) * per_position;
    }
    case State::kIndexCheck: return kTurnEstimateS;
    default: return 0.0;
  }
}

void Workflow::report_progress(double t_s) {
  protocol::ProgressReport p;
  p.state = to_string(state_);
  p.positions = static_cast<int>(run_.dials.size());
  if (state_ == State::kTurning || state_ == State::kDwell)
    p.position = static_cast<int>(run_.index) + 1;
  else if (state_ == State::kIndexCheck || state_ == State::kSolving || state_ == State::kDone)
    p.position = p.positions;
  p.seconds_left = seconds_left(t_s);
  p.calibration = cfg_.calibration.id;
  out_.push_back(protocol::format_progress(p));
  next_report_s_ = t_s + cfg_.report_period_s;
}

void Workflow::report_heading() {
  protocol::HeadingReport r;
  if (state_ == State::kDone && result_) {
    r.heading_rad = result_->heading_rad;
    r.sigma_rad = result_->sigma_rad;
  }
  r.state = to_string(state_);
  r.fault_code = code(fault_);
  out_.push_back(protocol::format_heading_report(r));
  out_.push_back(protocol::format_hdt(r.heading_rad, cfg_.heading_talker));
}

void Workflow::refuse_command(const Error& why) {
  out_.push_back(protocol::format_command_refusal(why.field, why.message));
}

std::vector<std::string> Workflow::take_output() {
  std::vector<std::string> v;
  v.swap(out_);
  return v;
}

}  // namespace nf::dsp::app
