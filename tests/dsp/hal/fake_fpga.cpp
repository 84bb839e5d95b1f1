#include "tests/dsp/hal/fake_fpga.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dsp/control/encoder_angle.hpp"
#include "dsp/northfinding/general_solver.hpp"
#include "refmodel/top/watchdog.hpp"
#include "sim/sensor_frames.hpp"

namespace nf::testing {
namespace {

namespace reg = nf::dsp::hal::reg;
namespace irq = reg::sys::irq_status;
using sim::regfile::bit;
using sim::regfile::Id;
using sim::regfile::place;

constexpr int kFog = static_cast<int>(reg::uart::Port::kFog), kIncl = static_cast<int>(reg::uart::Port::kIncl);
constexpr int kCompass = static_cast<int>(reg::uart::Port::kCompass), kGps = static_cast<int>(reg::uart::Port::kGps);
constexpr int kHost = static_cast<int>(reg::uart::Port::kHost);
constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();

std::uint64_t at_us(double t_s) { return t_s < 0 ? kNever : static_cast<std::uint64_t>(std::llround(t_s * 1e6)); }

}  // namespace

FakeFpga::FakeFpga(const FakeScenario& scenario, const dsp::PositionLoopSpec& motor)
    : sc_(scenario), motor_(motor), rng_(scenario.seed), dial_(scenario.initial_dial_rad) {
  sample_index();
}

std::int32_t FakeFpga::encoder_count() const {
  const dsp::EncoderAngle a;
  return static_cast<std::int32_t>(static_cast<std::int64_t>(sc_.encoder_offset) + std::llround(dial_ / a.count_rad()) +
                                   slipped_);
}

// The interpolator's index latch: the count at each rising edge of the mark, and index_seen.
void FakeFpga::sample_index() {
  const double past = std::fmod(dial_ - sc_.index_dial_rad, 6.283185307179586);
  const bool in = !sc_.index_missing && (past < 0 ? past + 6.283185307179586 : past) < sc_.index_width_rad;
  if (in && !in_index_) {
    index_position_ = encoder_count();
    index_seen_ = true;
  }
  in_index_ = in;
}

bool FakeFpga::irq_line() const { return (get(Id::kSysIrqStatus) & get(Id::kSysIrqEnable)) != 0; }
bool FakeFpga::wdog_expired() const { return (get(Id::kSysWdogStatus) & reg::sys::wdog_status::kExpired) != 0; }
bool FakeFpga::pwm_enabled() const { return (get(Id::kPwmCtrl) & reg::pwm::ctrl::kEnable) != 0; }

double FakeFpga::true_pitch() const {
  return sc_.pitch_rad + (sc_.tilt_step_s >= 0 && time_s() >= sc_.tilt_step_s ? sc_.tilt_step_rad : 0.0);
}

std::uint16_t FakeFpga::read(std::uint16_t addr) {
  ++reads_;
  if (addr == reg::sys::addr(reg::sys::kId)) return sc_.id;  // a wrong id is a scenario
  return regs_.read(addr);
}

void FakeFpga::write(std::uint16_t addr, std::uint16_t value) { regs_.write(addr, value); }

std::uint32_t FakeFpga::value(Id id, int port) {
  Port& p = ports_[static_cast<std::size_t>(port)];
  switch (id) {
    case Id::kSysTime: return static_cast<std::uint32_t>(now_us_ + sc_.time_origin_us);
    case Id::kSysIrqRaw: return get(Id::kSysIrqStatus);
    case Id::kTxStatus:
      return place(static_cast<unsigned>(kTxDepth - tx_fifo_.size()), reg::tx::status::kFreeMask,
                   reg::tx::status::kFreeShift) |
             bit(tx_fifo_.empty(), reg::tx::status::kEmpty);
    case Id::kEncPosition: return static_cast<std::uint32_t>(encoder_count());
    case Id::kEncIndexPosition: return static_cast<std::uint32_t>(index_position_);
    case Id::kEncPhase: return 0;
    case Id::kEncMagnitude: return 24000;
    case Id::kEncStatus: {
      namespace f = reg::enc::status;
      if (sc_.encoder_fault_s >= 0 && time_s() >= sc_.encoder_fault_s) enc_fault_ |= f::kFaultAmplitude;
      return enc_fault_ | bit(enc_fault_ & f::kFaultAmplitude, f::kAmplitudeNow) | bit(index_seen_, f::kIndexSeen);
    }
    case Id::kPwmStatus: return pwm_status_;
    case Id::kUartFrameTime: return p.frame_time;
    case Id::kUartCntChecksum: return p.checksum_count;
    case Id::kUartStatus: {
      namespace f = reg::uart::status;
      return place(static_cast<unsigned>(std::min<std::size_t>(p.rx.size(), 63)), f::kFifoCountMask,
                   f::kFifoCountShift) |
             bit(!p.rx.empty(), f::kByteValid) | bit(!p.frame_words.empty(), f::kFrameValid);
    }
    default: return 0;
  }
}

std::uint16_t FakeFpga::pop(Id id, int port) {
  Port& p = ports_[static_cast<std::size_t>(port)];
  if (id == Id::kUartRxData) {
    if (p.rx.empty()) return 0;
    const std::uint16_t w = p.rx.front();
    p.rx.pop_front();
    return w;
  }
  if (id == Id::kUartFrameData) {  // a first word's time goes to frame_time
    if (p.frame_words.empty()) return 0;
    const std::uint16_t w = p.frame_words.front();
    p.frame_words.pop_front();
    if ((w & reg::uart::frame_data::kFirst) != 0 && !p.frame_times.empty()) {
      p.frame_time = p.frame_times.front();
      p.frame_times.pop_front();
    }
    return w;
  }
  return 0;
}

void FakeFpga::push(Id id, int, std::uint16_t value) {
  if (id == Id::kSysWdogKick && value == ref::top::Watchdog::kKickValue) {
    ++kicks_;
    last_kick_us_ = now_us_;
  }
  if (id == Id::kTxData) {
    if (tx_fifo_.size() >= kTxDepth) {
      ++tx_overflows_;
      return;
    }
    if (tx_fifo_.empty()) next_tx_ = now_us_ + kTxByteUs;
    tx_fifo_.push_back(static_cast<std::uint8_t>(value));  // the register file keeps bits 7:0
  }
}

void FakeFpga::pulse(Id id, int, std::uint16_t bits) {
  if (id == Id::kEncCmd) {  // clear and fault_clear both clear index_seen (nf_encoder_interp clear_i)
    namespace f = reg::enc::cmd;
    if ((bits & (f::kClear | f::kFaultClear)) != 0) index_seen_ = false;
    if ((bits & f::kFaultClear) != 0) {
      enc_fault_ = 0;
      if (sc_.encoder_fault_s >= 0 && time_s() >= sc_.encoder_fault_s) sc_.encoder_fault_s = -1;  // a fixed wire
    }
  }
  if (id == Id::kPwmCmd && (bits & reg::pwm::cmd::kFaultClear) != 0) pwm_status_ = 0;
}

void FakeFpga::written(Id id, int, std::uint32_t) {
  // A broken bus: scratch reads back with a bit flipped.
  if (id == Id::kSysScratch && !sc_.scratch_ok) regs_.load(Id::kSysScratch, get(Id::kSysScratch) ^ 0x0100);
}

void FakeFpga::host_line_at(double t_s, const std::string& line) { host_script_.emplace(at_us(t_s), line); }

void FakeFpga::push_frame(int port, const std::vector<std::uint8_t>& bytes, std::uint32_t time_us) {
  Port& p = ports_[static_cast<std::size_t>(port)];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    namespace f = reg::uart::frame_data;
    const std::uint16_t w = static_cast<std::uint16_t>(f::kValid | place(bytes[i], f::kDataMask, f::kDataShift) |
                                                       bit(i == 0, f::kFirst) | bit(i + 1 == bytes.size(), f::kLast));
    p.frame_words.push_back(w);
  }
  p.frame_times.push_back(time_us);
}

