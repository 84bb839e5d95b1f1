// Overlapping Allan deviation and the noise figures read off it: hand-computed sequences, white
// rate noise (ARW), a rate random walk (RRW, slope +1/2), their sum, and refusals. Fixed seeds.
#include "dsp/northfinding/allan.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "tests/dsp/northfinding/solver_fixtures.hpp"

namespace nf::dsp {
namespace {

const AllanPoint& at_cluster(const std::vector<AllanPoint>& c, double tau_s) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (std::abs(std::log(c[i].tau_s / tau_s)) < std::abs(std::log(c[best].tau_s / tau_s))) best = i;
  return c[best];
}

// Least-squares slope of log(adev) on log(tau) over tau in [lo, hi].
double log_slope(const std::vector<AllanPoint>& c, double lo, double hi) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const AllanPoint& p : c) {
    if (p.tau_s < lo || p.tau_s > hi) continue;
    const double x = std::log(p.tau_s), y = std::log(p.adev);
    n += 1;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

TEST(AllanDeviation, HandComputedSequences) {
  // +1, -1, +1, ...: adjacent one-sample means differ by 2, so adev(1) = sqrt(4 / 2); pairs average
  // to 0, so adev(2) = 0.
  std::vector<double> alt(60);
  for (std::size_t i = 0; i < alt.size(); ++i) alt[i] = i % 2 ? -1.0 : 1.0;
  const auto a = overlapping_allan_deviation(alt, 0.5);
  ASSERT_TRUE(a);
  ASSERT_GE(a->size(), 2U);
  EXPECT_NEAR((*a)[0].adev, std::sqrt(2.0), 1e-12);
  EXPECT_EQ((*a)[0].tau_s, 0.5);
  EXPECT_EQ((*a)[0].clusters, 60U);
  EXPECT_NEAR((*a)[0].adev_error, std::sqrt(2.0) / std::sqrt(60.0), 1e-12);
  EXPECT_EQ((*a)[1].tau_s, 1.0);
  EXPECT_NEAR((*a)[1].adev, 0.0, 1e-12);
  // A ramp c * i: adjacent m-sample means differ by c m, so adev(m) = c m / sqrt(2).
  std::vector<double> ramp(300);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = 0.25 * static_cast<double>(i);
  const auto r = overlapping_allan_deviation(ramp, 1.0);
  ASSERT_TRUE(r);
  for (const AllanPoint& p : *r) EXPECT_NEAR(p.adev, 0.25 * p.tau_s / std::sqrt(2.0), 1e-9) << p.tau_s;
  // A constant has no Allan deviation.
  const auto c = overlapping_allan_deviation(std::vector<double>(50, 7.0), 1.0);
  ASSERT_TRUE(c);
  for (const AllanPoint& p : *c) EXPECT_EQ(p.adev, 0.0);
}

TEST(AllanDeviation, ClusterSizesAreRoundedPowersOfTenUpToAThirdOfTheRecord) {
  const auto curve = overlapping_allan_deviation(std::vector<double>(300, 1.0), 0.01);
  ASSERT_TRUE(curve);
  const std::vector<double> m{1, 2, 3, 4, 5, 6, 8, 10, 13, 16, 20, 25, 32, 40, 50, 63, 79, 100};
  ASSERT_EQ(curve->size(), m.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_NEAR((*curve)[i].tau_s, 0.01 * m[i], 1e-15);
    EXPECT_EQ((*curve)[i].clusters, static_cast<std::size_t>(300 / m[i]));
  }
  const auto coarse = overlapping_allan_deviation(std::vector<double>(300, 1.0), 0.01, 1);
  ASSERT_TRUE(coarse);
  ASSERT_EQ(coarse->size(), 3U);  // 1, 10, 100
  EXPECT_NEAR(coarse->back().tau_s, 1.0, 1e-15);
}

// White rate noise of sigma per sample at rate 1 / tau0: ARW = sigma sqrt(tau0), adev = ARW / sqrt(tau).
TEST(AllanDeviation, WhiteNoiseGivesTheAngleRandomWalk) {
  const double tau0 = 0.01, sigma = 0.5;  // ARW 0.05 unit sqrt(s)
  const std::size_t n = 1U << 18;         // 2621 s
  test::Gaussian g(51);
  std::vector<double> x(n);
  for (double& v : x) v = 3.0 + sigma * g();  // the constant does not matter
  const auto curve = overlapping_allan_deviation(x, tau0);
  ASSERT_TRUE(curve);
  const double arw = sigma * std::sqrt(tau0);
  // Point estimates within 3 of their own approximate 1-sigma, up to tau = 10 s (262 clusters).
  for (const AllanPoint& p : *curve) {
    if (p.tau_s > 10.0) break;
    EXPECT_NEAR(p.adev, arw / std::sqrt(p.tau_s), 3.0 * p.adev_error) << p.tau_s;
  }
  EXPECT_NEAR(at_cluster(*curve, 1.0).adev / arw, 1.0, 0.03);
  EXPECT_NEAR(log_slope(*curve, tau0, 10.0), -0.5, 0.02);
  const auto figures = read_noise_figures(*curve);
  ASSERT_TRUE(figures) << figures.error().message;
  std::printf("[ allan    ] white: adev(1 s)/ARW %.4f, slope %.4f, read ARW/true %.4f\n",
              at_cluster(*curve, 1.0).adev / arw, log_slope(*curve, tau0, 10.0), figures->arw / arw);
  EXPECT_NEAR(figures->arw / arw, 1.0, 0.03);
  // Pure white noise has no floor: the minimum lies in the last decade of the curve.
  EXPECT_GT(figures->tau_at_minimum_s, 0.1 * curve->back().tau_s);
}

// Rate random walk: each sample steps by q N(0, 1); K = q / sqrt(tau0), adev = K sqrt(tau / 3).
std::vector<double> random_walk(std::size_t n, double q, std::uint64_t seed) {
  test::Gaussian g(seed);
  std::vector<double> x(n);
  double level = 0.0;
  for (double& v : x) {
    level += q * g();
    v = level;
  }
  return x;
}

TEST(AllanDeviation, RandomWalkGivesTheRateRandomWalkSlope) {
  const double tau0 = 0.01, q = 1e-3;
  const std::size_t n = 1U << 18;
  const auto curve = overlapping_allan_deviation(random_walk(n, q, 52), tau0);
  ASSERT_TRUE(curve);
  const double k = q / std::sqrt(tau0);
  // Slope +1/2 from 10 samples (where the discrete walk is close to the continuous one) to a
  // hundredth of the record (2621 clusters).
  const double slope = log_slope(*curve, 10.0 * tau0, n * tau0 / 100.0);
  std::printf("[ allan    ] random walk: slope %.4f, adev(1 s)/(K sqrt(1/3)) %.4f\n", slope,
              at_cluster(*curve, 1.0).adev / (k * std::sqrt(1.0 / 3.0)));
  EXPECT_NEAR(slope, 0.5, 0.05);
  for (double tau : {0.1, 1.0, 10.0})
    EXPECT_NEAR(at_cluster(*curve, tau).adev / (k * std::sqrt(tau / 3.0)), 1.0, 0.15) << tau;
  // No -1/2 region: no angle random walk to read.
  const auto figures = read_noise_figures(*curve);
  ASSERT_FALSE(figures.has_value());
  EXPECT_EQ(figures.error().field, "curve");
}

TEST(AllanDeviation, WhitePlusRandomWalkHasItsMinimumWhereTheyCross) {
  // adev^2 = N^2 / tau + K^2 tau / 3 is least at tau* = sqrt(3) N / K.
  const double tau0 = 0.01, sigma = 0.5, q = 2e-4;
  const std::size_t n = 1U << 18;
  std::vector<double> x = random_walk(n, q, 53);
  test::Gaussian g(54);
  for (double& v : x) v += sigma * g();
  const auto curve = overlapping_allan_deviation(x, tau0);
  ASSERT_TRUE(curve);
  const double arw = sigma * std::sqrt(tau0), k = q / std::sqrt(tau0);
  const double tau_star = std::sqrt(3.0) * arw / k;  // 43 s
  const auto figures = read_noise_figures(*curve);
  ASSERT_TRUE(figures) << figures.error().message;
  std::printf("[ allan    ] white + walk: read ARW/true %.4f, minimum at %.1f s (theory %.1f s)\n", figures->arw / arw,
              figures->tau_at_minimum_s, tau_star);
  EXPECT_NEAR(figures->arw / arw, 1.0, 0.05);
  EXPECT_GT(figures->tau_at_minimum_s, tau_star / 2.0);
  EXPECT_LT(figures->tau_at_minimum_s, tau_star * 2.0);
  const double min_adev = at_cluster(*curve, figures->tau_at_minimum_s).adev;
  EXPECT_DOUBLE_EQ(figures->bias_instability, min_adev / 0.664);
  EXPECT_NEAR(min_adev / std::sqrt(2.0 * arw * k / std::sqrt(3.0)), 1.0, 0.15);  // the theoretical minimum
}

TEST(NoiseFigures, ReadsAnIdealCurve) {
  // adev = N / sqrt(tau) up to 100 s, then a flicker floor 0.664 B: ARW = N, BI = B.
  const double arw = 0.004, floor = arw / std::sqrt(100.0);
  std::vector<AllanPoint> curve;
  for (int i = 0; i <= 50; ++i) {
    const double tau = std::pow(10.0, -2.0 + 0.1 * i);
    curve.push_back({tau, std::max(arw / std::sqrt(tau), floor), 0.0, 1000});
  }
  const auto f = read_noise_figures(curve);
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_NEAR(f->arw / arw, 1.0, 1e-9);
  EXPECT_NEAR(f->bias_instability, floor / 0.664, 1e-15);
  EXPECT_NEAR(f->tau_at_minimum_s, 100.0, 1e-9);  // the first point of the floor
}

TEST(AllanRefusals, NameTheField) {
  EXPECT_EQ(overlapping_allan_deviation({1.0, 2.0}, 1.0).error().field, "rate");
  EXPECT_EQ(overlapping_allan_deviation({1.0, 2.0, std::nan(""), 4.0}, 1.0).error().field, "rate[2]");
  EXPECT_EQ(overlapping_allan_deviation({1.0, 2.0, 3.0}, 0.0).error().field, "tau0_s");
  EXPECT_EQ(overlapping_allan_deviation({1.0, 2.0, 3.0}, std::nan("")).error().field, "tau0_s");
  EXPECT_EQ(overlapping_allan_deviation({1.0, 2.0, 3.0}, 1.0, 0).error().field, "points_per_decade");
  EXPECT_EQ(read_noise_figures({}).error().field, "curve");
  EXPECT_EQ(read_noise_figures({{1.0, 1.0, 0.0, 10}, {2.0, 0.0, 0.0, 5}}).error().field, "curve[1]");
  EXPECT_EQ(read_noise_figures({{1.0, 1.0, 0.0, 10}, {-2.0, 1.0, 0.0, 5}}).error().field, "curve[1]");
}

}  // namespace
}  // namespace nf::dsp
