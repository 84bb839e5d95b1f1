// The simulated instrument: time in samples, the truth of each gyro axis per sample interval, the
// sensors' outputs appended to the log. Sample n covers [n dt, (n+1) dt) and is logged at
// t_s = n dt. Its gyro truth is the mean over the interval: the dial rate on g_z exactly (the
// dial's change over the interval / dt), the Earth-rate and base-rate projections at the
// interval's middle. During a turn that midpoint rule errs by at most about
// A sqrt(rate^4 + accel^2) dt^2 / 24 (A the horizontal Earth rate): 1.2e-6 deg/h at 1 kHz with
// the default turntable (60 deg/s, 120 deg/s^2), 100 times that at 100 Hz, far below any gyro's
// noise (tests/sim/instrument_test.cpp measures it). The dial column is the encoder's reading at
// the middle of the interval; the pitch and roll columns hold the inclinometer's latest reading
// at or before t_s.
#include "sim/instrument.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "dsp/math/earth.hpp"
#include "dsp/math/units.hpp"
#include "sim/attitude.hpp"
#include "sim/base_motion.hpp"
#include "sim/compass.hpp"
#include "sim/inclinometer.hpp"
#include "sim/random.hpp"
#include "sim/thermal.hpp"
#include "sim/turntable.hpp"

namespace nf::sim {
namespace {

// The gyro temperature is held over blocks of this many samples on a grid fixed to the start of
// the run (so splitting a dwell into two calls changes nothing), taken at the block's middle.
constexpr std::uint64_t kThermalBlock = 256;

double quantize(double v, double step) { return step > 0.0 ? step * std::round(v / step) : v; }

// A motor-driven turn as the drive recorded it: the true dial at every PWM period start, linearly
// interpolated (20 kHz against the gyro's 1 kHz), at rest at the last value after the end.
class RecordedTurn {
 public:
  RecordedTurn(std::vector<double> dial, double period_s) : dial_(std::move(dial)), period_(period_s) {}
  bool moves() const { return dial_.size() > 1; }
  double start_rad() const { return dial_.front(); }
  double total_s() const { return period_ * static_cast<double>(dial_.size() - 1); }
  double angle(double t) const {
    if (t <= 0.0) return dial_.front();
    const double x = t / period_;
    const auto k = static_cast<std::size_t>(x);
    if (k + 1 >= dial_.size()) return dial_.back();
    const double f = x - static_cast<double>(k);
    return dial_[k] + f * (dial_[k + 1] - dial_[k]);
  }

 private:
  std::vector<double> dial_;
  double period_;
};

}  // namespace

struct SimulatedInstrument::Impl {
  explicit Impl(const InstrumentConfig& c)
      : cfg(c),
        w_nav(dsp::earth_rate_nav(c.latitude_rad)),
        base(c.base, c.rate_hz, stream_seed(c.seed, stream::kBaseDisturbance)),
        inclinometer(c.inclinometer, stream_seed(c.seed, stream::kInclinometer)),
        compass(stream_seed(c.seed, stream::kCompass)) {
    assert(c.rate_hz > 0.0);
    assert(std::abs(c.latitude_rad) <= 0.5 * dsp::kPi);
    assert(std::abs(c.base.pitch_rad) < 0.5 * dsp::kPi && std::abs(c.base.roll_rad) < 0.5 * dsp::kPi);
    assert(c.thermal.tau_s > 0.0 && c.inclinometer.rate_hz > 0.0 && c.compass.noise_rad >= 0.0);
    for (dsp::GyroAxis a : dsp::kAllGyroAxes) {
      const int i = dsp::axis_index(a);
      if (!c.gyro[i]) continue;
      gyro[i].emplace(*c.gyro[i], c.rate_hz, stream_seed(c.seed, stream::kGyroAxisBase + i), c.gyro_on_s);
      truth_buffer[i].resize(kThermalBlock);
    }
    static_earth_body = earth_in_body(c.base.pitch_rad, c.base.roll_rad);
    if (c.motor) {
      MotorDriveSpec m = *c.motor;
      m.initial_dial_rad = 0.0;
      m.seed = stream_seed(c.seed, stream::kEncoderNoise);
      motor = std::make_unique<MotorDrive>(m);
    }
    take_reading_if_due();  // the reading at t = 0
  }

