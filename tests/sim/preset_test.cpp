// The gyro presets against the paper's semi-physical test (section 4.3, tables 1-3): F120H-M FOG,
// two positions 180 deg apart, dwells of 1 and 2 minutes, latitude about 39.1 N.
//
// The paper's heading errors after 2 x 2 min: 23" (table 1, dial 0/180), 38" (table 2, 45/225),
// and 2.0 (table 3, 90/270; printed with the arcsecond sign, but its 1-min entry 2.1 beside the
// 1.6' and 1.8' of tables 1-2 and the text's verdict that east-west seeking is poor suggest
// arcminutes). Each is one run, so they show the size of the error, not its sigma. The unit in the
// test read X and Y gyros at both positions, so its heading error does not depend on the
// geometry: sigma_K = sqrt(var(m1 - m2)) / (2 wN), m the 2-min means (for the single g_y axis this
// is the best case, K - eta1 = 90 deg).
//
// Closed form for f120h-m (noise_theory.hpp; dwells of 120 s, the 180-deg turn of the default
// turntable between them, 7.12 s):
//   white:   ARW 0.00035 deg/sqrt(h) -> a 2-min mean has sigma 0.00192 deg/h, the difference 0.00271;
//   flicker: B = 0.001 deg/h adds 0.00096 deg/h in quadrature to the difference, RRW (0.0005)
//   0.00008; total sqrt(var(m1 - m2)) = 0.00288 deg/h; 2 wN = 2 x 11.67 deg/h at 39.1 N;
//   sigma_K = 1.23e-4 rad = 25.4", inside the 23"..38" that tables 1 and 2 report.
// After 2 x 1 min the same model gives 35.0", a third of the paper's 1.6'-1.8': no stationary noise
// fits both dwell lengths (docs/simulation.md). The tactical preset has every noise figure ten
// times larger: 254" after 2 x 2 min.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dsp/math/earth.hpp"
#include "dsp/math/units.hpp"
#include "sim/gyro_model.hpp"
#include "sim/instrument.hpp"
#include "sim/noise_theory.hpp"
#include "sim/turntable.hpp"
#include "tests/sim/allan_estimate.hpp"

