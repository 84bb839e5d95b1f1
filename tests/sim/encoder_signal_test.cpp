// The encoder signal model: each error term shows up as its definition says, noise and
// quantization have the stated statistics, the index comes once per revolution, and an ideal
// signal through the bit-accurate interpolator (refmodel) gives the dial angle.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "refmodel/encoder/encoder_interp.hpp"
#include "sim/encoder_signal.hpp"

namespace nf::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Dial angle of electrical angle t (with phase0 = 0).
double dial_of(const EncoderSignal& e, double t) { return t / e.spec().lines_per_rev; }

TEST(EncoderSignal, IdealSignalIsSinAndCosOfLinesTimesDialAngle) {
  EncoderSignal e(EncoderSignalSpec{}, 1);
  EXPECT_EQ(e.spec().lines_per_rev, 2048);
  for (int k = 0; k < 1000; ++k) {
    const double dial = 0.00123 * k;
    const double t = 2048 * dial;
    const EncoderSample s = e.sample(dial);  // no noise by default
    EXPECT_LE(std::fabs(s.sin - 24000 * std::sin(t)), 0.5);
    EXPECT_LE(std::fabs(s.cos - 24000 * std::cos(t)), 0.5);
    EXPECT_DOUBLE_EQ(e.ideal_counts(dial), t / kTwoPi * 65536);
  }
}

// Offsets are the means over a period, the gain mismatch the amplitude ratio, the quadrature
// error the phase of cos relative to sin: recovered from one period of samples by least squares
// on sin(t), cos(t).
TEST(EncoderSignal, ErrorTermsAreWhatTheyAreCalled) {
  EncoderSignalSpec spec;
  spec.amplitude_lsb = 20000;
  spec.sin_offset_lsb = 1000;
  spec.cos_offset_lsb = -700;
  spec.gain_mismatch = 0.05;
  spec.quadrature_rad = 3.0 * kTwoPi / 360;
  EncoderSignal e(spec, 1);
  const int n = 4096;
  double ms = 0, mc = 0, ss = 0, sc = 0, cs = 0, cc = 0;
  for (int k = 0; k < n; ++k) {
    const double t = kTwoPi * k / n;
    const EncoderSample s = e.sample(dial_of(e, t));
    ms += s.sin;
    mc += s.cos;
    ss += s.sin * std::sin(t) * 2;
    sc += s.sin * std::cos(t) * 2;
    cs += s.cos * std::sin(t) * 2;
    cc += s.cos * std::cos(t) * 2;
  }
  EXPECT_NEAR(ms / n, 1000, 0.1);
  EXPECT_NEAR(mc / n, -700, 0.1);
  EXPECT_NEAR(std::hypot(ss, sc) / n, 20000, 0.5);
  EXPECT_NEAR(std::hypot(cs, cc) / n, 21000, 0.5);
  EXPECT_NEAR(std::atan2(sc, ss), 0, 1e-4);  // sin channel: sin(t)
  // cos channel: cos(t + q) = cos q cos t - sin q sin t
  EXPECT_NEAR(std::atan2(-cs, cc), spec.quadrature_rad, 1e-4);
}

TEST(EncoderSignal, HarmonicsHaveTheirRelativeAmplitude) {
  EncoderSignalSpec spec;
  spec.amplitude_lsb = 20000;
  spec.harmonic3 = 0.01;
  spec.harmonic3_phase_rad = 0.7;
  spec.harmonic2 = 0.004;
  EncoderSignal e(spec, 1);
  const int n = 4096;
  double s3 = 0, c3 = 0, s2 = 0, c2 = 0;
  for (int k = 0; k < n; ++k) {
    const double t = kTwoPi * k / n;
    const double v = e.sin_analog(dial_of(e, t));
    s3 += v * std::sin(3 * t) * 2 / n;
    c3 += v * std::cos(3 * t) * 2 / n;
    s2 += v * std::sin(2 * t) * 2 / n;
    c2 += v * std::cos(2 * t) * 2 / n;
  }
  EXPECT_NEAR(std::hypot(s3, c3), 200, 1e-6);
  EXPECT_NEAR(std::atan2(c3, s3), 0.7, 1e-9);
  EXPECT_NEAR(std::hypot(s2, c2), 80, 1e-6);
}