  Eigen::Vector3d earth_in_body(double pitch, double roll) const {
    return body_to_nav(cfg.base.heading_rad, pitch, roll).conjugate() * w_nav;
  }

  double time_of(std::uint64_t sample) const { return static_cast<double>(sample) / cfg.rate_hz; }

  // The inclinometer's latest reading at or before t_n (readings at j / rate_incl).
  void take_reading_if_due() {
    const double due = std::floor(static_cast<double>(n) * cfg.inclinometer.rate_hz / cfg.rate_hz + 1e-9);
    if (due < next_reading) return;
    const double t = due / cfg.inclinometer.rate_hz;
    held = inclinometer.read(base.pitch_at(t), base.roll_at(t));
    next_reading = due + 1.0;
  }

  // Truth of every present axis for the interval [t_n, t_n+1), the dial moving as `turn` from
  // `turn_start` (its sample index) on.
  template <class Turn>
  void truth(const Turn& turn, std::uint64_t turn_start, std::size_t k, double& dial_mid) {
    const double u0 = static_cast<double>(n - turn_start) / cfg.rate_hz;
    const double u1 = static_cast<double>(n + 1 - turn_start) / cfg.rate_hz;
    const double e0 = turn.angle(u0), e1 = turn.angle(u1);
    dial_mid = turn.angle(0.5 * (u0 + u1));
    const double dial_rate = (e1 - e0) * cfg.rate_hz;
    Eigen::Vector3d w_body = static_earth_body;
    if (!base.is_static()) {
      const BaseMotion::Interval iv = base.interval();
      w_body = earth_in_body(iv.pitch_mid, iv.roll_mid) + tilt_rate_body(iv.pitch_rate, iv.roll_rate, iv.roll_mid);
    }
    const Eigen::Vector3d w_gyro = body_to_gyro(dial_mid, w_body);
    for (int a = 0; a < 3; ++a)
      if (gyro[a]) truth_buffer[a][k] = w_gyro[a] + (a == dsp::axis_index(dsp::GyroAxis::Z) ? dial_rate : 0.0);
  }

  // Appends `count` samples with the dial following `turn` (which starts now).
  template <class Turn>
  void advance(const Turn& turn, std::size_t count, dsp::SampleLog& log) {
    const std::size_t first = log.size();
    assert(log.dial_rad.size() == first && log.pitch_rad.size() == first && log.roll_rad.size() == first);
    log.t_s.resize(first + count);
    log.dial_rad.resize(first + count);
    log.pitch_rad.resize(first + count);
    log.roll_rad.resize(first + count);
    for (int a = 0; a < 3; ++a)
      if (gyro[a]) {
        assert(log.rate_radps[a].size() == first);
        log.rate_radps[a].resize(first + count);
      }
    const std::uint64_t turn_start = n;
    const bool still = !turn.moves() && base.is_static();
    std::size_t i = 0;
    while (i < count) {
      // One thermal block (or the part of it inside this call).
      const std::uint64_t block = n / kThermalBlock;
      const std::size_t len =
          static_cast<std::size_t>(std::min<std::uint64_t>(count - i, (block + 1) * kThermalBlock - n));
      const double temp = thermal_offset_c(cfg.thermal, time_of(block * kThermalBlock + kThermalBlock / 2));
      for (std::size_t k = 0; k < len; ++k) {
        take_reading_if_due();
        double dial_mid = turn.start_rad();
        if (!still || k == 0)
          truth(turn, turn_start, k, dial_mid);
        else
          for (int a = 0; a < 3; ++a)
            if (gyro[a]) truth_buffer[a][k] = truth_buffer[a][0];
        const std::size_t j = first + i + k;
        log.t_s[j] = time_of(n);
        log.dial_rad[j] = quantize(dial_mid, cfg.turntable.encoder_resolution_rad);
        log.pitch_rad[j] = held[0];
        log.roll_rad[j] = held[1];
        base.advance();
        ++n;
      }
      for (int a = 0; a < 3; ++a)
        if (gyro[a]) gyro[a]->generate(truth_buffer[a].data(), temp, log.rate_radps[a].data() + first + i, len);
      i += len;
    }
    dial = turn.angle(time_of(n - turn_start));
  }

