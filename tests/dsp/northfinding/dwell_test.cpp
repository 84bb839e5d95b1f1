// Dwell preprocessing: robust means (median/MAD rejection), segmentation of a synthetic log with
// turns, settling transients, a short stop, outliers and an encoder that wraps at 0/360 deg, and
// the whole reduction feeding the solver.
#include "dsp/northfinding/dwell.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "dsp/math/earth.hpp"
#include "dsp/northfinding/general_solver.hpp"
#include "tests/dsp/northfinding/solver_fixtures.hpp"

namespace nf::dsp {
namespace {

using test::kLatitude39;

// --- robust_mean -------------------------------------------------------------------------------

double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }
double sigma_of_mean_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / (v.size() - 1) / v.size());
}

std::vector<double> gaussian_samples(std::size_t n, double mean, double sigma, std::uint64_t seed) {
  test::Gaussian g(seed);
  std::vector<double> v(n);
  for (double& x : v) x = mean + sigma * g();
  return v;
}

TEST(RobustMean, RejectsInjectedOutliersAndKeepsEveryGaussianSample) {
  // 1000 samples of N(5, 1) (none beyond 4 sigma with this seed) and 10 spikes of 50..1000.
  const std::vector<double> clean = gaussian_samples(1000, 5.0, 1.0, 31);
  std::vector<double> x = clean;
  for (int i = 0; i < 10; ++i) x.insert(x.begin() + 97 * i, 50.0 + 100.0 * i);
  const Expected<RobustMean> r = robust_mean(x.data(), x.size(), 5.0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rejected, 10U);
  EXPECT_EQ(r->kept, 1000U);
  // What is left is exactly the clean set: its mean and its standard error.
  EXPECT_NEAR(r->mean, mean_of(clean), 1e-12);
  EXPECT_NEAR(r->sigma_of_mean, sigma_of_mean_of(clean), 1e-15);
  // ... which estimate the truth: within 5 standard errors, and sigma within 10 %.
  EXPECT_NEAR(r->mean, 5.0, 5.0 / std::sqrt(1000.0));
  EXPECT_NEAR(r->sigma_of_mean * std::sqrt(1000.0), 1.0, 0.1);
}

TEST(RobustMean, SurvivesThirtyPercentOneSidedContamination) {
  // Median and MAD break down only at 50 %: 300 of 1000 samples at +100 (a stuck reading).
  std::vector<double> clean = gaussian_samples(700, 0.0, 1.0, 32);
  std::vector<double> x = clean;
  x.insert(x.end(), 300, 100.0);
  const Expected<RobustMean> r = robust_mean(x.data(), x.size(), 5.0);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rejected, 300U);
  EXPECT_NEAR(r->mean, mean_of(clean), 1e-12);
  // The plain mean would be 30.
  EXPECT_LT(std::abs(r->mean), 0.2);
}

TEST(RobustMean, HandComputedSmallSets) {
  // Odd count: median 3, |dev| = {2, 1, 0, 1, 97}, MAD 1, limit 5 * 1.4826: 100 goes.
  const std::vector<double> a{1.0, 2.0, 3.0, 4.0, 100.0};
  const auto ra = robust_mean(a.data(), a.size(), 5.0);
  ASSERT_TRUE(ra);
  EXPECT_EQ(ra->rejected, 1U);
  EXPECT_DOUBLE_EQ(ra->mean, 2.5);
  EXPECT_NEAR(ra->sigma_of_mean, std::sqrt((2.25 + 0.25 + 0.25 + 2.25) / 3.0 / 4.0), 1e-15);
  // Quantized gyro: more than half the samples equal the median, MAD = 0; the scale falls back to
  // 1.2533 * mean |dev| = 1.2533 * 50 / 8, limit 39.2: 50 goes, 2 stays.
  const std::vector<double> q{1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 2.0, 50.0};
  const auto rq = robust_mean(q.data(), q.size(), 5.0);
  ASSERT_TRUE(rq);
  EXPECT_EQ(rq->rejected, 1U);
  EXPECT_DOUBLE_EQ(rq->mean, 8.0 / 7.0);
  // All equal: everything kept, sigma 0. One sample: kept, sigma 0.
  const std::vector<double> same(5, 3.0);
  const auto rs = robust_mean(same.data(), same.size(), 5.0);
  ASSERT_TRUE(rs);
  EXPECT_EQ(rs->kept, 5U);
  EXPECT_EQ(rs->mean, 3.0);
  EXPECT_EQ(rs->sigma_of_mean, 0.0);
  const double one = -2.0;
  const auto r1 = robust_mean(&one, 1, 5.0);
  ASSERT_TRUE(r1);
  EXPECT_EQ(r1->kept, 1U);
  EXPECT_EQ(r1->mean, -2.0);
  EXPECT_EQ(r1->sigma_of_mean, 0.0);
  // Even count: median is the mean of the middle two (2.5); |dev| = {1.5, 0.5, 0.5, 1.5}.
  const std::vector<double> e{1.0, 2.0, 3.0, 4.0};
  const auto re = robust_mean(e.data(), e.size(), 0.5 / 1.4826 + 1e-9);  // limit just above 0.5
  ASSERT_TRUE(re);
  EXPECT_EQ(re->kept, 2U);
  EXPECT_DOUBLE_EQ(re->mean, 2.5);
}