namespace nf::sim {
namespace {

using dsp::deg_to_rad;
using dsp::rad_to_arcsec;

const double kLatitude = deg_to_rad(39.1);

// The turn between the two dwells with the default turntable.
double half_turn_s() { return TurnProfile(0.0, dsp::kPi, TurntableSpec{}).total_s(); }

double heading_sigma_arcsec(const GyroSpec& spec, double dwell_s) {
  return rad_to_arcsec(predict_two_position_error(spec, kLatitude, dwell_s, half_turn_s(), 0.5 * dsp::kPi).sigma_rad);
}

TEST(Presets, NamesResolveAndOthersDoNot) {
  for (const std::string& name : gyro_preset_names()) {
    const auto s = gyro_preset(name);
    ASSERT_TRUE(s.has_value()) << name;
    EXPECT_EQ(s->name, name);
  }
  EXPECT_FALSE(gyro_preset("F120H-M").has_value());
  EXPECT_FALSE(gyro_preset("").has_value());
}

TEST(Presets, F120hmPredictsTheHeadingErrorOfThePapersTwoMinuteRuns) {
  const GyroSpec f = *gyro_preset("f120h-m");
  EXPECT_NEAR(half_turn_s(), 7.12, 0.01);
  const double w_n = dsp::radps_to_dph(dsp::kEarthRateRadps * std::cos(kLatitude));
  // The terms of the comment above, each from its closed form.
  GyroSpec white = f;
  white.bias_instability_dph = white.rrw_dphprh = 0.0;
  const double white_dph = dsp::radps_to_dph(std::sqrt(mean_difference_variance(white, 120.0, half_turn_s())));
  EXPECT_NEAR(white_dph, std::sqrt(2.0) * 0.00035 / std::sqrt(120.0 / 3600.0), 1e-9);
  EXPECT_NEAR(white_dph, 0.00271, 0.000005);
  const double total_dph = dsp::radps_to_dph(std::sqrt(mean_difference_variance(f, 120.0, half_turn_s())));
  EXPECT_NEAR(total_dph, 0.00288, 0.000005);
  EXPECT_NEAR(w_n, 11.67, 0.005);

  const double two_min = heading_sigma_arcsec(f, 120.0);
  RecordProperty("f120h_m_2x2min_sigma_arcsec", std::to_string(two_min));
  EXPECT_NEAR(two_min, rad_to_arcsec(dsp::dph_to_radps(total_dph) / (2.0 * dsp::dph_to_radps(w_n))), 0.1);
  EXPECT_NEAR(two_min, 25.4, 0.05);
  // Inside the range of the paper's 2-min errors (tables 1 and 2).
  EXPECT_GE(two_min, 23.0);
  EXPECT_LE(two_min, 38.0);
  // One minute: white noise sqrt(2) worse, the flicker about the same.
  const double one_min = heading_sigma_arcsec(f, 60.0);
  EXPECT_NEAR(one_min, 35.0, 0.05);
  EXPECT_GT(one_min / two_min, 1.3);
  EXPECT_LT(one_min / two_min, std::sqrt(2.0));
}

TEST(Presets, TacticalIsTenTimesWorse) {
  const double f = heading_sigma_arcsec(*gyro_preset("f120h-m"), 120.0);
  const double t = heading_sigma_arcsec(*gyro_preset("tactical"), 120.0);
  RecordProperty("tactical_2x2min_sigma_arcsec", std::to_string(t));
  EXPECT_NEAR(t / f, 10.0, 2.0);
  EXPECT_GT(t, 200.0);
}

TEST(Presets, SimulatedTwoPositionRunsScatterAsThePrediction) {
  // The whole instrument, 400 runs of the paper's 2 x 2 min at 50 Hz (the means' statistics do
  // not depend on the rate): level base, heading 90 deg, dials 0 and 180 (K - eta1 = 90 deg, no
  // scale-factor offset). The sigma of w1 - w2 from 400 runs scatters by 1/sqrt(800) = 3.5 %;
  // the band is 15 %.
  const GyroSpec f = *gyro_preset("f120h-m");
  const double predicted = std::sqrt(mean_difference_variance(f, 120.0, half_turn_s()));
  const double w_n = dsp::kEarthRateRadps * std::cos(kLatitude);
  std::vector<double> diff;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    InstrumentConfig c;
    c.latitude_rad = kLatitude;
    c.base.heading_rad = 0.5 * dsp::kPi;
    c.gyro[dsp::axis_index(dsp::GyroAxis::Y)] = f;
    c.rate_hz = 50.0;
    c.seed = seed;
    SimulatedInstrument inst(c);
    double m[2];
    for (int k = 0; k < 2; ++k) {
      dsp::SampleLog log;
      inst.turn_to(k * dsp::kPi, log);
      const std::size_t first = log.size();
      inst.dwell(120.0, log);
      const std::vector<double>& w = log.rate_radps[dsp::axis_index(dsp::GyroAxis::Y)];
      double s = 0.0;
      for (std::size_t i = first; i < w.size(); ++i) s += w[i];
      m[k] = s / static_cast<double>(w.size() - first);
    }
    diff.push_back(m[0] - m[1]);
  }
  EXPECT_NEAR(test::mean_of(diff) / predicted, 0.0, 4.0 / std::sqrt(400.0));  // cos(90 deg) = 0
  const double sigma = std::sqrt(test::variance_of(diff));
  EXPECT_NEAR(sigma / predicted, 1.0, 0.15);
  RecordProperty("simulated_2x2min_sigma_arcsec", std::to_string(rad_to_arcsec(sigma / (2.0 * w_n))));
}

}  // namespace
}  // namespace nf::sim