  // A motor-driven turn: the drive steps until the loop settles or faults (then until the dial is
  // at rest), recording the true dial at each period start.
  RecordedTurn drive_turn(double target) {
    MotorDrive& d = *motor;
    std::vector<double> track{d.plant().dial_rad()};
    d.loop().turn_to(target);
    const auto max_periods = static_cast<std::uint64_t>(10.0 / d.period_s());
    bool done = false;
    for (std::uint64_t i = 0; i < max_periods && !done; ++i) {
      d.step();
      track.push_back(d.plant().dial_rad());
      const dsp::LoopState st = d.loop().status().state;
      done = (st == dsp::LoopState::kHolding || st == dsp::LoopState::kFault) && d.plant().at_rest() &&
             d.plant().current_a() == 0.0;
    }
    return RecordedTurn(std::move(track), d.period_s());
  }

  InstrumentConfig cfg;
  std::unique_ptr<MotorDrive> motor;
  Eigen::Vector3d w_nav;
  Eigen::Vector3d static_earth_body;
  std::array<std::optional<GyroModel>, 3> gyro;
  BaseMotion base;
  Inclinometer inclinometer;
  NormalStream compass;
  std::uint64_t n = 0;  // samples so far: the next sample covers [t_n, t_n+1)
  double dial = 0.0;    // true dial angle at t_n
  double next_reading = 0.0;
  std::array<double, 2> held{0.0, 0.0};
  std::array<std::vector<double>, 3> truth_buffer;
};

SimulatedInstrument::SimulatedInstrument(const InstrumentConfig& config) : impl_(std::make_unique<Impl>(config)) {}
SimulatedInstrument::~SimulatedInstrument() = default;
SimulatedInstrument::SimulatedInstrument(SimulatedInstrument&&) noexcept = default;
SimulatedInstrument& SimulatedInstrument::operator=(SimulatedInstrument&&) noexcept = default;

double SimulatedInstrument::read_compass_rad() {
  return compass_reading_rad(impl_->cfg.compass, impl_->cfg.base.heading_rad, impl_->compass);
}

void SimulatedInstrument::turn_to(double target_dial_rad, dsp::SampleLog& log) {
  if (impl_->motor) {
    const RecordedTurn turn = impl_->drive_turn(target_dial_rad);
    if (!turn.moves()) return;
    auto count = static_cast<std::size_t>(std::ceil(turn.total_s() * impl_->cfg.rate_hz - 1e-9));
    if (static_cast<double>(count) / impl_->cfg.rate_hz < turn.total_s()) ++count;
    impl_->advance(turn, count, log);
    return;
  }
  const TurnProfile turn(impl_->dial, target_dial_rad, impl_->cfg.turntable);
  if (!turn.moves()) return;
  // Enough samples to cover the whole turn, so that the dial ends exactly on the target (the
  // profile is the target from total_s() on); the epsilon only avoids an extra sample when
  // total_s() * rate_hz is an integer up to rounding, and the check restores it if it was not.
  auto count = static_cast<std::size_t>(std::ceil(turn.total_s() * impl_->cfg.rate_hz - 1e-9));
  if (static_cast<double>(count) / impl_->cfg.rate_hz < turn.total_s()) ++count;
  impl_->advance(turn, count, log);
}

void SimulatedInstrument::dwell(double dwell_s, dsp::SampleLog& log) {
  assert(dwell_s >= 0.0);
  const TurnProfile rest(impl_->dial, impl_->dial, impl_->cfg.turntable);
  impl_->advance(rest, static_cast<std::size_t>(std::llround(dwell_s * impl_->cfg.rate_hz)), log);
}

double SimulatedInstrument::time_s() const { return impl_->time_of(impl_->n); }
double SimulatedInstrument::true_dial_rad() const { return impl_->dial; }
double SimulatedInstrument::true_heading_rad() const { return dsp::wrap_two_pi(impl_->cfg.base.heading_rad); }
const InstrumentConfig& SimulatedInstrument::config() const { return impl_->cfg; }
const MotorDrive* SimulatedInstrument::motor_drive() const { return impl_->motor.get(); }

double SimulatedInstrument::true_pitch_rad() const { return impl_->base.pitch_at(time_s()); }
double SimulatedInstrument::true_roll_rad() const { return impl_->base.roll_at(time_s()); }

}  // namespace nf::sim