TEST(RobustMean, Refusals) {
  const std::vector<double> v{1.0, std::nan(""), 3.0};
  EXPECT_EQ(robust_mean(v.data(), 0, 5.0).error().field, "samples");
  EXPECT_EQ(robust_mean(nullptr, 3, 5.0).error().field, "samples");
  EXPECT_EQ(robust_mean(v.data(), v.size(), 5.0).error().field, "samples[1]");
  EXPECT_EQ(robust_mean(v.data(), 1, 0.0).error().field, "outlier_k");
  EXPECT_EQ(robust_mean(v.data(), 1, std::nan("")).error().field, "outlier_k");
}

// --- a synthetic log ---------------------------------------------------------------------------

constexpr double kRateHz = 128.0;  // a power of two: t = i / 128 is exact, so settle_s cuts exactly
constexpr double kTurnS = 2.0;
constexpr double kRestS = 30.0;
constexpr double kNoise = 1e-6;  // rad/s per sample (0.2 deg/h at 128 Hz: an ARW of 0.0003 deg/sqrt(h))

struct Rest {
  std::size_t begin = 0;  // first sample of the rest (the dial arrived)
  std::size_t end = 0;    // one past its last sample
  double dial = 0.0;
};

struct SyntheticLog {
  SampleLog log;
  std::vector<Rest> rests;  // the real dwells, in order
  std::vector<std::size_t> spikes;
};

// Dwells at `dials` (the first at dial 0, wrapped like an encoder: samples just below 360 deg),
// linear turns between them, a settling transient after each arrival, a 4 s stop mid-way through
// the second turn (too short to be a dwell), three spikes in the second dwell. g_y rates from
// model_rate at heading K on a base tilted (3, -2) deg, with the inclinometer's own noise.
SyntheticLog make_log(double k, const std::vector<double>& dials, std::uint64_t seed) {
  test::Gaussian g(seed);
  SyntheticLog s;
  SampleLog& log = s.log;
  const double pitch = deg_to_rad(3.0), roll = deg_to_rad(-2.0), bias = 2e-6;
  const auto push = [&](double dial, double extra_rate) {
    const double t = static_cast<double>(log.size()) / kRateHz;
    log.t_s.push_back(t);
    // Encoder jitter of at most +-0.0008 deg: inside the 0.002 deg rest tolerance.
    log.dial_rad.push_back(wrap_two_pi(dial + deg_to_rad(0.0004) * std::clamp(g(), -2.0, 2.0)));
    log.pitch_rad.push_back(pitch + deg_to_rad(0.002) * g());
    log.roll_rad.push_back(roll + deg_to_rad(0.002) * g());
    log.rate_radps[axis_index(GyroAxis::Y)].push_back(model_rate(GyroAxis::Y, k, kLatitude39, dial, pitch, roll) +
                                                      bias + kNoise * g() + extra_rate);
  };
  const auto rest = [&](double dial, double seconds) {
    Rest r{log.size(), 0, dial};
    const auto n = static_cast<std::size_t>(seconds * kRateHz);
    for (std::size_t i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / kRateHz;
      // Settling: a decaying oscillation of the table, 50 deg/h at first, gone after ~1 s.
      push(dial, dph_to_radps(50.0) * std::exp(-t / 0.2) * std::cos(kTwoPi * 3.0 * t));
    }
    r.end = log.size();
    return r;
  };
  const auto turn = [&](double from, double to) {
    const auto n = static_cast<std::size_t>(kTurnS * kRateHz);
    for (std::size_t i = 1; i < n; ++i) push(from + (to - from) * static_cast<double>(i) / n, 0.0);
  };
  double at = dials.front();
  s.rests.push_back(rest(at, kRestS));
  for (std::size_t d = 1; d < dials.size(); ++d) {
    if (d == 2) {
      const double mid = 0.5 * (at + dials[d]);
      turn(at, mid);
      rest(mid, 4.0);  // settles 2 s, leaves 2 s < min_dwell_s: not a dwell
      at = mid;
    }
    turn(at, dials[d]);
    at = dials[d];
    s.rests.push_back(rest(at, kRestS));
  }
  for (std::size_t offset : {900U, 1500U, 2222U}) {
    const std::size_t i = s.rests[1].begin + offset;
    log.rate_radps[axis_index(GyroAxis::Y)][i] += dph_to_radps(200.0);
    s.spikes.push_back(i);
  }
  return s;
}