TEST(EncoderSignal, NoiseHasItsSigmaAndIsReproducibleFromTheSeed) {
  EncoderSignalSpec spec;
  spec.noise_lsb = 4.0;
  EncoderSignal a(spec, 42), b(spec, 42), c(spec, 43);
  double sum2 = 0;
  int n = 0, differs = 0;
  for (int k = 0; k < 100000; ++k) {
    const double dial = 1e-5 * k;
    const EncoderSample sa = a.sample(dial), sb = b.sample(dial), sc = c.sample(dial);
    ASSERT_EQ(sa.sin, sb.sin);
    ASSERT_EQ(sa.cos, sb.cos);
    differs += (sa.sin != sc.sin) ? 1 : 0;
    const double d = sa.sin - a.sin_analog(dial);
    sum2 += d * d;
    ++n;
  }
  // sigma^2 + 1/12 of the quantization.
  EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(16.0 + 1.0 / 12), 0.05);
  EXPECT_GT(differs, 50000);
}

TEST(EncoderSignal, QuantizationAndClipping) {
  EncoderSignalSpec spec;
  spec.adc_bits = 12;          // LSB of 16 in the 16-bit sample
  spec.amplitude_lsb = 40000;  // beyond full scale: clipped
  EncoderSignal e(spec, 1);
  bool clipped_hi = false, clipped_lo = false;
  for (int k = 0; k < 5000; ++k) {
    const EncoderSample s = e.sample(dial_of(e, kTwoPi * k / 5000));
    ASSERT_EQ(s.sin % 16, 0);
    ASSERT_EQ(s.cos % 16, 0);
    clipped_hi = clipped_hi || s.sin == 32752;
    clipped_lo = clipped_lo || s.sin == -32768;
  }
  EXPECT_TRUE(clipped_hi);
  EXPECT_TRUE(clipped_lo);
}

TEST(EncoderSignal, IndexOncePerRevolutionForItsWidth) {
  EncoderSignalSpec spec;
  spec.index_dial_rad = 1.0;
  spec.index_width_periods = 0.5;
  EncoderSignal e(spec, 1);
  const int per_rev = 2048 * 64;  // 64 samples per signal period
  int high = 0, rising = 0;
  bool prev = e.index_at(0);
  for (int k = 1; k <= 3 * per_rev; ++k) {
    const bool on = e.index_at(kTwoPi * k / per_rev);
    high += on ? 1 : 0;
    rising += (on && !prev) ? 1 : 0;
    prev = on;
  }
  EXPECT_EQ(rising, 3);
  EXPECT_NEAR(high, 3 * 32, 3);  // half a period of 64 samples, three times
  EXPECT_TRUE(e.index_at(1.0 + 1e-6));
  EXPECT_FALSE(e.index_at(1.0 - 1e-6));
}

// An ideal encoder through the bit-accurate interpolator: the position follows the ideal counts
// (the dial angle) over a full revolution within the interpolator's accuracy.
TEST(EncoderSignal, IdealSignalThroughTheInterpolatorGivesTheDialAngle) {
  EncoderSignal e(EncoderSignalSpec{}, 1);
  nf::ref::encoder::EncoderInterp interp;
  double worst = 0;
  const int n = 2048 * 40;  // 40 samples per signal period, one revolution
  double first = 0;
  for (int k = 0; k <= n; ++k) {
    const double dial = 0.3 + kTwoPi * k / n;
    const EncoderSample s = e.sample(dial);
    nf::ref::encoder::Input in;
    in.valid = true;
    in.sample = {s.sin, s.cos, s.index};
    const auto r = interp.step(in);
    if (k == 0) first = e.ideal_counts(dial) - r.out.position;  // whole periods before the start
    worst = std::max(worst, std::fabs(r.out.position + first - e.ideal_counts(dial)));
  }
  EXPECT_LT(std::fabs(std::remainder(first, 65536.0)), 3.0);
  EXPECT_LT(worst, 3.0);  // quantization of the 16-bit samples and the CORDIC's 1.25 LSB
}

}  // namespace
}  // namespace nf::sim
