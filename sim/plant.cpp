// The plant: the gyro truth per sample interval as SimulatedInstrument computes it (the Earth rate
// through the tilted base at the interval's middle, the base's own rate as the rotation over the
// interval, the dial's rate on g_z), the sensors' transmissions, the motor through the bridge.
#include "sim/plant.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <boost/random/mersenne_twister.hpp>

#include "dsp/math/earth.hpp"
#include "dsp/math/units.hpp"
#include "sim/attitude.hpp"
#include "sim/base_motion.hpp"
#include "sim/compass.hpp"
#include "sim/inclinometer.hpp"
#include "sim/random.hpp"
#include "sim/sensor_frames.hpp"
#include "sim/thermal.hpp"

namespace nf::sim {
namespace {

// As SimulatedInstrument: the gyro temperature held over blocks of this many samples.
constexpr std::uint64_t kThermalBlock = 256;
constexpr double kCompassBaud = 19200.0;
constexpr double kGpsBaud = 9600.0;

// 0 before the ramp, 1 after it, a raised cosine between.
double ramp(double t, double t0, double rise) {
  if (t <= t0) return 0.0;
  if (rise <= 0.0 || t >= t0 + rise) return 1.0;
  return 0.5 * (1.0 - std::cos(dsp::kPi * (t - t0) / rise));
}

struct Attitude {
  double heading, pitch, roll;
};

}  // namespace

struct Plant::MotorSnapshot {
  MotorPlant motor;
  double time;
  bool jam_applied;
  bool drag_applied;
};

struct Plant::Impl {
  explicit Impl(const PlantConfig& c)
      : cfg(c),
        w_nav(dsp::earth_rate_nav(c.latitude_rad)),
        dt(1.0 / c.fog_rate_hz),
        base(c.base, c.fog_rate_hz, stream_seed(c.seed, stream::kBaseDisturbance)),
        gyro(c.gyro, c.fog_rate_hz, stream_seed(c.seed, stream::kGyroAxisBase + dsp::axis_index(c.gyro_axis)),
             c.gyro_on_s),
        inclinometer(c.inclinometer, stream_seed(c.seed, stream::kInclinometer)),
        compass(stream_seed(c.seed, stream::kCompass)),
        motor(c.motor, c.initial_dial_rad),
        encoder(c.encoder, stream_seed(c.seed, stream::kEncoderNoise)),
        drop(stream_seed(c.seed, stream::kFogDrop)) {
    assert(c.fog_rate_hz > 0.0 && c.inclinometer.rate_hz > 0.0 && c.compass_rate_hz > 0.0);
    assert(c.inclinometer_latency_s >= dt);
    history.push_back({0.0, c.initial_dial_rad});
    sensitive = sensitive_axis_in_gyro(c.fog_mounting, c.gyro_axis);
    static_earth_body = earth_in_body(c.base.heading_rad, c.base.pitch_rad, c.base.roll_rad);
  }

  Eigen::Vector3d earth_in_body(double heading, double pitch, double roll) const {
    return body_to_nav(heading, pitch, roll).conjugate() * w_nav;
  }

  Attitude bump_at(double t) const {
    if (!cfg.faults.bump) return {0, 0, 0};
    const BaseBump& b = *cfg.faults.bump;
    double f = ramp(t, b.t_s, b.rise_s);
    if (b.duration_s > 0.0) f -= ramp(t, b.t_s + b.duration_s, b.rise_s);
    return {f * b.heading_rad, f * b.pitch_rad, f * b.roll_rad};
  }
  bool bump_moving(double t0, double t1) const {
    if (!cfg.faults.bump) return false;
    const BaseBump& b = *cfg.faults.bump;
    auto overlaps = [&](double s) { return t1 > s && t0 < s + b.rise_s; };
    return overlaps(b.t_s) || (b.duration_s > 0.0 && overlaps(b.t_s + b.duration_s));
  }
  bool bumped(double t) const { return cfg.faults.bump && t > cfg.faults.bump->t_s; }