void FakeFpga::push_frame_words(int port, const std::vector<std::uint16_t>& words, std::uint32_t time_us) {
  Port& p = ports_[static_cast<std::size_t>(port)];
  for (std::uint16_t w : words) p.frame_words.push_back(w);
  p.frame_times.push_back(time_us);
}

void FakeFpga::push_rx_bytes(int port, const std::string& bytes) {
  for (char c : bytes)
    ports_[static_cast<std::size_t>(port)].rx.push_back(
        static_cast<std::uint16_t>(reg::uart::rx_data::kValid | static_cast<std::uint8_t>(c)));
}

std::uint64_t FakeFpga::next_event_us() const {
  std::uint64_t t = std::min({next_fog_, next_incl_, next_compass_, next_gps_});
  if (!host_script_.empty()) t = std::min(t, host_script_.begin()->first);
  if (!tx_fifo_.empty()) t = std::min(t, next_tx_);
  const bool pwm_active = pwm_enabled() || (get(Id::kSysIrqEnable) & irq::kPwmPeriod) != 0;
  if (pwm_active) t = std::min(t, pwm_due());
  return t;
}

// The next period start on the 50 us grid (periods run while nobody looks: the grid is kept).
std::uint64_t FakeFpga::pwm_due() const {
  return next_pwm_ > now_us_ ? next_pwm_ : (now_us_ / kPwmPeriodUs + 1) * kPwmPeriodUs;
}

