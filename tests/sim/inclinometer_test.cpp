// Inclinometer: bias, white noise and resolution of each reading (fixed seeds).
#include "sim/inclinometer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "dsp/math/units.hpp"
#include "tests/sim/allan_estimate.hpp"

namespace nf::sim {
namespace {

using dsp::deg_to_rad;

TEST(Inclinometer, ReadingsHaveTheBiasAndTheNoiseOfTheSpec) {
  InclinometerSpec spec;
  spec.noise_rad = deg_to_rad(0.002);
  spec.bias_pitch_rad = deg_to_rad(0.01);
  spec.bias_roll_rad = deg_to_rad(-0.004);
  Inclinometer incl(spec, 11);
  const double pitch = deg_to_rad(4.0), roll = deg_to_rad(-3.0);
  const int n = 20000;
  std::vector<double> p, r;
  for (int i = 0; i < n; ++i) {
    const auto v = incl.read(pitch, roll);
    p.push_back(v[0] - pitch);
    r.push_back(v[1] - roll);
  }
  // Means within 4 sigma / sqrt(n); sigmas within 4 / sqrt(2n) = 2 % (the band is 3 %); the
  // resolution adds res^2 / 12, 2e-6 of the variance here.
  const double tol_mean = 4.0 * spec.noise_rad / std::sqrt(n);
  EXPECT_NEAR(test::mean_of(p), spec.bias_pitch_rad, tol_mean);
  EXPECT_NEAR(test::mean_of(r), spec.bias_roll_rad, tol_mean);
  EXPECT_NEAR(std::sqrt(test::variance_of(p)) / spec.noise_rad, 1.0, 0.03);
  EXPECT_NEAR(std::sqrt(test::variance_of(r)) / spec.noise_rad, 1.0, 0.03);
  // Pitch and roll noises are independent.
  double c = 0.0;
  const double mp = test::mean_of(p), mr = test::mean_of(r);
  for (int i = 0; i < n; ++i) c += (p[i] - mp) * (r[i] - mr);
  EXPECT_LT(std::abs(c / (n - 1)) / (spec.noise_rad * spec.noise_rad), 4.0 / std::sqrt(n));
}

TEST(Inclinometer, ReadingsAreMultiplesOfTheResolution) {
  InclinometerSpec spec;  // resolution 1e-5 deg by default
  ASSERT_DOUBLE_EQ(spec.resolution_rad, deg_to_rad(1e-5));
  spec.noise_rad = deg_to_rad(3e-5);
  Inclinometer incl(spec, 12);
  std::set<long long> steps;
  for (int i = 0; i < 5000; ++i) {
    const auto v = incl.read(deg_to_rad(4.0), deg_to_rad(-3.0));
    for (double a : v) {
      const double k = a / spec.resolution_rad;
      ASSERT_NEAR(k, std::round(k), 1e-6);
      steps.insert(std::llround(k));
    }
  }
  EXPECT_GT(steps.size(), 20u);  // the noise spans several steps: the quantization is fine-grained
}

TEST(Inclinometer, NoiseFreeReadingIsTheAngleRoundedToTheResolution) {
  InclinometerSpec spec;
  spec.bias_pitch_rad = deg_to_rad(0.003);
  Inclinometer incl(spec, 13);
  double worst = 0.0;
  for (double deg = -14.0; deg <= 14.0; deg += 0.0012345) {
    const double a = deg_to_rad(deg);
    const auto v = incl.read(a, a);
    EXPECT_NEAR(v[0], spec.resolution_rad * std::round((a + spec.bias_pitch_rad) / spec.resolution_rad), 1e-18);
    worst = std::max(worst, std::abs(v[1] - a));
  }
  EXPECT_LE(worst, 0.5 * spec.resolution_rad * (1.0 + 1e-9));
  EXPECT_GT(worst, 0.45 * spec.resolution_rad);

  spec.resolution_rad = 0.0;  // unquantized
  Inclinometer exact(spec, 13);
  EXPECT_EQ(exact.read(0.0123, -0.0456)[1], -0.0456);
}

TEST(Inclinometer, SameSeedSameReadings) {
  InclinometerSpec spec;
  spec.noise_rad = 1e-5;
  Inclinometer a(spec, 5), b(spec, 5), c(spec, 6);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto va = a.read(0.01, 0.02), vb = b.read(0.01, 0.02), vc = c.read(0.01, 0.02);
    EXPECT_EQ(va, vb);
    differs = differs || va != vc;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace nf::sim