  // ---- dial history
  double dial_at(double t) const {
    if (t >= history.back().t) return history.back().dial;
    if (t <= history.front().t) return history.front().dial;
    auto it = std::upper_bound(history.begin(), history.end(), t, [](double x, const Point& p) { return x < p.t; });
    const Point& b = *it;
    const Point& a = *(it - 1);
    return a.dial + (b.dial - a.dial) * (t - a.t) / (b.t - a.t);
  }
  void record(double t) {
    if (t > history.back().t) history.push_back({t, motor.dial_rad()});
    // Keep what the oldest unmade gyro sample needs (and the ADC, which samples at or after the
    // current period's start).
    const double keep = std::min(static_cast<double>(n) * dt, t - 1e-3);
    while (history.size() > 2 && history[1].t <= keep) history.pop_front();
  }
  void apply_jam() {
    if (!jam_applied && cfg.faults.dial_jammed_s && motor_time >= *cfg.faults.dial_jammed_s) {
      motor.set_jammed(true);
      jam_applied = true;
    }
    if (!drag_applied && cfg.faults.dial_drag_s && motor_time >= *cfg.faults.dial_drag_s) {
      motor.add_drag(cfg.faults.dial_drag_nm_per_radps);
      drag_applied = true;
    }
  }

  // ---- samples
  void take_reading_if_due() {
    const double due = std::floor(static_cast<double>(n) * cfg.inclinometer.rate_hz / cfg.fog_rate_hz + 1e-9);
    if (due < next_reading) return;
    const double t = due / cfg.inclinometer.rate_hz;
    const Attitude b = bump_at(t);
    const std::array<double, 2> r = inclinometer.read(base.pitch_at(t) + b.pitch, base.roll_at(t) + b.roll);
    readings.push_back({static_cast<std::uint64_t>(due), r});
    next_reading = due + 1.0;
  }

  // Sample n: the truth over [t_n, t_n+1), then the error model.
  void make_sample() {
    const double t0 = static_cast<double>(n) * dt, t1 = t0 + dt, tm = t0 + 0.5 * dt;
    const double e0 = dial_at(t0), e1 = dial_at(t1), em = dial_at(tm);
    Eigen::Vector3d w_body = static_earth_body;
    const bool moving_base = !base.is_static() || bump_moving(t0, t1);
    if (moving_base || bumped(t0)) {
      const BaseMotion::Interval iv = base.interval();
      const Attitude bm = bump_at(tm), b0 = bump_at(t0), b1 = bump_at(t1);
      const double h = cfg.base.heading_rad;
      w_body = earth_in_body(h + bm.heading, iv.pitch_mid + bm.pitch, iv.roll_mid + bm.roll);
      if (moving_base) {
        // The base's rotation over the interval (mean body rate): from the tilt at both ends.
        const double p0 = iv.pitch_mid - 0.5 * iv.pitch_rate * dt, p1 = iv.pitch_mid + 0.5 * iv.pitch_rate * dt;
        const double r0 = iv.roll_mid - 0.5 * iv.roll_rate * dt, r1 = iv.roll_mid + 0.5 * iv.roll_rate * dt;
        const Eigen::Quaterniond q0 = body_to_nav(h + b0.heading, p0 + b0.pitch, r0 + b0.roll);
        const Eigen::Quaterniond q1 = body_to_nav(h + b1.heading, p1 + b1.pitch, r1 + b1.roll);
        Eigen::Quaterniond rel = q0.conjugate() * q1;
        if (rel.w() < 0) rel.coeffs() = -rel.coeffs();
        const double s = rel.vec().norm();
        const double angle = 2.0 * std::atan2(s, rel.w());
        if (s > 0) w_body += rel.vec() * (angle / s / dt);
      }
    }
    // The sensitive axis as mounted (sim/unit_mounting.hpp); its g_z part also sees the dial's rate.
    double truth = sensitive.dot(body_to_gyro(em, w_body)) + sensitive.z() * (e1 - e0) / dt;
    const std::uint64_t block = n / kThermalBlock;
    if (block != temp_block || n == 0) {
      temp_block = block;
      temp_c = thermal_offset_c(cfg.thermal, static_cast<double>(block * kThermalBlock + kThermalBlock / 2) * dt);
    }
    last_truth = truth;
    fog.push_back({n, gyro.sample(truth, temp_c), temp_c});
    base.advance();
    ++n;
  }
  // Makes the samples before `target` and the inclinometer reading due at `target`.
  void advance_samples(std::uint64_t target) {
    while (n < target) {
      take_reading_if_due();
      make_sample();
    }
    take_reading_if_due();
  }

