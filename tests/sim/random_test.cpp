// The simulation's random numbers: the splitmix64 reference, determinism, stream separation, and
// the normal deviates' moments, tails and distribution (fixed seeds; bounds are 4-sigma of the
// statistic or the 0.1 % critical value of the test, stated with each).
#include "sim/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

namespace nf::sim {
namespace {

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

std::vector<double> draw(std::uint64_t seed, std::size_t n) {
  NormalStream g(seed);
  std::vector<double> v(n);
  for (double& x : v) x = g();
  return v;
}

TEST(Random, Splitmix64MatchesTheReferenceOutputs) {
  // The published first outputs of splitmix64 seeded with 1234567.
  std::uint64_t s = 1234567;
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL,
                                    4593380528125082431ULL, 16408922859458223821ULL};
  for (std::uint64_t e : expected) EXPECT_EQ(splitmix64_next(s), e);
}

TEST(Random, SameSeedSameStreamOtherSeedOtherStream) {
  EXPECT_EQ(draw(42, 1000), draw(42, 1000));
  const std::vector<double> a = draw(42, 1000), b = draw(43, 1000);
  std::size_t equal = 0;
  for (std::size_t i = 0; i < a.size(); ++i) equal += a[i] == b[i];
  EXPECT_EQ(equal, 0u);
}

TEST(Random, StreamSeedsDoNotCollide) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t run = 0; run < 200; ++run)
    for (std::uint64_t id = 0; id < 300; ++id) seen.insert(stream_seed(run, id));
  EXPECT_EQ(seen.size(), 200u * 300u);
}

TEST(Random, StreamsOfOneRunAndOfAdjacentRunsAreUncorrelated) {
  const std::size_t n = 1'000'000;
  const double bound = 4.0 / std::sqrt(double(n));  // 4 sigma of a sample correlation
  const std::vector<double> base = draw(stream_seed(7, stream::kGyroWhite), n);
  for (std::uint64_t other :
       {stream_seed(7, stream::kGyroSlow), stream_seed(8, stream::kGyroWhite), stream_seed(7, stream::kGyroAxisBase)}) {
    const std::vector<double> v = draw(other, n);
    double sxy = 0.0;
    for (std::size_t i = 0; i < n; ++i) sxy += base[i] * v[i];
    EXPECT_LT(std::abs(sxy / double(n)), bound);
  }
  double lag1 = 0.0;
  for (std::size_t i = 1; i < n; ++i) lag1 += base[i] * base[i - 1];
  EXPECT_LT(std::abs(lag1 / double(n)), bound);
}

TEST(Random, NormalMomentsWithinFourSigma) {
  const std::size_t n = 4'000'000;
  const std::vector<double> v = draw(12345, n);
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  for (double x : v) {
    const double x2 = x * x;
    m1 += x, m2 += x2, m3 += x2 * x, m4 += x2 * x2;
  }
  m1 /= double(n), m2 /= double(n), m3 /= double(n), m4 /= double(n);
  const double rn = std::sqrt(double(n));
  EXPECT_NEAR(m1, 0.0, 4.0 / rn);
  EXPECT_NEAR(m2, 1.0, 4.0 * std::sqrt(2.0) / rn);
  EXPECT_NEAR(m3, 0.0, 4.0 * std::sqrt(15.0) / rn);  // var(x^3) = 15
  EXPECT_NEAR(m4, 3.0, 4.0 * std::sqrt(96.0) / rn);  // var(x^4) = 105 - 9
}

TEST(Random, NormalTailsHaveTheirProbability) {
  // Past 3.44 the ziggurat leaves its layers for its exact tail algorithm: count both regions.
  const std::size_t n = 4'000'000;
  const std::vector<double> v = draw(999, n);
  for (double t : {2.0, 3.0, 3.5, 4.0, 4.5}) {
    const double p = 2.0 * normal_cdf(-t);
    const double expected = p * double(n);
    const double count = double(std::count_if(v.begin(), v.end(), [t](double x) { return std::abs(x) > t; }));
    SCOPED_TRACE(t);
    EXPECT_NEAR(count, expected, 4.0 * std::sqrt(expected) + 1.0);
    const double upper = double(std::count_if(v.begin(), v.end(), [t](double x) { return x > t; }));
    EXPECT_NEAR(upper, expected / 2.0, 4.0 * std::sqrt(expected / 2.0) + 1.0);
  }
}

TEST(Random, KolmogorovSmirnovAgainstTheNormalCdf) {
  const std::size_t n = 200'000;
  std::vector<double> v = draw(2024, n);
  std::sort(v.begin(), v.end());
  double d = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double f = normal_cdf(v[i]);
    d = std::max({d, f - double(i) / double(n), double(i + 1) / double(n) - f});
  }
  EXPECT_LT(std::sqrt(double(n)) * d, 1.949);  // Kolmogorov distribution, 0.1 % critical value
}

TEST(Random, ChiSquareOverEquiprobableBins) {
  const std::size_t n = 4'000'000, bins = 64;
  std::vector<double> counts(bins, 0.0);
  NormalStream g(31337);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = normal_cdf(g());
    counts[std::min(bins - 1, static_cast<std::size_t>(u * double(bins)))] += 1.0;
  }
  const double e = double(n) / double(bins);
  double chi2 = 0.0;
  for (double c : counts) chi2 += (c - e) * (c - e) / e;
  EXPECT_LT(chi2, 103.4);  // chi-square with 63 degrees of freedom, 0.1 % critical value
}

}  // namespace
}  // namespace nf::sim