const std::vector<double> kDials = test::degrees_to_rad({0.0, 90.0, 180.0, 270.0});

TEST(SegmentDwells, FindsEveryDwellAndDropsTurnsSettlingAndShortStops) {
  const SyntheticLog s = make_log(deg_to_rad(123.0), kDials, 41);
  DwellOptions o;  // settle 2 s, tolerance 0.002 deg, min dwell 5 s
  const std::vector<DwellSpan> spans = segment_dwells(s.log, o);
  ASSERT_EQ(spans.size(), 4U);
  const auto settle = static_cast<std::size_t>(o.settle_s * kRateHz);
  for (std::size_t i = 0; i < spans.size(); ++i) {
    EXPECT_EQ(spans[i].begin, s.rests[i].begin + settle) << i;
    EXPECT_EQ(spans[i].end, s.rests[i].end) << i;
    EXPECT_NEAR(wrap_pi(spans[i].dial_rad - kDials[i]), 0.0, deg_to_rad(0.0001)) << i;
  }
}

TEST(SegmentDwells, SettleAndMinimumDwellOptionsAct) {
  const SyntheticLog s = make_log(deg_to_rad(123.0), kDials, 42);
  DwellOptions o;
  o.settle_s = 0.0;
  o.min_dwell_s = 3.0;  // now the 4 s stop is a dwell too
  const std::vector<DwellSpan> spans = segment_dwells(s.log, o);
  ASSERT_EQ(spans.size(), 5U);
  EXPECT_EQ(spans[0].begin, 0U);
  o.min_dwell_s = 40.0;  // longer than any rest
  EXPECT_TRUE(segment_dwells(s.log, o).empty());
}

