#include "apps/northfinder/statistics.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace nf::app {
namespace {

TEST(Statistics, NormalQuantileKnownValues) {
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-9);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963985, 1e-8);
  EXPECT_NEAR(normal_quantile(0.025), -1.959963985, 1e-8);
  EXPECT_NEAR(normal_quantile(0.001), -3.090232306, 1e-8);
}

TEST(Statistics, ChiSquareQuantileKnownValues) {
  // Tabulated: chi2(1000) 2.5 % and 97.5 % points; chi2(100) 97.5 %.
  EXPECT_NEAR(chi_square_quantile(0.025, 1000.0), 914.2572, 0.05);
  EXPECT_NEAR(chi_square_quantile(0.975, 1000.0), 1089.5309, 0.05);
  EXPECT_NEAR(chi_square_quantile(0.975, 100.0), 129.5612, 0.05);
}

TEST(Statistics, ErrorStatsOfKnownData) {
  const ErrorStats s = error_stats({3.0, -4.0, 3.0, -4.0});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.mean, -0.5);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(s.max_abs, 4.0);
  EXPECT_LT(s.rms_low, s.rms);
  EXPECT_GT(s.rms_high, s.rms);
}

}  // namespace
}  // namespace nf::app
