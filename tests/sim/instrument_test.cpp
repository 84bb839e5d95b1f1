// SimulatedInstrument: the truth it feeds its sensors against the solver's model, turns, base
// disturbances, the inclinometer and compass columns, determinism (fixed seeds throughout).
#include "sim/instrument.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "dsp/math/earth.hpp"
#include "dsp/math/units.hpp"
#include "dsp/northfinding/general_solver.hpp"
#include "sim/turntable.hpp"
#include "tests/sim/allan_estimate.hpp"

namespace nf::sim {
namespace {

using dsp::deg_to_rad;
using dsp::GyroAxis;
using dsp::kEarthRateRadps;

constexpr int kX = dsp::axis_index(GyroAxis::X);
constexpr int kY = dsp::axis_index(GyroAxis::Y);
constexpr int kZ = dsp::axis_index(GyroAxis::Z);

// Every sensor perfect: noise-free gyros on all three axes, inclinometer and compass exact.
InstrumentConfig perfect(double latitude, double heading, double pitch, double roll, double rate_hz = 200.0) {
  InstrumentConfig c;
  c.latitude_rad = latitude;
  c.base.heading_rad = heading;
  c.base.pitch_rad = pitch;
  c.base.roll_rad = roll;
  for (auto& g : c.gyro) g = GyroSpec{};
  c.inclinometer.resolution_rad = 0.0;
  c.compass.noise_rad = 0.0;
  c.compass.bias_rad = 0.0;
  c.rate_hz = rate_hz;
  return c;
}

// Mean of samples [first, last) of one column.
double mean(const std::vector<double>& v, std::size_t first, std::size_t last) {
  double s = 0.0;
  for (std::size_t i = first; i < last; ++i) s += v[i];
  return s / static_cast<double>(last - first);
}

TEST(Instrument, NoiseFreeDwellMeansEqualTheSolversModel) {
  struct Case {
    double lat_deg, heading_deg, pitch_deg, roll_deg;
  };
  const Case cases[] = {{39.1, 0.0, 4.0, -3.0},     {39.1, 2.3 / 60.0, 4.0, -3.0}, {0.0, 90.0, 0.0, 0.0},
                        {-33.9, 217.0, -11.0, 8.5}, {60.0, 359.5, 14.0, 14.0},     {89.0, 123.0, -2.0, 0.5}};
  const double dials_deg[] = {0.0, 44.9913, 90.0, 179.9842, 270.9903, -135.0, 400.0};
  for (const Case& k : cases) {
    SCOPED_TRACE(::testing::Message() << "lat " << k.lat_deg << " heading " << k.heading_deg << " pitch " << k.pitch_deg
                                      << " roll " << k.roll_deg);
    const double lat = deg_to_rad(k.lat_deg), heading = deg_to_rad(k.heading_deg);
    const double pitch = deg_to_rad(k.pitch_deg), roll = deg_to_rad(k.roll_deg);
    SimulatedInstrument inst(perfect(lat, heading, pitch, roll));
    for (double dial_deg : dials_deg) {
      SCOPED_TRACE(dial_deg);
      const double dial = deg_to_rad(dial_deg);
      dsp::SampleLog log;
      inst.turn_to(dial, log);
      EXPECT_EQ(inst.true_dial_rad(), dial);
      const std::size_t first = log.size();
      inst.dwell(2.0, log);
      ASSERT_EQ(log.size() - first, 400u);
      for (GyroAxis axis : dsp::kAllGyroAxes) {
        const int a = dsp::axis_index(axis);
        const double model = dsp::model_rate(axis, heading, lat, dial, pitch, roll);
        EXPECT_NEAR(mean(log.rate_radps[a], first, log.size()), model, 1e-12 * kEarthRateRadps) << "axis " << a;
        EXPECT_NEAR(log.rate_radps[a].back(), model, 1e-12 * kEarthRateRadps) << "axis " << a;
      }
      EXPECT_EQ(log.dial_rad.back(), dial);
      EXPECT_EQ(log.pitch_rad.back(), pitch);
      EXPECT_EQ(log.roll_rad.back(), roll);
    }
  }
}

TEST(Instrument, DwellSamplesAreTimedAtTheGyroRate) {
  SimulatedInstrument inst(perfect(deg_to_rad(39.1), 0.0, 0.0, 0.0, 1000.0));
  dsp::SampleLog log;
  inst.dwell(1.5, log);
  inst.dwell(0.25, log);
  ASSERT_EQ(log.size(), 1750u);
  for (std::size_t i = 0; i < log.size(); ++i) ASSERT_EQ(log.t_s[i], static_cast<double>(i) / 1000.0);
  EXPECT_DOUBLE_EQ(inst.time_s(), 1.75);
  inst.dwell(0.0, log);
  EXPECT_EQ(log.size(), 1750u);
}

TEST(Instrument, TurnIsLoggedItsRateIntegratesToTheAngleAndItEndsOnTheTarget) {
  const double lat = deg_to_rad(39.1), heading = deg_to_rad(30.0), pitch = deg_to_rad(4.0), roll = deg_to_rad(-3.0);
  const InstrumentConfig cfg = perfect(lat, heading, pitch, roll, 1000.0);
  SimulatedInstrument inst(cfg);
  const double earth_z = dsp::model_rate(GyroAxis::Z, heading, lat, 0.0, pitch, roll);  // b_z: any dial
  double dial = 0.0;
  for (double target_deg : {45.0, 225.0, 225.0 - 0.5, 45.0, -90.0}) {
    SCOPED_TRACE(target_deg);
    const double target = deg_to_rad(target_deg);
    const TurnProfile profile(dial, target, cfg.turntable);
    dsp::SampleLog log;
    const double t0 = inst.time_s();
    inst.turn_to(target, log);
    // Finite time: the samples of the whole profile, the ring-down included.
    const std::size_t n = log.size();
    EXPECT_EQ(n, static_cast<std::size_t>(std::ceil(profile.total_s() * cfg.rate_hz - 1e-9)));
    EXPECT_GT(profile.move_s(), std::abs(target - dial) / cfg.turntable.max_rate_radps);
    EXPECT_NEAR(inst.time_s() - t0, static_cast<double>(n) / cfg.rate_hz, 1e-9);
    // The dial ends exactly on the target (the ring-down is followed below kSettledRad).
    EXPECT_EQ(inst.true_dial_rad(), target);
    EXPECT_NEAR(log.dial_rad.back(), target, kSettledRad);
    // g_z sees the dial rate on top of the Earth rate: its integral is the angle turned.
    double angle = 0.0, peak = 0.0;
    for (double w : log.rate_radps[kZ]) {
      angle += (w - earth_z) / cfg.rate_hz;
      peak = std::max(peak, std::abs(w - earth_z));
    }
    EXPECT_NEAR(angle, target - dial, 1e-12);
    // (A sample's mean rate is within accel dt of the profile's peak.)
    EXPECT_LE(peak, profile.peak_rate_radps() * (1.0 + 1e-12));
    EXPECT_GE(peak, profile.peak_rate_radps() - cfg.turntable.accel_radps2 / cfg.rate_hz);
    // The logged dial is the profile at the sample's middle; it passes the target by the overshoot.
    for (std::size_t i = 0; i < n; i += 97)
      ASSERT_NEAR(log.dial_rad[i], profile.angle((static_cast<double>(i) + 0.5) / cfg.rate_hz), 1e-13) << i;
    double beyond = 0.0;
    for (double d : log.dial_rad) beyond = std::max(beyond, (d - target) * (target > dial ? 1.0 : -1.0));
    // (Within half a sample of the stop the dial is within accel (dt/2)^2 / 2 of it.)
    EXPECT_LE(beyond, cfg.turntable.settle_amplitude_rad + 1e-12);
    const double half_sample_drop = cfg.turntable.accel_radps2 / (8.0 * cfg.rate_hz * cfg.rate_hz);
    EXPECT_GE(beyond, cfg.turntable.settle_amplitude_rad - half_sample_drop);
    // The horizontal axis g_y sees the Earth rate at the moving dial: the sample's mean (here by
    // a 16-point midpoint rule over the interval, 256 times more accurate than one point) within
    // the one-point rule's error A sqrt(rate^4 + accel^2) dt^2 / 24 = 1.2e-6 deg/h at 1 kHz (the
    // bound in instrument.cpp).
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double exact = 0.0;
      for (int j = 0; j < 16; ++j) {
        const double u = (static_cast<double>(i) + (j + 0.5) / 16.0) / cfg.rate_hz;
        exact += dsp::model_rate(GyroAxis::Y, heading, lat, profile.angle(u), pitch, roll) / 16.0;
      }
      worst = std::max(worst, std::abs(log.rate_radps[kY][i] - exact));
    }
    EXPECT_LT(dsp::radps_to_dph(worst), 2e-6);
    dial = target;
  }
}

TEST(Instrument, TurnToTheCurrentDialDoesNothing) {
  SimulatedInstrument inst(perfect(0.5, 0.0, 0.0, 0.0));
  dsp::SampleLog log;
  inst.turn_to(0.0, log);
  EXPECT_EQ(log.size(), 0u);
  EXPECT_EQ(inst.time_s(), 0.0);
}

// A run with every error source on, for the determinism tests.
InstrumentConfig noisy(std::uint64_t seed) {
  InstrumentConfig c;
  c.latitude_rad = deg_to_rad(39.1);
  c.base.heading_rad = deg_to_rad(12.0);
  c.base.pitch_rad = deg_to_rad(4.0);
  c.base.roll_rad = deg_to_rad(-3.0);
  c.base.sway_amplitude_rad = 1e-5;
  c.base.sway_frequency_hz = 0.7;
  c.base.jitter_rad = 2e-6;
  c.base.jitter_tau_s = 0.2;
  c.gyro[kX] = gyro_preset("tactical");
  c.gyro[kY] = gyro_preset("f120h-m");
  c.inclinometer.noise_rad = deg_to_rad(0.001);
  c.thermal.initial_offset_c = -8.0;
  c.thermal.final_offset_c = 2.0;
  c.thermal.tau_s = 30.0;
  c.turntable.encoder_resolution_rad = dsp::kTwoPi / (1 << 20);
  c.rate_hz = 1000.0;
  c.seed = seed;
  return c;
}

struct RunLog {
  double compass;
  dsp::SampleLog log;
};

RunLog workflow(const InstrumentConfig& c, bool split_dwells) {
  SimulatedInstrument inst(c);
  RunLog r;
  r.compass = inst.read_compass_rad();
  for (double dial : {deg_to_rad(45.0), deg_to_rad(225.0)}) {
    inst.turn_to(dial, r.log);
    if (split_dwells) {
      inst.dwell(1.234, r.log);
      inst.dwell(1.766, r.log);
    } else {
      inst.dwell(3.0, r.log);
    }
  }
  return r;
}

TEST(Instrument, SameSeedSameLogDifferentSeedDifferentLog) {
  const RunLog a = workflow(noisy(42), false), b = workflow(noisy(42), false), c = workflow(noisy(43), false);
  EXPECT_EQ(a.compass, b.compass);
  EXPECT_EQ(a.log.t_s, b.log.t_s);
  EXPECT_EQ(a.log.dial_rad, b.log.dial_rad);
  EXPECT_EQ(a.log.pitch_rad, b.log.pitch_rad);
  EXPECT_EQ(a.log.roll_rad, b.log.roll_rad);
  EXPECT_EQ(a.log.rate_radps, b.log.rate_radps);
  EXPECT_TRUE(a.log.rate_radps[kZ].empty());  // absent axis: empty column

  EXPECT_NE(a.compass, c.compass);
  EXPECT_EQ(a.log.t_s, c.log.t_s);            // the timing does not depend on the seed
  EXPECT_EQ(a.log.dial_rad, c.log.dial_rad);  // nor does the turntable
  EXPECT_NE(a.log.pitch_rad, c.log.pitch_rad);
  EXPECT_NE(a.log.roll_rad, c.log.roll_rad);
  EXPECT_NE(a.log.rate_radps[kX], c.log.rate_radps[kX]);
  EXPECT_NE(a.log.rate_radps[kY], c.log.rate_radps[kY]);
}

TEST(Instrument, SplittingADwellChangesNothing) {
  const RunLog a = workflow(noisy(7), false), b = workflow(noisy(7), true);
  EXPECT_EQ(a.log.t_s, b.log.t_s);
  EXPECT_EQ(a.log.pitch_rad, b.log.pitch_rad);
  EXPECT_EQ(a.log.rate_radps, b.log.rate_radps);
}

TEST(Instrument, SwayHasTheConfiguredAmplitudeInTiltAndRate) {
  const double lat = deg_to_rad(39.1), pitch = deg_to_rad(4.0), roll = deg_to_rad(-3.0);
  InstrumentConfig cfg = perfect(lat, 0.0, pitch, roll, 200.0);
  cfg.base.sway_amplitude_rad = 2e-4;
  cfg.base.sway_frequency_hz = 0.5;
  cfg.seed = 3;
  SimulatedInstrument inst(cfg);
  const double roll0 = inst.true_roll_rad();
  dsp::SampleLog log;
  inst.dwell(20.0, log);  // ten periods
  const double a = cfg.base.sway_amplitude_rad, rate_amp = a * dsp::kTwoPi * cfg.base.sway_frequency_hz;
  double p_max = 0.0, r_max = 0.0, wy_max = 0.0, wx_max = 0.0, roll_turned = 0.0;
  // Dial 0: g_y = b_y sees the roll rate, g_x = b_x the pitch rate (times cos roll).
  const double model_x = dsp::model_rate(GyroAxis::X, 0.0, lat, 0.0, pitch, roll);
  const double model_y = dsp::model_rate(GyroAxis::Y, 0.0, lat, 0.0, pitch, roll);
  for (std::size_t i = 0; i < log.size(); ++i) {
    p_max = std::max(p_max, std::abs(log.pitch_rad[i] - pitch));
    r_max = std::max(r_max, std::abs(log.roll_rad[i] - roll));
    wx_max = std::max(wx_max, std::abs(log.rate_radps[kX][i] - model_x));
    wy_max = std::max(wy_max, std::abs(log.rate_radps[kY][i] - model_y));
    roll_turned += (log.rate_radps[kY][i] - model_y) / cfg.rate_hz;
  }
  // The inclinometer samples the sine at 50 Hz (100 points a period): its peak within 0.05 %.
  EXPECT_LE(p_max, a * (1.0 + 1e-12));
  EXPECT_GT(p_max, a * 0.9995);
  EXPECT_LE(r_max, a * (1.0 + 1e-12));
  EXPECT_GT(r_max, a * 0.9995);
  // The gyros see the sway rate A 2 pi f (the tilt's effect on the Earth rate is 1e-8 of it).
  EXPECT_NEAR(wx_max / (rate_amp * std::cos(roll)), 1.0, 1e-3);
  EXPECT_NEAR(wy_max / rate_amp, 1.0, 1e-3);
  // Integrated, the roll rate is the roll's change (up to the Earth rate's response to the tilt,
  // below 2 |dw/dtilt| A / (2 pi f) = 1e-8 rad).
  EXPECT_NEAR(roll_turned, inst.true_roll_rad() - roll0, 2e-8);
  // Random phases: pitch and roll do not sway in step.
  EXPECT_GT(std::abs(log.pitch_rad[123] - pitch - (log.roll_rad[123] - roll)), 1e-6);
}

TEST(Instrument, JitterIsAGaussMarkovProcessOfTheConfiguredSigmaAndTime) {
  InstrumentConfig cfg = perfect(deg_to_rad(39.1), 0.0, deg_to_rad(1.0), deg_to_rad(2.0), 50.0);
  cfg.base.jitter_rad = 1e-4;
  cfg.base.jitter_tau_s = 0.5;
  cfg.seed = 5;
  cfg.gyro = {};
  cfg.gyro[kY] = GyroSpec{};
  SimulatedInstrument inst(cfg);
  dsp::SampleLog log;
  inst.dwell(2000.0, log);  // 4000 correlation times: sigma to about 2 %, the band is 8 %
  std::vector<double> p(log.size()), r(log.size());
  for (std::size_t i = 0; i < log.size(); ++i) {
    p[i] = log.pitch_rad[i] - cfg.base.pitch_rad;
    r[i] = log.roll_rad[i] - cfg.base.roll_rad;
  }
  for (const std::vector<double>* v : {&p, &r}) {
    const double m = test::mean_of(*v), var = test::variance_of(*v);
    EXPECT_NEAR(m, 0.0, 4.0 * cfg.base.jitter_rad * std::sqrt(2.0 * 0.5 / 2000.0));
    EXPECT_NEAR(std::sqrt(var) / cfg.base.jitter_rad, 1.0, 0.08);
    // Autocorrelation at one correlation time (25 samples): exp(-1) = 0.368.
    double c = 0.0;
    for (std::size_t i = 0; i + 25 < v->size(); ++i) c += ((*v)[i] - m) * ((*v)[i + 25] - m);
    EXPECT_NEAR(c / static_cast<double>(v->size() - 25) / var, std::exp(-1.0), 0.05);
  }
}

TEST(Instrument, InclinometerColumnHoldsReadingsAtItsOwnRate) {
  InstrumentConfig cfg = perfect(deg_to_rad(39.1), 0.0, deg_to_rad(4.0), deg_to_rad(-3.0), 1000.0);
  cfg.inclinometer = InclinometerSpec{};  // 50 Hz, 1e-5 deg resolution
  cfg.inclinometer.noise_rad = deg_to_rad(0.001);
  cfg.inclinometer.bias_pitch_rad = deg_to_rad(0.005);
  SimulatedInstrument inst(cfg);
  dsp::SampleLog log;
  inst.dwell(20.0, log);
  std::size_t changes = 0;
  std::vector<double> readings{log.pitch_rad[0]};
  for (std::size_t i = 1; i < log.size(); ++i) {
    if (log.pitch_rad[i] == log.pitch_rad[i - 1]) continue;
    ++changes;
    ASSERT_EQ(i % 20, 0u) << "a new reading between the inclinometer's 50 Hz instants";
    readings.push_back(log.pitch_rad[i]);
  }
  EXPECT_GT(changes, 990u);  // 1000 readings; a few repeat a value on the 1e-5 deg grid
  for (double v : readings) {
    const double k = v / cfg.inclinometer.resolution_rad;
    ASSERT_NEAR(k, std::round(k), 1e-6);
  }
  EXPECT_NEAR(test::mean_of(readings) - cfg.base.pitch_rad, cfg.inclinometer.bias_pitch_rad,
              4.0 * cfg.inclinometer.noise_rad / std::sqrt(1000.0));
  EXPECT_NEAR(std::sqrt(test::variance_of(readings)) / cfg.inclinometer.noise_rad, 1.0, 0.1);
}

TEST(Instrument, CompassReadingsHaveTheBiasAndNoiseAndWrap) {
  InstrumentConfig cfg = perfect(deg_to_rad(39.1), deg_to_rad(359.8), 0.0, 0.0);
  cfg.compass = CompassSpec{};  // 0.5 deg noise, 1 deg bias
  SimulatedInstrument inst(cfg);
  const int n = 4000;
  double s = 0.0, c = 0.0;
  std::vector<double> dev;
  for (int i = 0; i < n; ++i) {
    const double h = inst.read_compass_rad();
    ASSERT_GE(h, 0.0);
    ASSERT_LT(h, dsp::kTwoPi);
    s += std::sin(h);
    c += std::cos(h);
    dev.push_back(dsp::wrap_pi(h - cfg.base.heading_rad - cfg.compass.bias_rad));
  }
  const double mean_heading = std::atan2(s, c);  // 0.8 deg: across north
  EXPECT_NEAR(mean_heading, deg_to_rad(0.8), 4.0 * cfg.compass.noise_rad / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(test::variance_of(dev)) / cfg.compass.noise_rad, 1.0, 0.05);
  EXPECT_EQ(inst.time_s(), 0.0);  // reading the compass takes no gyro time

  cfg.compass.noise_rad = 0.0;
  SimulatedInstrument exact(cfg);
  EXPECT_NEAR(exact.read_compass_rad(), deg_to_rad(0.8), 1e-14);
}

}  // namespace
}  // namespace nf::sim