// The drift-cancelling order visits one dial twice in a row (0-180-180-0): the dial never moves
// between the two dwells, and only the log's position numbers tell them apart.
TEST(SegmentDwells, PositionNumbersSplitConsecutiveDwellsAtOneDial) {
  SampleLog log;
  const auto push = [&log](double dial_deg, int position) {
    log.t_s.push_back(static_cast<double>(log.size()) / kRateHz);
    log.dial_rad.push_back(deg_to_rad(dial_deg));
    log.pitch_rad.push_back(0.0);
    log.roll_rad.push_back(0.0);
    log.rate_radps[axis_index(GyroAxis::Y)].push_back(1e-5 * position);
    log.position.push_back(position);
  };
  const auto n = static_cast<int>(10.0 * kRateHz);  // 10 s rests
  for (int i = 0; i < n; ++i) push(0.0, 0);
  for (int i = 0; i < n; ++i) push(0.0, 1);                      // same dial, next position
  for (int i = 1; i <= n / 5; ++i) push(90.0 * i / (n / 5), 2);  // a 2 s turn to 90
  for (int i = 0; i < n; ++i) push(90.0, 2);
  for (int i = 0; i < n; ++i) push(90.0, 3);
  DwellOptions o;  // settle 2 s, min dwell 5 s
  const std::vector<DwellSpan> spans = segment_dwells(log, o);
  ASSERT_EQ(spans.size(), 4U);
  const auto settle = static_cast<std::size_t>(o.settle_s * kRateHz), rest = static_cast<std::size_t>(n);
  const std::size_t rest2 = 2 * rest + rest / 5 - 1;  // the sample the dial reaches 90 deg
  EXPECT_EQ(spans[0].begin, settle);
  EXPECT_EQ(spans[0].end, rest);
  EXPECT_EQ(spans[1].begin, rest);  // nothing to settle: the dial did not move
  EXPECT_EQ(spans[1].end, 2 * rest);
  EXPECT_EQ(spans[2].begin, rest2 + settle);
  EXPECT_EQ(spans[3].begin, 3 * rest + rest / 5);
  EXPECT_EQ(spans[3].end, log.size());
  const auto positions = reduce_log(log, o);
  ASSERT_TRUE(positions);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(*(*positions)[i].rate_radps[1], 1e-5 * static_cast<double>(i), 1e-15) << i;
  // Without the numbers the two rests at each dial are one dwell each.
  SampleLog unnumbered = log;
  unnumbered.position.clear();
  EXPECT_EQ(segment_dwells(unnumbered, o).size(), 2U);
  // Numbers of another length are refused.
  SampleLog short_numbers = log;
  short_numbers.position.pop_back();
  EXPECT_EQ(reduce_log(short_numbers, o).error().field, "position");
}

TEST(SummarizeDwell, MeansSigmasDurationAndTime) {
  const SyntheticLog s = make_log(deg_to_rad(123.0), kDials, 43);
  DwellOptions o;
  const std::vector<DwellSpan> spans = segment_dwells(s.log, o);
  ASSERT_EQ(spans.size(), 4U);
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const Expected<PositionMeasurement> m = summarize_dwell(s.log, spans[i], o);
    ASSERT_TRUE(m) << m.error().message;
    const double n = static_cast<double>(spans[i].end - spans[i].begin);
    EXPECT_DOUBLE_EQ(m->duration_s, n / kRateHz);
    EXPECT_DOUBLE_EQ(m->mid_time_s, (spans[i].begin + spans[i].end - 1) / 2.0 / kRateHz);
    const double truth =
        model_rate(GyroAxis::Y, deg_to_rad(123.0), kLatitude39, kDials[i], deg_to_rad(3.0), deg_to_rad(-2.0)) + 2e-6;
    const double sigma = *m->sigma_radps[axis_index(GyroAxis::Y)];
    EXPECT_NEAR(sigma * std::sqrt(n), kNoise, 0.05 * kNoise) << i;  // the sample sigma of white noise
    EXPECT_NEAR(*m->rate_radps[axis_index(GyroAxis::Y)], truth, 5.0 * kNoise / std::sqrt(n)) << i;
    EXPECT_NEAR(m->pitch_rad, deg_to_rad(3.0), deg_to_rad(0.001));
    EXPECT_NEAR(m->roll_rad, deg_to_rad(-2.0), deg_to_rad(0.001));
    EXPECT_NEAR(wrap_pi(m->dial_rad - kDials[i]), 0.0, deg_to_rad(0.0001));
    EXPECT_FALSE(m->has(GyroAxis::X));
  }
  // The spikes of the second dwell are rejected, and nothing else: its mean is that of the others.
  const std::vector<double>& rate = s.log.rate_radps[axis_index(GyroAxis::Y)];
  double sum = 0.0;
  std::size_t kept = 0;
  for (std::size_t i = spans[1].begin; i < spans[1].end; ++i)
    if (std::find(s.spikes.begin(), s.spikes.end(), i) == s.spikes.end()) {
      sum += rate[i];
      ++kept;
    }
  const auto with = summarize_dwell(s.log, spans[1], o);
  ASSERT_TRUE(with);
  EXPECT_NEAR(*with->rate_radps[1], sum / static_cast<double>(kept), 1e-18);
  EXPECT_GT(
      std::abs(sum / static_cast<double>(kept) - mean_of({rate.begin() + static_cast<std::ptrdiff_t>(spans[1].begin),
                                                          rate.begin() + static_cast<std::ptrdiff_t>(spans[1].end)})),
      1e-7);  // the plain mean would be off by 3 spikes / 3584 samples
  // Refusals.
  EXPECT_EQ(summarize_dwell(s.log, {10, 5, 0.0}, o).error().field, "span");
  EXPECT_EQ(summarize_dwell(s.log, {0, s.log.size() + 1, 0.0}, o).error().field, "span");
  SampleLog bad = s.log;
  bad.pitch_rad[spans[2].begin + 7] = std::nan("");
  EXPECT_EQ(summarize_dwell(bad, spans[2], o).error().field, "pitch_rad[" + std::to_string(spans[2].begin + 7) + "]");
  o.outlier_k = -1.0;
  EXPECT_EQ(summarize_dwell(s.log, spans[0], o).error().field, "outlier_k");
}

