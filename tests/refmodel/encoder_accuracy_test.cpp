// The encoder refmodel's CORDIC against a double-precision atan2 and hypot of the same (corrected)
// integer inputs. The bound of the issue: |phase error| <= 2 LSB (2^16 per period) for every input
// whose magnitude is between 10 % and 100 % of full scale (full scale: 32768 input LSB), shown
// exhaustively on dense sets and on 10^6 random inputs. The worst errors found are printed and
// recorded as test properties (docs/encoder.md quotes them).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>

#include "refmodel/encoder/encoder_interp.hpp"

namespace nf::ref::encoder {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFullScale = 32768.0;
constexpr double kRMin = 0.1 * kFullScale;  // 3276.8
constexpr double kRMax = 1.0 * kFullScale;
constexpr double kPhaseBound = 2.0;      // LSB of 2^16 per period
constexpr double kMagnitudeBound = 1.5;  // input LSB (documented figure, not in the contract)

// Phase error of the refmodel against the exact atan2, in LSB, wrapped into [-32768, 32768).
double phase_error(std::int32_t s, std::int32_t c) {
  const Polar p = cordic_vector(s, c);
  const double exact = std::atan2(static_cast<double>(s), static_cast<double>(c)) / (2 * kPi) * 65536.0;
  return std::remainder(static_cast<double>(p.phase) - exact, 65536.0);
}

double magnitude_error(std::int32_t s, std::int32_t c) {
  const Polar p = cordic_vector(s, c);
  const double exact = std::hypot(static_cast<double>(s), static_cast<double>(c));
  return static_cast<double>(magnitude(p.x)) - std::min(exact, 65535.0);
}

struct Worst {
  double phase = 0;
  double mag = 0;
  std::int32_t s = 0, c = 0;
  std::uint64_t count = 0;
  void take(std::int32_t si, std::int32_t ci) {
    ++count;
    const double e = std::fabs(phase_error(si, ci));
    if (e > phase) {
      phase = e;
      s = si;
      c = ci;
    }
    mag = std::max(mag, std::fabs(magnitude_error(si, ci)));
  }
  void report(const char* what) const {
    std::cout << what << ": " << count << " inputs, worst phase error " << phase << " LSB at (sin " << s << ", cos "
              << c << "), worst magnitude error " << mag << " LSB\n";
    ::testing::Test::RecordProperty(std::string(what) + "_worst_phase_lsb", std::to_string(phase));
    ::testing::Test::RecordProperty(std::string(what) + "_worst_magnitude_lsb", std::to_string(mag));
  }
};

bool in_band(std::int64_t s, std::int64_t c) {
  const double r = std::hypot(static_cast<double>(s), static_cast<double>(c));
  return r >= kRMin && r <= kRMax;
}

TEST(EncoderTraits, TablesAreTheRoundedExactValues) {
  for (int i = 0; i < Traits::kIterations; ++i) {
    const double exact = std::atan(std::ldexp(1.0, -i)) / (2 * kPi) * std::ldexp(1.0, Traits::kAngleBits);
    EXPECT_EQ(Traits::kAtan[static_cast<std::size_t>(i)], std::lround(exact)) << "iteration " << i;
  }
  double k = 1;
  for (int i = 0; i < Traits::kIterations; ++i) k *= std::sqrt(1 + std::ldexp(1.0, -2 * i));
  EXPECT_EQ(Traits::kInvGain, std::lround(std::ldexp(1.0, Traits::kInvGainFracBits) / k));
}

// Every integer point of a 16-LSB grid over the square of full scale whose magnitude is in band:
// about 13 million inputs.
TEST(EncoderAccuracy, DenseGridExhaustive) {
  Worst w;
  for (std::int32_t s = -32768; s <= 32767; s += 16) {
    for (std::int32_t c = -32768; c <= 32767; c += 16) {
      if (in_band(s, c)) w.take(s, c);
    }
  }
  w.report("grid16");
  EXPECT_GT(w.count, 10'000'000U);
  EXPECT_LE(w.phase, kPhaseBound);
  EXPECT_LE(w.mag, kMagnitudeBound);
}

// Every integer point in the innermost ring, 10 % of full scale to 10 % + 48 LSB, where the fixed-point
// rounding matters most (about a million inputs).
TEST(EncoderAccuracy, InnerRingExhaustive) {
  Worst w;
  const auto rmax = static_cast<std::int32_t>(kRMin + 48);
  for (std::int32_t s = -rmax; s <= rmax; ++s) {
    for (std::int32_t c = -rmax; c <= rmax; ++c) {
      const double r = std::hypot(static_cast<double>(s), static_cast<double>(c));
      if (r >= kRMin && r <= kRMin + 48) w.take(s, c);
    }
  }
  w.report("inner_ring");
  EXPECT_GT(w.count, 900'000U);
  EXPECT_LE(w.phase, kPhaseBound);
  EXPECT_LE(w.mag, kMagnitudeBound);
}

// Octant boundaries and zero crossings: every in-band point on the axes and on both diagonals, and
// their immediate neighbours (one LSB off the line).
TEST(EncoderAccuracy, OctantBoundariesExhaustive) {
  Worst w;
  for (std::int32_t r = static_cast<std::int32_t>(std::ceil(kRMin / std::sqrt(2.0))); r <= 32767; ++r) {
    for (std::int32_t d = -1; d <= 1; ++d) {
      const std::int32_t pts[8][2] = {{r, d},     {-r, d},     {d, r},      {d, -r},
                                      {r, r + d}, {-r, r + d}, {r, -r + d}, {-r, -r + d}};
      for (const auto& p : pts) {
        if (in_band(p[0], p[1])) w.take(p[0], p[1]);
      }
    }
  }
  w.report("octant_boundaries");
  EXPECT_LE(w.phase, kPhaseBound);
  EXPECT_LE(w.mag, kMagnitudeBound);
}

// Every one of the 2^16 phase codes, at 10 %, 50 % and 100 % of full scale (the nearest integer
// point to the exact angle).
TEST(EncoderAccuracy, EveryPhaseCodeAtThreeRadii) {
  Worst w;
  for (const double r : {kRMin + 1.0, 0.5 * kFullScale, kFullScale - 1.0}) {
    for (int k = 0; k < 65536; ++k) {
      const double a = 2 * kPi * k / 65536.0;
      const auto s = static_cast<std::int32_t>(std::lround(r * std::sin(a)));
      const auto c = static_cast<std::int32_t>(std::lround(r * std::cos(a)));
      if (in_band(s, c)) w.take(s, c);
    }
  }
  w.report("phase_codes");
  EXPECT_EQ(w.count, 3U * 65536U);
  EXPECT_LE(w.phase, kPhaseBound);
}

// 10^6 random inputs, magnitude uniform in [10 %, 100 %] of full scale, angle uniform. Fixed seed:
// the same million inputs every run (the exhaustive sets above carry the proof; this is the
// issue's random cross-check).
TEST(EncoderAccuracy, MillionRandomInputs) {
  std::mt19937_64 rng(20260313);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Worst w;
  while (w.count < 1'000'000U) {
    const double r = kRMin + unit(rng) * (kRMax - kRMin);
    const double a = 2 * kPi * unit(rng);
    const auto s = static_cast<std::int32_t>(std::lround(r * std::sin(a)));
    const auto c = static_cast<std::int32_t>(std::lround(r * std::cos(a)));
    if (in_band(s, c)) w.take(s, c);
  }
  w.report("random");
  EXPECT_LE(w.phase, kPhaseBound);
  EXPECT_LE(w.mag, kMagnitudeBound);
}

// Beyond full scale (gain correction can raise a corrected value to the 17-bit limit): the
// CORDIC must not overflow anywhere in its input range; the phase stays within the bound and
// the magnitude saturates at 65535.
TEST(EncoderAccuracy, WholeSeventeenBitRangeDoesNotOverflow) {
  Worst w;
  for (std::int32_t s = -65536; s <= 65535; s += 64) {
    for (std::int32_t c = -65536; c <= 65535; c += 64) {
      if (std::hypot(static_cast<double>(s), static_cast<double>(c)) >= kRMin) w.take(s, c);
    }
  }
  for (const auto& p : {std::array<std::int32_t, 2>{-65536, -65536},
                        {65535, 65535},
                        {-65536, 65535},
                        {65535, -65536},
                        {0, -65536},
                        {-65536, 0}}) {
    w.take(p[0], p[1]);
    EXPECT_EQ(magnitude(cordic_vector(p[0], p[1]).x), 65535);
  }
  w.report("full_17bit_range");
  EXPECT_LE(w.phase, kPhaseBound);
  EXPECT_LE(w.mag, kMagnitudeBound);  // includes the saturation at 65535
}

// The y registers shrink with the iterations (Traits::y_bits): the refmodel, like the RTL, wraps y
// to those widths. Here the same CORDIC without any wrap, on 64-bit integers, gives the same phase
// and x everywhere in the 17-bit input range, so the narrower registers never overflow.
TEST(EncoderAccuracy, NarrowYRegistersNeverWrap) {
  std::uint64_t n = 0;
  for (std::int32_t s = -65536; s <= 65535; s += 97) {
    for (std::int32_t c = -65536; c <= 65535; c += 101) {
      std::int64_t x = std::int64_t{c} * 32, y = std::int64_t{s} * 32, z = 0;
      if (c < 0) {
        x = ~x;
        y = ~y;
        z = 1 << 19;
      }
      for (int i = 0; i < Traits::kIterations; ++i) {
        const std::int64_t xs = x >> i, ys = y >> i;
        const std::int64_t a = Traits::kAtan[static_cast<std::size_t>(i)];
        if (y >= 0) {
          x += ys, y -= xs, z += a;
        } else {
          x -= ys, y += xs, z -= a;
        }
      }
      const Polar p = cordic_vector(s, c);
      ASSERT_EQ(p.x, x) << s << " " << c;
      ASSERT_EQ(p.phase, static_cast<std::uint16_t>(((z + 8) >> 4) & 0xFFFF)) << s << " " << c;
      ++n;
    }
  }
  EXPECT_GT(n, 1'500'000U);
}

}  // namespace
}  // namespace nf::ref::encoder
