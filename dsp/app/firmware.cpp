#include "dsp/app/firmware.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "dsp/protocol/compass_sentence.hpp"
#include "dsp/protocol/gps_sentence.hpp"
#include "dsp/protocol/host_command.hpp"
#include "dsp/protocol/inclinometer_frame.hpp"

namespace nf::dsp::app {
namespace {

namespace irq = hal::reg::sys::irq_status;

constexpr std::uint16_t kSensorIrqs = irq::kFog | irq::kIncl | irq::kCompass | irq::kGps | irq::kHost | irq::kFault;
constexpr double kSweepPeriodS = 0.1;     // every port drained at least this often
constexpr double kCountersPeriodS = 1.0;  // FOG port counters read this often
constexpr double kAttachAfterS =
    0.001;  // after start: the encoder has converted (20 kS/s) before its reference is taken

// The index latch is sampled with each ADC conversion: the home's scatter is in its period.
FirmwareConfig with_adc_period(FirmwareConfig c) {
  c.homing.sample_period_s = static_cast<double>(c.encoder_fpga.adc_period) / hal::kFpgaClockHz;
  return c;
}

bool encoder_faulted(std::uint16_t status) {
  return (status & (hal::reg::enc::status::kFaultAmplitude | hal::reg::enc::status::kFaultOverspeed)) != 0;
}

}  // namespace

Firmware::Firmware(hal::Bus& bus, const FirmwareConfig& config)
    : cfg_(with_adc_period(config)), fpga_(bus), workflow_(cfg_), angle_(config.encoder) {
  fpga_.irq_enable(0);
  bus_ok_ = fpga_.id() == hal::reg::sys::kIdReset && fpga_.scratch_test();
  fpga_.configure_tx(115200);  // so that even a bus fault may reach the host
  if (bus_ok_) {
    fpga_.configure_instrument_ports();
    fpga_.configure_encoder(cfg_.encoder_fpga);
    hal::PwmConfig pwm;
    pwm.top = static_cast<std::uint16_t>(cfg_.loop.pwm_top);
    pwm.deadtime = static_cast<std::uint8_t>(cfg_.loop.deadtime_clocks);
    pwm.watchdog = 0;  // armed only while the loop runs (a dwell writes no duty)
    fpga_.configure_pwm(pwm);
    fpga_.configure_watchdog(cfg_.limits.fpga_watchdog_ms);
    fpga_.irq_ack(0xFFFF);
    fpga_.irq_enable(kSensorIrqs);
  }
  last_us_ = fpga_.time_us();
  now_us_ = last_us_;
  start_s_ = time_s();
  next_sweep_s_ = time_s() + kSweepPeriodS;
  next_counters_s_ = time_s() + kCountersPeriodS;
  workflow_.start(time_s(), bus_ok_);
  send_output();
}

void Firmware::update_time() {
  const std::uint32_t t = fpga_.time_us();
  now_us_ += static_cast<std::uint32_t>(t - last_us_);  // the 32-bit counter wraps
  last_us_ = t;
}

double Firmware::frame_time_s(std::uint32_t frame_us) const {
  // The frame's age against the time read at the start of this poll, as a signed 32-bit
  // difference: a frame that began after that read (the FPGA runs on while the DSP drains) is a
  // few microseconds in the future, not 71 minutes in the past.
  const auto age = static_cast<std::int32_t>(static_cast<std::uint32_t>(last_us_ - frame_us));
  return (static_cast<double>(now_us_) - static_cast<double>(age)) * 1e-6;
}

void Firmware::attach_loop() {
  EncoderAngleSpec spec = cfg_.encoder;
  EncoderAngle a(spec);
  // Dial 0 is where the dial stood at power-on (the plan's angles are relative to it).
  a.set_reference(fpga_.encoder_position());
  angle_ = a;
  loop_.emplace(cfg_.loop, a);
  workflow_.attach_loop(&*loop_);
}

IndexLatch Firmware::read_index_latch() {
  IndexLatch l;
  l.seen = (fpga_.encoder_status() & hal::reg::enc::status::kIndexSeen) != 0;
  l.position = fpga_.encoder_index_position();
  return l;
}

// The dial counted from the mark's ccw edge plus the calibrated index offset; the loop goes on in
// that frame (its state, a latched fault included, kept).
void Firmware::set_reference(const IndexEdges& edges) {
  edges_ = edges;
  angle_ = homed_encoder(cfg_.encoder, edges.ccw, cfg_.calibration.index_offset_rad);
  const bool moved = loop_->set_encoder(angle_);
  assert(moved && "the loop changes frames only when no profile is under way");
  (void)moved;
}

void Firmware::watch_index(double now) {
  const bool homing = workflow_.homing_wanted();
  if (!homing) homing_.reset();  // the workflow left the home (a fault ended it)
  if (!homing && !edges_) return;
  // While the dial may move, every poll; at rest with the sweep.
  if (!homing && !engaged_ && now < next_index_s_) return;
  next_index_s_ = now + kSweepPeriodS;
  const IndexLatch latch = read_index_latch();
  if (homing) {
    if (!homing_) {
      edges_.reset();
      homing_.emplace(cfg_.homing, angle_);
      homing_->start(*loop_, latch, angle_.dial_unwrapped_rad(fpga_.encoder_position()));
    }
    const HomingStatus st = homing_->update(*loop_, latch);
    if (st == HomingStatus::kDone) {
      run_loop();  // the loop takes the home's release now (it was still moving): its frame may change
      set_reference(homing_->edges());
      last_latch_ = latch;
      homing_.reset();
      workflow_.on_homed(now);
    } else if (st == HomingStatus::kNoIndex) {
      homing_.reset();
      workflow_.fail(now, FaultCode::kIndexMissing);
    } else if (st == HomingStatus::kLoopFault) {
      homing_.reset();  // the workflow reports the loop's own fault
    }
    return;
  }
  // A new crossing: the latched count changed (a fault clear may have cleared index_seen since).
  if (latch.position == last_latch_.position) return;
  const CrossingCheck c = check_crossing(*edges_, latch.position, loop_->status().rate_radps, cfg_.homing, angle_);
  last_latch_ = latch;
  ++counters_.index_crossings;
  if (!c.ok) {
    edges_.reset();  // the count is off by whole periods: nothing to check against until homed again
    workflow_.fail(now, FaultCode::kEncoderSlip);
  } else {
    workflow_.on_index_crossing();
  }
}

void Firmware::take_calibration(const protocol::HostCommand& c) {
  if (workflow_.busy() || engaged_) {
    workflow_.refuse_command(make_error("PNSKCAL", std::string("refused while ") + to_string(workflow_.state()) +
                                                       ": the dial's frame must not move under a turn or a dwell"));
    return;
  }
  cfg_.calibration.id = c.calibration_id;
  cfg_.calibration.index_offset_rad = c.index_offset_rad;
  cfg_.calibration.scale_factor_ppm = c.scale_factor_ppm;
  cfg_.calibration.sigma_index_offset_rad = c.sigma_index_offset_rad;
  cfg_.calibration.sigma_scale_factor_ppm = c.sigma_scale_factor_ppm;
  if (edges_) set_reference(*edges_);
  workflow_.set_calibration(time_s(), cfg_.calibration);
}

void Firmware::engage(bool on) {
  if (on == engaged_) return;
  engaged_ = on;
  if (on) {
    fpga_.set_duty(0);  // refreshes the PWM watchdog before it is armed
    fpga_.set_pwm_watchdog(cfg_.pwm_watchdog_periods);
  } else {
    // One more update takes a pending release (ABORT, a fault, a restarted seek) into the loop at
    // once, so that its state is not a stale turn when the next one is commanded.
    if (loop_) run_loop();
    fpga_.set_pwm_enable(false);
    pwm_enable_ = false;
    fpga_.set_duty(0);
    fpga_.set_pwm_watchdog(0);
  }
  fpga_.irq_set_enabled(irq::kPwmPeriod, on);
}

void Firmware::run_loop() {
  LoopInput in;
  in.encoder_position = fpga_.encoder_position();
  in.encoder_fault = encoder_faulted(fpga_.encoder_status());
  const std::uint16_t pwm = fpga_.pwm_status();
  in.pwm_fault = (pwm & hal::reg::pwm::status::kFaultLatched) != 0;
  in.pwm_watchdog = (pwm & hal::reg::pwm::status::kWatchdog) != 0;
  const LoopOutput out = loop_->update(in);
  ++counters_.loop_updates;
  if (out.fault_clear) fpga_.pwm_fault_clear();
  // The loop's encoder clear means the sticky fault flags (not the position: cmd.clear restarts it).
  if (out.encoder_clear) fpga_.encoder_command(hal::reg::enc::cmd::kFaultClear);
  fpga_.set_duty(out.duty);
  if (out.enable != pwm_enable_) {
    fpga_.set_pwm_enable(out.enable);
    pwm_enable_ = out.enable;
  }
}

void Firmware::drain_fog() {
  while (const std::optional<hal::Frame> f = fpga_.pop_frame(hal::Port::kFog)) {
    const Expected<protocol::FogFrame> d = protocol::decode_fog_frame(f->bytes.data(), f->size);
    if (!d) {
      ++counters_.fog_decode_errors;
      continue;
    }
    ++counters_.fog_frames;
    GyroSample s;
    s.t_s = frame_time_s(f->time_us);
    s.rate_radps = corrected_rate(cfg_.calibration, cfg_.fog_sign * d->rate_radps);
    s.healthy = d->healthy();
    s.lost_before = fog_counter_.observe(d->counter);
    counters_.fog_lost += s.lost_before;
    if (loop_) {
      s.dial_rad = angle_.dial_unwrapped_rad(fpga_.encoder_position());
      s.encoder_fault = encoder_faulted(fpga_.encoder_status());
    }
    workflow_.on_gyro(s);
  }
}

void Firmware::drain_inclinometer() {
  while (const std::optional<hal::Frame> f = fpga_.pop_frame(hal::Port::kIncl)) {
    const Expected<protocol::InclinometerFrame> d = protocol::decode_inclinometer_frame(f->bytes.data(), f->size);
    if (!d) {
      ++counters_.incl_decode_errors;
      continue;
    }
    ++counters_.incl_frames;
    workflow_.on_tilt({frame_time_s(f->time_us), d->pitch_rad, d->roll_rad});
  }
}

template <class OnLine>
void Firmware::drain_lines(hal::Port port, LineBuffer& buffer, OnLine on_line) {
  std::uint8_t bytes[64];
  for (;;) {
    const std::size_t n = fpga_.pop_bytes(port, bytes, sizeof bytes);
    for (std::size_t i = 0; i < n; ++i)
      if (const std::optional<std::string_view> line = buffer.push(static_cast<char>(bytes[i]))) on_line(*line);
    if (n < sizeof bytes) return;
  }
}

void Firmware::take_counters() {
  const hal::PortCounters c = fpga_.counters(hal::Port::kFog);
  if (last_counters_) {
    // Differences in each counter's own width (the 32-bit ones and the 16-bit FIFO drop count wrap).
    const unsigned long d = static_cast<std::uint32_t>(c.checksum - last_counters_->checksum) +
                            static_cast<std::uint32_t>(c.overrun - last_counters_->overrun) +
                            static_cast<std::uint16_t>(c.frame_drop_count - last_counters_->frame_drop_count);
    counters_.fog_refused += d;
    workflow_.on_frames_refused(d);
  }
  last_counters_ = c;
}

void Firmware::clear_fpga_faults() {
  fpga_.encoder_command(hal::reg::enc::cmd::kFaultClear);
  if (fpga_.watchdog_expired()) fpga_.clear_watchdog_expired();
}

void Firmware::send_output() {
  for (const std::string& s : workflow_.take_output()) fpga_.write_tx(s);
  fpga_.flush_tx();
  fpga_.irq_set_enabled(irq::kTxEmpty, fpga_.tx_pending() > 0);
}

void Firmware::poll() {
  ++counters_.polls;
  update_time();
  const double now = time_s();
  const std::uint16_t pending = fpga_.irq_status();
  fpga_.irq_ack(pending);
  if (!bus_ok_) {  // nothing but the fault report: the output UART may still work
    workflow_.tick(now);
    send_output();
    return;
  }

  if (!loop_ && now >= start_s_ + kAttachAfterS) attach_loop();
  if ((pending & irq::kPwmPeriod) != 0 && engaged_ && loop_) run_loop();
  // The index latch before the host's lines: a SEEK's fault clear also clears index_seen.
  if (loop_) watch_index(now);

  const bool sweep = now >= next_sweep_s_;
  if (sweep) next_sweep_s_ = now + kSweepPeriodS;
  if (sweep || (pending & irq::kFog) != 0) drain_fog();
  if (sweep || (pending & irq::kIncl) != 0) drain_inclinometer();
  if (sweep || (pending & irq::kCompass) != 0)
    drain_lines(hal::Port::kCompass, compass_, [&](std::string_view line) {
      ++counters_.compass_lines;
      if (const auto r = protocol::decode_compass_sentence(line))
        workflow_.on_compass(now, r->heading_rad);
      else
        ++counters_.bad_lines;
    });
  if (sweep || (pending & irq::kGps) != 0)
    drain_lines(hal::Port::kGps, gps_, [&](std::string_view line) {
      ++counters_.gps_lines;
      const auto fix = protocol::decode_gps_sentence(line);
      if (!fix)
        ++counters_.bad_lines;
      else if (fix->valid && fix->latitude_rad && fix->longitude_rad)
        workflow_.on_position(now, *fix->latitude_rad, *fix->longitude_rad);
    });
  if (sweep || (pending & irq::kHost) != 0)
    drain_lines(hal::Port::kHost, host_, [&](std::string_view line) {
      ++counters_.host_lines;
      const auto c = protocol::parse_host_command(line);
      if (!c) {
        ++counters_.bad_lines;
        workflow_.refuse_command(c.error());  // the host is told, not left waiting
        return;
      }
      if (c->kind == protocol::HostCommandKind::Calibration) return take_calibration(*c);
      if (c->kind == protocol::HostCommandKind::Seek) clear_fpga_faults();  // recovery starts clean
      workflow_.on_command(now, *c);
    });
  counters_.long_lines = compass_.overlong_lines() + gps_.overlong_lines() + host_.overlong_lines();
  if ((pending & irq::kFault) != 0 && fpga_.watchdog_expired()) workflow_.fail(now, FaultCode::kWatchdog);
  if (now >= next_counters_s_) {
    next_counters_s_ = now + kCountersPeriodS;
    take_counters();
  }

  workflow_.tick(now);
  engage(workflow_.loop_wanted() || (homing_ && homing_->running()));
  send_output();
  fpga_.kick_watchdog();
}

std::uint32_t Firmware::next_timeout_us() const {
  const double now = time_s();
  double d = std::min({workflow_.next_deadline_s(), next_sweep_s_, next_counters_s_, now + cfg_.limits.max_sleep_s});
  if (!loop_) d = std::min(d, start_s_ + kAttachAfterS);
  const double us = std::ceil((d - now) * 1e6);
  return static_cast<std::uint32_t>(std::clamp(us, 1.0, cfg_.limits.max_sleep_s * 1e6));
}

}  // namespace nf::dsp::app