void FakeFpga::run_event(std::uint64_t t) {
  const bool pwm_active = pwm_enabled() || (get(Id::kSysIrqEnable) & irq::kPwmPeriod) != 0;
  const std::uint64_t pwm_at = pwm_due();
  t = std::max(t, now_us_);  // a host line scripted in the past arrives now
  now_us_ = t;
  if (t == next_fog_) {
    fog_frame();
    next_fog_ += 1000;
  }
  if (t == next_incl_) {
    incl_frame();
    next_incl_ += 20000;
  }
  if (t == next_compass_) {
    if (sc_.compass) {
      const double h = dsp::wrap_two_pi(sc_.heading_rad + sc_.compass_error_rad);
      push_rx_bytes(kCompass, sim::encode_compass_sentence(h, sc_.roll_rad, true_pitch()));
      raise(irq::kCompass);
    }
    next_compass_ += 125000;
  }
  if (t == next_gps_) {
    if (sc_.gps) {
      push_rx_bytes(kGps, sim::encode_gga(sc_.latitude_rad, sc_.longitude_rad, 3600.0 + time_s()));
      raise(irq::kGps);
    }
    next_gps_ += 1000000;
  }
  while (!host_script_.empty() && host_script_.begin()->first <= t) {
    push_rx_bytes(kHost, host_script_.begin()->second);
    host_script_.erase(host_script_.begin());
    raise(irq::kHost);
  }
  if (!tx_fifo_.empty() && t == next_tx_) {
    const char c = static_cast<char>(tx_fifo_.front());
    tx_fifo_.pop_front();
    tx_out_.push_back(c);
    tx_partial_.push_back(c);
    if (c == '\n') {
      tx_lines_.push_back({time_s(), tx_partial_});
      tx_partial_.clear();
    }
    if (tx_fifo_.empty())
      raise(irq::kTxEmpty);
    else
      next_tx_ = t + kTxByteUs;
  }
  if (pwm_active && t == pwm_at) {
    pwm_period();
    next_pwm_ = pwm_at + kPwmPeriodUs;
  }
  // The FPGA watchdog: expires without a kick for wdog_timeout ms (or when the scenario says).
  const bool starved = get(Id::kSysWdogTimeout) != 0 && now_us_ > last_kick_us_ + 1000ull * get(Id::kSysWdogTimeout);
  if ((starved || (sc_.watchdog_s >= 0 && time_s() >= sc_.watchdog_s)) && !wdog_raised_) {
    wdog_raised_ = true;
    regs_.raise(Id::kSysWdogStatus, reg::sys::wdog_status::kExpired);
    raise(irq::kFault);
  }
  if ((enc_fault_ != 0 || (sc_.encoder_fault_s >= 0 && time_s() >= sc_.encoder_fault_s)) && !enc_fault_raised_) {
    enc_fault_raised_ = true;
    enc_fault_ |= reg::enc::status::kFaultAmplitude;
    raise(irq::kFault);
  }
}