  Transmission take_fog() {
    const std::uint64_t k = fog_taken++;
    advance_samples(k + 1);
    assert(!fog.empty() && fog.front().n == k);
    const FogValue v = fog.front();
    fog.pop_front();
    Transmission tr;
    tr.start_s = static_cast<double>(k + 1) * dt + cfg.fog_latency_s;
    tr.baud = ref::kFogProfile.baud;
    FogFrameValues f;
    f.rate_radps = v.rate;
    f.t1_c = f.t2_c = cfg.fog_reference_c + v.temp_c;
    f.t_circuit_c = f.t1_c + cfg.fog_circuit_offset_c;
    const PlantFaults& pf = cfg.faults;
    if (pf.gyro_status_bad_s && tr.start_s >= *pf.gyro_status_bad_s) f.status = pf.gyro_bad_status;
    f.counter = static_cast<std::uint8_t>(k);
    const auto bytes = encode_fog_frame(f);
    tr.bytes.assign(bytes.begin(), bytes.end());
    if (pf.fog_drop_probability > 0.0 && tr.start_s >= pf.fog_drop_from_s) {
      const double u = static_cast<double>(drop() >> 11) * 0x1.0p-53;
      if (u < pf.fog_drop_probability) tr.sent = false;
    }
    if (pf.gyro_frames_stop_s && tr.start_s >= *pf.gyro_frames_stop_s) tr.sent = false;
    return tr;
  }

  double incl_start(std::uint64_t j) const {
    return static_cast<double>(j) / cfg.inclinometer.rate_hz + cfg.inclinometer_latency_s;
  }
  Transmission take_inclinometer() {
    const std::uint64_t j = incl_taken++;
    advance_samples(static_cast<std::uint64_t>(
        std::ceil(static_cast<double>(j) * cfg.fog_rate_hz / cfg.inclinometer.rate_hz - 1e-9)));
    while (!readings.empty() && readings.front().j < j) readings.pop_front();
    assert(!readings.empty() && readings.front().j == j);
    const std::array<double, 2> r = readings.front().value;
    readings.pop_front();
    Transmission tr;
    tr.start_s = incl_start(j);
    tr.baud = ref::kInclinometerProfile.baud;
    InclinometerFrameValues f;
    f.pitch_rad = r[0];
    f.roll_rad = r[1];
    const auto bytes = encode_inclinometer_frame(f);
    tr.bytes.assign(bytes.begin(), bytes.end());
    if (cfg.faults.inclinometer_silent_s && tr.start_s >= *cfg.faults.inclinometer_silent_s) tr.sent = false;
    return tr;
  }

  double compass_start(std::uint64_t m) const {
    return static_cast<double>(m) / cfg.compass_rate_hz + cfg.compass_phase_s;
  }
  Transmission take_compass() {
    const std::uint64_t m = compass_taken++;
    Transmission tr;
    tr.start_s = compass_start(m);
    tr.baud = kCompassBaud;
    const Attitude b = bump_at(tr.start_s);
    const double heading = compass_reading_rad(cfg.compass, cfg.base.heading_rad + b.heading, compass);
    const std::string s = encode_compass_sentence(heading, cfg.base.roll_rad + b.roll, cfg.base.pitch_rad + b.pitch);
    tr.bytes.assign(s.begin(), s.end());
    return tr;
  }

  double gps_start(std::uint64_t s) const { return static_cast<double>(s) + cfg.gps_phase_s; }
  Transmission take_gps() {
    const std::uint64_t s = gps_taken++;
    Transmission tr;
    tr.start_s = gps_start(s);
    tr.baud = kGpsBaud;
    const bool fix = !cfg.faults.gps_never_fixes && tr.start_s >= cfg.gps_first_fix_s;
    const GpsReceiverSpec& rx = cfg.gps_receiver;
    const bool converging = rx.converging_quality != 0 && tr.start_s < cfg.gps_first_fix_s + rx.converging_s;
    const int quality = !fix ? 0 : converging ? rx.converging_quality : rx.fix_quality;
    const double utc = cfg.gps_utc_start_s + static_cast<double>(s);
    std::string text = encode_gga(rx, cfg.latitude_rad, cfg.longitude_rad, utc, quality, cfg.altitude_m);
    if (rx.sends_rmc) text += encode_rmc(rx, cfg.latitude_rad, cfg.longitude_rad, utc, quality);
    tr.bytes.assign(text.begin(), text.end());
    return tr;
  }

  struct Point {
    double t, dial;
  };
  struct FogValue {
    std::uint64_t n;
    double rate, temp_c;
  };
  struct Reading {
    std::uint64_t j;
    std::array<double, 2> value;
  };