TEST(ReduceLog, EndToEndIntoTheSolver) {
  for (double k_deg : {5.0, 123.0, 250.0}) {
    const double k = deg_to_rad(k_deg);
    const SyntheticLog s = make_log(k, kDials, 44 + static_cast<std::uint64_t>(k_deg));
    const Expected<std::vector<PositionMeasurement>> pos = reduce_log(s.log, DwellOptions{});
    ASSERT_TRUE(pos) << pos.error().message;
    ASSERT_EQ(pos->size(), 4U);
    const Expected<Solution> sol = solve_heading(*pos, test::known_latitude(kLatitude39));
    ASSERT_TRUE(sol) << sol.error().message;
    // Theory: four equally spaced dials, sigma_K = sigma_mean / (wN sqrt(2)), sigma_mean = noise / sqrt(n).
    const double n = 28.0 * kRateHz;
    const double expected_sigma = kNoise / std::sqrt(n) / (kEarthRateRadps * std::cos(kLatitude39) * std::sqrt(2.0));
    EXPECT_NEAR(sol->sigma_heading_rad / expected_sigma, 1.0, 0.05) << k_deg;
    EXPECT_LT(std::abs(wrap_pi(sol->heading_rad - k)), 5.0 * sol->sigma_heading_rad) << k_deg;
    EXPECT_NEAR(*sol->bias_radps[1], 2e-6, 5.0 * *sol->sigma_bias_radps[1]);
  }
}

TEST(ReduceLog, RefusesBadLogsNamingTheField) {
  const SyntheticLog s = make_log(1.0, kDials, 45);
  DwellOptions o;
  SampleLog short_dial = s.log;
  short_dial.dial_rad.pop_back();
  EXPECT_EQ(reduce_log(short_dial, o).error().field, "dial_rad");
  SampleLog no_axis = s.log;
  no_axis.rate_radps[1].clear();
  EXPECT_EQ(reduce_log(no_axis, o).error().field, "rate_radps");
  EXPECT_EQ(reduce_log(SampleLog{}, o).error().field, "t_s");
  SampleLog backwards = s.log;
  backwards.t_s[100] = backwards.t_s[99];
  EXPECT_EQ(reduce_log(backwards, o).error().field, "t_s[100]");
  SampleLog nan_rate = s.log;
  nan_rate.rate_radps[1][12] = std::nan("");
  EXPECT_EQ(reduce_log(nan_rate, o).error().field, "rate_radps.y[12]");
  SampleLog moving = s.log;  // the dial never rests
  for (std::size_t i = 0; i < moving.size(); ++i) moving.dial_rad[i] = 0.01 * static_cast<double>(i);
  EXPECT_EQ(reduce_log(moving, o).error().field, "dial_rad");
  for (auto [field, change] : std::vector<std::pair<const char*, void (*)(DwellOptions&)>>{
           {"settle_s", [](DwellOptions& d) { d.settle_s = -1.0; }},
           {"dial_tolerance_rad", [](DwellOptions& d) { d.dial_tolerance_rad = 0.0; }},
           {"min_dwell_s", [](DwellOptions& d) { d.min_dwell_s = std::nan(""); }},
           {"outlier_k", [](DwellOptions& d) { d.outlier_k = 0.0; }}}) {
    DwellOptions bad;
    change(bad);
    EXPECT_EQ(check_dwell_options(bad)->field, field);
    EXPECT_EQ(reduce_log(s.log, bad).error().field, field);
  }
}

}  // namespace
}  // namespace nf::dsp