void FakeFpga::fog_frame() {
  const double t = time_s();
  if (sc_.fog_stop_s >= 0 && t >= sc_.fog_stop_s) return;
  ++fog_index_;
  if (sc_.fog_refuse_every > 0 && t >= sc_.fog_refuse_s &&
      fog_index_ % static_cast<unsigned long>(sc_.fog_refuse_every) == 0) {
    ++ports_[kFog].checksum_count;
    return;
  }
  const std::uint8_t counter = fog_counter_++;
  if (sc_.fog_skip_every > 0 && t >= sc_.fog_skip_s && fog_index_ % static_cast<unsigned long>(sc_.fog_skip_every) == 0)
    return;  // lost on the line: the counter shows the gap
  sim::FogFrameValues v;
  v.rate_radps =
      (1.0 + sc_.gyro_scale_factor_ppm * 1e-6) *
          dsp::model_rate(dsp::GyroAxis::Y, sc_.heading_rad, sc_.latitude_rad, dial_, true_pitch(), sc_.roll_rad) +
      sc_.gyro_bias_radps + sc_.gyro_noise_radps * normal_(rng_);
  v.counter = counter;
  if (sc_.fog_bad_status_s >= 0 && t >= sc_.fog_bad_status_s) v.status = 0x05;  // loop not locked
  const auto f = sim::encode_fog_frame(v);
  push_frame(kFog, std::vector<std::uint8_t>(f.begin(), f.end()),
             static_cast<std::uint32_t>(now_us_ + sc_.time_origin_us - 206));
  raise(irq::kFog);
}

void FakeFpga::incl_frame() {
  if (sc_.incl_stop_s >= 0 && time_s() >= sc_.incl_stop_s) return;
  sim::InclinometerFrameValues v;
  v.pitch_rad = true_pitch();
  v.roll_rad = sc_.roll_rad;
  const auto f = sim::encode_inclinometer_frame(v);
  push_frame(kIncl, std::vector<std::uint8_t>(f.begin(), f.end()),
             static_cast<std::uint32_t>(now_us_ + sc_.time_origin_us - 1042));
  raise(irq::kIncl);
}

void FakeFpga::pwm_period() {
  if ((get(Id::kSysIrqEnable) & irq::kPwmPeriod) != 0) ++pwm_irq_periods_;
  raise(irq::kPwmPeriod);
  const bool enabled = pwm_enabled() && pwm_status_ == 0;
  if (enabled && sc_.overcurrent_s >= 0 && time_s() >= sc_.overcurrent_s) {
    pwm_status_ |= reg::pwm::status::kFaultLatched;  // latched: the gates are off until a clear
    raise(irq::kFault);
    sc_.overcurrent_s = -1;
  }
  const bool jammed = sc_.jam_s >= 0 && time_s() >= sc_.jam_s;
  if (!enabled || jammed) {
    rate_ = 0;  // perfect friction with the gates off; a jam holds the dial whatever the torque
    return;
  }
  // J w' = Kt / R (V - Ke w) - b w; V from the duty with the dead time taken off.
  const auto duty = static_cast<std::int16_t>(get(Id::kPwmDuty));
  const double eff = std::max(0.0, std::abs(duty) - 0.5 * motor_.deadtime_clocks) * (duty > 0 ? 1 : -1);
  const double volts = motor_.supply_v * eff / motor_.pwm_top;
  const double dt = static_cast<double>(kPwmPeriodUs) * 1e-6;
  const double torque =
      motor_.torque_constant_nm_per_a / motor_.resistance_ohm * (volts - motor_.back_emf_v_per_radps * rate_) -
      motor_.viscous_nm_per_radps * rate_;
  rate_ += dt * torque / motor_.inertia_kgm2;
  dial_ += dt * rate_;
  if (sc_.slip_s >= 0 && time_s() >= sc_.slip_s && rate_ != 0.0) {
    slipped_ += sc_.slip_counts;
    sc_.slip_s = -1;
  }
  sample_index();
}

void FakeFpga::power_cycle(std::int32_t encoder_offset) {
  const dsp::EncoderAngle a;
  sc_.encoder_offset = static_cast<std::int32_t>(encoder_offset - std::llround(dial_ / a.count_rad()));
  slipped_ = 0;
  index_seen_ = false;
  index_position_ = 0;
  in_index_ = false;
  regs_.reset();
  pwm_status_ = enc_fault_ = 0;
  rate_ = 0;
  tx_fifo_.clear();
  for (Port& p : ports_) p = Port{};
  sample_index();
}

void FakeFpga::advance_us(std::uint64_t us) {
  const std::uint64_t end = now_us_ + us;
  for (std::uint64_t t = next_event_us(); t <= end; t = next_event_us()) run_event(t);
  now_us_ = end;
}

bool FakeFpga::wait_for_interrupt(std::uint32_t timeout_us) {
  if (irq_line()) return true;
  const std::uint64_t end = now_us_ + timeout_us;
  for (std::uint64_t t = next_event_us(); t <= end; t = next_event_us()) {
    run_event(t);
    if (irq_line()) return true;
  }
  now_us_ = end;
  return false;
}

}  // namespace nf::testing