  // ---- encoder glitch: the phantom dial offset (rad) added to the signals' angle at t
  double glitch_shift(double t) {
    const PlantFaults& f = cfg.faults;
    if (!f.encoder_glitch_s || t < *f.encoder_glitch_s) return 0.0;
    if (!glitch_start && std::abs(motor.rate_radps()) > kGlitchMinRateRadps) glitch_start = t;
    const double ramp_s = std::abs(f.encoder_glitch_periods) * f.encoder_glitch_ramp_s_per_period;
    if (!glitch_start || t >= *glitch_start + ramp_s) return 0.0;  // whole periods: the same signals
    const double period_rad = dsp::kTwoPi / cfg.encoder.lines_per_rev;
    return f.encoder_glitch_periods * period_rad * (t - *glitch_start) / ramp_s;
  }
  static constexpr double kGlitchMinRateRadps = 0.01745;  // 1 deg/s: the motor is driven

  PlantConfig cfg;
  Eigen::Vector3d sensitive;
  std::optional<double> glitch_start;
  Eigen::Vector3d w_nav, static_earth_body;
  double dt;
  BaseMotion base;
  GyroModel gyro;
  Inclinometer inclinometer;
  NormalStream compass;
  MotorPlant motor;
  EncoderSignal encoder;
  boost::random::mt19937_64 drop;
  double motor_time = 0.0;
  bool jam_applied = false;
  bool drag_applied = false;
  std::deque<Point> history;
  std::uint64_t n = 0;  // gyro samples made
  double next_reading = 0.0;
  std::uint64_t temp_block = 0;
  double temp_c = 0.0, last_truth = 0.0;
  std::deque<FogValue> fog;
  std::deque<Reading> readings;
  std::uint64_t fog_taken = 0, incl_taken = 0, compass_taken = 0, gps_taken = 0;
};

Plant::Plant(const PlantConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Plant::~Plant() = default;
Plant::Plant(Plant&&) noexcept = default;
Plant& Plant::operator=(Plant&&) noexcept = default;

const PlantConfig& Plant::config() const { return impl_->cfg; }
double Plant::motor_time_s() const { return impl_->motor_time; }

BridgePeriod Plant::pwm_period(ref::pwm::PwmPeriod& pwm, std::int16_t duty, std::uint16_t top, std::uint8_t deadtime,
                               std::uint32_t off_from, bool fault_latched, const BridgeTiming& timing) {
  Impl& m = *impl_;
  m.apply_jam();
  if (m.history.back().t < m.motor_time) m.history.push_back({m.motor_time, m.motor.dial_rad()});
  BridgePeriod r;
  const std::uint32_t clocks = 2u * std::max<std::uint32_t>(top, ref::pwm::Traits::kMinTop);
  if (off_from == 0 && m.motor.at_rest() && m.motor.current_a() == 0.0) {
    // Gates off for the whole period and nothing moves: only the legs' dead-time counters advance.
    r.pattern = pwm.run(duty, top, deadtime, 0);
    r.off_from = 0;
  } else {
    r = run_bridge_period(m.motor, pwm, duty, top, deadtime, off_from, fault_latched, timing);
  }
  m.motor_time += static_cast<double>(clocks) / timing.clock_hz;
  m.record(m.motor_time);
  return r;
}

void Plant::rest_until(double t_s) {
  Impl& m = *impl_;
  m.apply_jam();
  if (!motor_at_rest()) {
    if (m.history.back().t < m.motor_time) m.history.push_back({m.motor_time, m.motor.dial_rad()});
    // Coast with every gate off, in 50-us steps, until at rest.
    constexpr double kStep = 50e-6;
    BridgeWindow off{};
    off.clocks = 5000;
    off.a.off = off.b.off = 5000;
    while (m.motor_time < t_s && !motor_at_rest()) {
      const double h = std::min(kStep, t_s - m.motor_time);
      m.motor.advance(off, h, 2);
      m.motor_time += h;
      m.record(m.motor_time);
    }
  }
  m.motor_time = std::max(m.motor_time, t_s);
  m.record(m.motor_time);
}

void Plant::drive(const BridgeWindow& window, double until_s) {
  Impl& m = *impl_;
  if (until_s <= m.motor_time) return;
  m.apply_jam();
  if (m.history.back().t < m.motor_time) m.history.push_back({m.motor_time, m.motor.dial_rad()});
  const bool gates_off = window.a.high == 0 && window.a.low == 0 && window.b.high == 0 && window.b.low == 0;
  if (window.clocks > 0 && !(gates_off && motor_at_rest())) {
    // Substeps of at most 5 us, as sim/motor_drive integrates a 50-us PWM period in ten.
    const double seconds = until_s - m.motor_time;
    m.motor.advance(window, seconds, std::max(1, static_cast<int>(std::ceil(seconds / 5e-6))));
  }
  m.motor_time = until_s;
  m.record(m.motor_time);
}

bool Plant::motor_at_rest() const { return impl_->motor.at_rest() && impl_->motor.current_a() == 0.0; }
bool Plant::over_current() const { return impl_->motor.over_current(); }

std::shared_ptr<const Plant::MotorSnapshot> Plant::snapshot() const {
  return std::make_shared<MotorSnapshot>(
      MotorSnapshot{impl_->motor, impl_->motor_time, impl_->jam_applied, impl_->drag_applied});
}
void Plant::restore(const MotorSnapshot& s) {
  impl_->motor = s.motor;
  impl_->motor_time = s.time;
  impl_->jam_applied = s.jam_applied;
  impl_->drag_applied = s.drag_applied;
  while (impl_->history.size() > 1 && impl_->history.back().t > s.time) impl_->history.pop_back();
}

double Plant::dial_at(double t_s) const { return impl_->dial_at(t_s); }
double Plant::dial_rad() const { return impl_->motor.dial_rad(); }
double Plant::dial_rate_radps() const { return impl_->motor.rate_radps(); }
double Plant::current_a() const { return impl_->motor.current_a(); }

EncoderSample Plant::encoder_sample(double t_s) {
  const double dial = impl_->dial_at(t_s);
  EncoderSample s = impl_->encoder.sample(dial + impl_->glitch_shift(t_s));
  const PlantFaults& f = impl_->cfg.faults;
  s.index = !f.encoder_no_index && impl_->encoder.index_at(dial);
  if (f.encoder_open_s && t_s >= *f.encoder_open_s && f.encoder_break != EncoderBreak::kNone) {
    s.sin = 0;
    if (f.encoder_break == EncoderBreak::kBothOpen) s.cos = 0;
  }
  return s;
}

bool Plant::encoder_index(double t_s) const {
  return !impl_->cfg.faults.encoder_no_index && impl_->encoder.index_at(impl_->dial_at(t_s));
}
std::optional<double> Plant::encoder_glitch_began_s() const { return impl_->glitch_start; }

void apply_mounting(const UnitMounting& m, PlantConfig& c) {
  c.encoder.index_dial_rad = m.index_offset_rad;
  c.fog_mounting = m.fog;
  c.gyro.scale_factor_ppm = m.fog_scale_factor_ppm;
}

double initial_dial_from_seed(std::uint64_t seed) {
  boost::random::mt19937_64 engine(stream_seed(seed, stream::kInitialDial));
  return static_cast<double>(engine() >> 11) * 0x1.0p-53 * dsp::kTwoPi;
}

double Plant::next_start_s(SensorPort port) const {
  const Impl& m = *impl_;
  switch (port) {
    case SensorPort::kFog: return static_cast<double>(m.fog_taken + 1) * m.dt + m.cfg.fog_latency_s;
    case SensorPort::kInclinometer: return m.incl_start(m.incl_taken);
    case SensorPort::kCompass: return m.compass_start(m.compass_taken);
    case SensorPort::kGps: return m.gps_start(m.gps_taken);
  }
  return 1e300;
}

Transmission Plant::take(SensorPort port) {
  // The FPGA model takes it at its start rounded to the clock: up to half a clock early.
  assert(next_start_s(port) <= impl_->motor_time + 1e-8);
  switch (port) {
    case SensorPort::kFog: return impl_->take_fog();
    case SensorPort::kInclinometer: return impl_->take_inclinometer();
    case SensorPort::kCompass: return impl_->take_compass();
    case SensorPort::kGps: return impl_->take_gps();
  }
  return {};
}

double Plant::true_heading_rad(double t_s) const {
  return dsp::wrap_two_pi(impl_->cfg.base.heading_rad + impl_->bump_at(t_s).heading);
}
std::uint64_t Plant::fog_samples() const { return impl_->n; }

std::vector<double> Plant::fault_times() const {
  std::vector<double> t;
  if (impl_->cfg.faults.encoder_open_s) t.push_back(*impl_->cfg.faults.encoder_open_s);
  if (impl_->cfg.faults.dial_jammed_s) t.push_back(*impl_->cfg.faults.dial_jammed_s);
  if (impl_->cfg.faults.dial_drag_s) t.push_back(*impl_->cfg.faults.dial_drag_s);
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace nf::sim
