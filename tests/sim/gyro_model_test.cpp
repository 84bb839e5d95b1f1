// GyroModel: each error term on its own, against its definition (fixed seeds).
#include "sim/gyro_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dsp/math/units.hpp"
#include "sim/noise_theory.hpp"
#include "tests/sim/allan_estimate.hpp"

namespace nf::sim {
namespace {

std::vector<double> run(GyroModel& g, std::size_t n, double rate = 0.0, double temp = 0.0) {
  const std::vector<double> in(n, rate);
  std::vector<double> out(n);
  g.generate(in.data(), temp, out.data(), n);
  return out;
}

TEST(GyroModel, NoiseFreeSpecGivesTheExactRateWithScaleFactorAndBias) {
  GyroSpec s;
  s.scale_factor_ppm = 250.0;
  s.bias_dph = 0.7;
  GyroModel g(s, 1000.0, 3);
  const double bias = dsp::dph_to_radps(0.7);
  for (double w : {0.0, 5.7e-5, -3.2e-5, 1.0, -2.5}) EXPECT_DOUBLE_EQ(g.sample(w, 0.0), (1.0 + 250e-6) * w + bias);
  EXPECT_DOUBLE_EQ(g.turn_on_bias_radps(), bias);

  GyroModel ideal(GyroSpec{}, 1000.0, 3);
  for (double w : {0.0, 5.7e-5, -1.0}) EXPECT_EQ(ideal.sample(w, 0.0), w);
}

TEST(GyroModel, TemperatureCoefficientTimesOffset) {
  GyroSpec s;
  s.temp_coeff_dph_per_c = 0.002;
  GyroModel g(s, 100.0, 1);
  for (double dt : {-10.0, 0.0, 3.5, 25.0}) EXPECT_NEAR(dsp::radps_to_dph(g.sample(0.0, dt)), 0.002 * dt, 1e-15);
}

TEST(GyroModel, WarmUpIsTheExponentialIntegratedOverEachSample) {
  GyroSpec s;
  s.warmup_dph = 0.02;
  s.warmup_tau_s = 300.0;
  const double a = dsp::dph_to_radps(0.02), tau = 300.0, rate = 10.0;
  for (double on_s : {0.0, 450.0}) {
    GyroModel g(s, rate, 5, on_s);
    const std::vector<double> y = run(g, 36000);  // an hour
    // Each sample is the mean of a exp(-t / tau) over its interval; their running sum times dt is
    // the exact integral (no angle lost).
    double angle = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
      angle += y[i] / rate;
      if (i % 6000 == 5999) {
        const double t = static_cast<double>(i + 1) / rate;
        const double exact = a * tau * (std::exp(-on_s / tau) - std::exp(-(on_s + t) / tau));
        EXPECT_NEAR(angle / exact, 1.0, 1e-9) << on_s << " s on, " << t << " s";
      }
    }
    EXPECT_NEAR(y.front(), a * std::exp(-(on_s + 0.05) / tau), 1e-6 * a);  // about the middle of sample 0
  }
  // The default: warmed up for kDefaultGyroOnS (30 min, 6 time constants).
  GyroModel warm(s, rate, 5);
  EXPECT_NEAR(run(warm, 1).front() / (a * std::exp(-kDefaultGyroOnS / tau)), 1.0, 1e-3);
}

// Read by the Allan deviation of a half-hour record from switch-on (what `northfinder allan`
// computes), f120h-m's warm-up doubles the curve where tau reaches its time constant (300 s); the
// same gyro after its 30 minutes (kDefaultGyroOnS), with the same noise, is the noise alone.
TEST(GyroModel, AllanDeviationShowsTheWarmUp) {
  GyroSpec s = *gyro_preset("f120h-m");
  const double rate = 10.0;
  GyroModel cold(s, rate, 9, 0.0), warm(s, rate, 9);  // one seed: the same noise, with and without
  const std::vector<double> y_cold = run(cold, 18000), y_warm = run(warm, 18000);  // half an hour each
  const test::OverlappingAllan a_cold(y_cold), a_warm(y_warm);
  const auto ratio = [&](double tau) {
    const auto m = static_cast<std::size_t>(tau * rate);
    return a_cold.deviation(m) / a_warm.deviation(m);
  };
  EXPECT_NEAR(ratio(10.0), 1.0, 0.01);  // short clusters see the noise alone (measured 1.0001)
  EXPECT_GT(ratio(300.0), 1.6);         // at the time constant and beyond, the trend (measured 2.07)
  EXPECT_GT(ratio(600.0), 1.6);         // (2.04)
}

TEST(GyroModel, TurnOnBiasHasItsMeanAndRepeatabilityAcrossSeeds) {
  GyroSpec s;
  s.bias_dph = 0.05;
  s.bias_repeatability_dph = 0.01;
  const int n = 2000;
  std::vector<double> b;
  for (int seed = 0; seed < n; ++seed) b.push_back(dsp::radps_to_dph(GyroModel(s, 1000.0, seed).turn_on_bias_radps()));
  EXPECT_NEAR(test::mean_of(b), 0.05, 4.0 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(test::variance_of(b)), 0.01, 4.0 * 0.01 / std::sqrt(2.0 * n));
  // One seed, one turn-on: the bias stays for the whole run.
  GyroModel g(s, 1000.0, 77);
  EXPECT_DOUBLE_EQ(g.sample(0.0, 0.0), g.turn_on_bias_radps());
  EXPECT_DOUBLE_EQ(run(g, 1000).back(), g.turn_on_bias_radps());
}

TEST(GyroModel, ArwIsRecoveredFromAWhiteOnlyRun) {
  // 2000 s at 1 kHz. Per-sample sigma = ARW sqrt(rate); the variance of 1-s means gives ARW
  // with a 1-sigma scatter of 1/sqrt(2 * 2000) = 1.6 %, so the band is 5 %.
  GyroSpec s;
  s.arw_dprh = 0.00035;
  GyroModel g(s, 1000.0, 2);
  const std::vector<double> y = run(g, 2'000'000);
  const double arw = dsp::arw_dprh_to_radprs(0.00035);
  EXPECT_NEAR(std::sqrt(test::variance_of(y)) / (arw * std::sqrt(1000.0)), 1.0, 0.005);
  const std::vector<double> means = test::block_means(y, 1000);
  EXPECT_NEAR(std::sqrt(test::variance_of(means) * 1.0) / arw, 1.0, 0.05);
  const test::OverlappingAllan allan(y);
  for (std::size_t m : {10u, 100u, 1000u}) {
    SCOPED_TRACE(m);
    EXPECT_NEAR(allan.deviation(m) * std::sqrt(double(m) / 1000.0) / arw, 1.0, 0.05);
  }
  EXPECT_NEAR(test::mean_of(y), 0.0, 4.0 * arw * std::sqrt(1000.0) / std::sqrt(2e6));
}

TEST(GyroModel, RateRandomWalkHasTheSqrtTauSlope) {
  // RRW only, 2e5 s at 10 Hz: sigma(tau) = K sqrt(tau / 3). Six seeds scattered within +-5 %
  // up to 1000 s; the band is 10 %, and the log-log slope from 10 s to 1000 s is 0.5 +- 0.05.
  GyroSpec s;
  s.rrw_dphprh = 1.0;
  GyroModel g(s, 10.0, 4);
  std::vector<double> y = run(g, 2'000'000);
  for (double& v : y) v = dsp::radps_to_dph(v);
  const test::OverlappingAllan allan(y);
  for (double tau : {1.0, 10.0, 100.0, 1000.0}) {
    SCOPED_TRACE(tau);
    const double expected = 1.0 / 60.0 * std::sqrt(tau / 3.0);  // K = 1 deg/h/sqrt(h) = 1/60 deg/h/sqrt(s)
    EXPECT_NEAR(allan.deviation(std::size_t(tau * 10.0)) / expected, 1.0, 0.10);
  }
  const double slope = std::log(allan.deviation(10000) / allan.deviation(100)) / std::log(100.0);
  EXPECT_NEAR(slope, 0.5, 0.05);
}

TEST(GyroModel, QuantizedOutputIsMultiplesOfTheLsbAndKeepsTheIntegral) {
  GyroSpec s;
  s.arw_dprh = 0.00035;
  s.bias_instability_dph = 0.001;
  s.bias_dph = 0.05;
  GyroSpec q = s;
  q.quantization_dph = 0.0036;
  GyroModel raw(s, 1000.0, 9), quant(q, 1000.0, 9);  // same seed: the same noise
  const std::size_t n = 200'000;
  const std::vector<double> a = run(raw, n, 1e-4), b = run(quant, n, 1e-4);
  const double lsb = dsp::dph_to_radps(0.0036);
  double sa = 0.0, sb = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double k = b[i] / lsb;
    ASSERT_NEAR(k, std::round(k), 1e-6) << "sample " << i;
    sa += a[i], sb += b[i];
    worst = std::max(worst, std::abs(sb - sa));
  }
  // The carried remainder keeps the running integral within half an LSB at every sample.
  EXPECT_LE(worst, 0.5 * lsb * (1.0 + 1e-6));
  EXPECT_GT(worst, 0.4 * lsb);  // and the quantization does act
}

TEST(GyroModel, SameSeedSameOutputAndSampleEqualsGenerate) {
  const GyroSpec s = *gyro_preset("f120h-m");
  GyroModel a(s, 1000.0, 5), b(s, 1000.0, 5), c(s, 1000.0, 6);
  const std::vector<double> ya = run(a, 50'000, 2e-5, 1.5);
  std::vector<double> yb;
  for (int i = 0; i < 50'000; ++i) yb.push_back(b.sample(2e-5, 1.5));
  EXPECT_EQ(ya, yb);
  EXPECT_NE(run(c, 50'000, 2e-5, 1.5), ya);
}

TEST(GyroModel, ACopyContinuesIndependentlyFromTheSameState) {
  GyroModel a(*gyro_preset("tactical"), 1000.0, 8);
  run(a, 12'345);
  GyroModel b = a;
  const std::vector<double> ya = run(a, 10'000);
  EXPECT_EQ(run(b, 10'000), ya);  // b did not advance while a ran
}

}  // namespace
}  // namespace nf::sim
