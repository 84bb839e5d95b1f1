// nf::hls::int_t / uint_t against plain integer arithmetic, exhaustively for small widths: every
// value of every operand, for every pair of widths and signedness in a small set.

#include "nf_hls/int.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>

namespace nf::hls {
namespace {

using detail::fixed_int;
using detail::i128;

// Result types follow the ap_int RType rules.
static_assert(std::is_same_v<decltype(int_t<16>() * uint_t<16>()), int_t<32>>);
static_assert(std::is_same_v<decltype(int_t<16>() + int_t<16>()), int_t<17>>);
static_assert(std::is_same_v<decltype(uint_t<8>() + int_t<8>()), int_t<10>>);
static_assert(std::is_same_v<decltype(uint_t<8>() + uint_t<8>()), uint_t<9>>);
static_assert(std::is_same_v<decltype(uint_t<8>() - uint_t<8>()), int_t<9>>);
static_assert(std::is_same_v<decltype(int_t<8>() / uint_t<4>()), int_t<8>>);
static_assert(std::is_same_v<decltype(uint_t<8>() / int_t<4>()), int_t<9>>);
static_assert(std::is_same_v<decltype(uint_t<8>() % int_t<4>()), uint_t<4>>);
static_assert(std::is_same_v<decltype(int_t<8>() % uint_t<4>()), int_t<5>>);
static_assert(std::is_same_v<decltype(int_t<8>() & uint_t<12>()), int_t<13>>);
static_assert(std::is_same_v<decltype(uint_t<3>() ^ uint_t<12>()), uint_t<12>>);
static_assert(std::is_same_v<decltype(-uint_t<5>()), int_t<6>>);
static_assert(std::is_same_v<decltype(~int_t<5>()), int_t<5>>);
static_assert(std::is_same_v<decltype(int_t<5>() << 3), int_t<5>>);
// A native int is an int_t<32>, an unsigned an uint_t<32>, a bool an uint_t<1>.
static_assert(std::is_same_v<decltype(int_t<8>() + 1), int_t<33>>);
static_assert(std::is_same_v<decltype(uint_t<8>() * 2U), uint_t<40>>);
static_assert(std::is_same_v<decltype(uint_t<8>() + true), uint_t<9>>);

constexpr i128 lo_of(int w, bool s) { return s ? -(i128{1} << (w - 1)) : 0; }
constexpr i128 hi_of(int w, bool s) { return s ? (i128{1} << (w - 1)) - 1 : (i128{1} << w) - 1; }

// The reference: v reduced modulo 2^w into the range of a w-bit type.
constexpr i128 wrap_ref(i128 v, int w, bool s) {
  const i128 m = i128{1} << w;
  i128 r = v % m;
  if (r < 0) r += m;
  if (s && r > hi_of(w, true)) r -= m;
  return r;
}

template <class F>
bool holds_exactly(const F& f, i128 expected) {
  return f.value() == expected && wrap_ref(expected, F::width, F::is_signed) == expected;
}

template <int W1, bool S1, int W2, bool S2>
void check_pair() {
  using A = fixed_int<W1, S1>;
  using B = fixed_int<W2, S2>;
  SCOPED_TRACE(::testing::Message() << (S1 ? "int_t<" : "uint_t<") << W1 << "> op " << (S2 ? "int_t<" : "uint_t<") << W2
                                    << ">");
  int failures = 0;
  for (i128 x = lo_of(W1, S1); x <= hi_of(W1, S1) && failures < 5; ++x) {
    for (i128 y = lo_of(W2, S2); y <= hi_of(W2, S2) && failures < 5; ++y) {
      const A a(static_cast<std::int64_t>(x));
      const B b(static_cast<std::int64_t>(y));
      bool ok = holds_exactly(a + b, x + y) && holds_exactly(a - b, x - y) && holds_exactly(a * b, x * y) &&
                holds_exactly(a & b, x & y) && holds_exactly(a | b, x | y) && holds_exactly(a ^ b, x ^ y);
      ok = ok && ((a < b) == (x < y)) && ((a <= b) == (x <= y)) && ((a == b) == (x == y)) && ((a != b) == (x != y)) &&
           ((a > b) == (x > y)) && ((a >= b) == (x >= y));
      if (y != 0) ok = ok && holds_exactly(a / b, x / y) && holds_exactly(a % b, x % y);
      // Compound assignment wraps into the left operand's width.
      A c = a;
      c += b;
      ok = ok && c.value() == wrap_ref(x + y, W1, S1);
      c = a;
      c -= b;
      ok = ok && c.value() == wrap_ref(x - y, W1, S1);
      c = a;
      c *= b;
      ok = ok && c.value() == wrap_ref(x * y, W1, S1);
      c = a;
      c ^= b;
      ok = ok && c.value() == wrap_ref(x ^ y, W1, S1);
      if (y != 0) {
        c = a;
        c /= b;
        ok = ok && c.value() == wrap_ref(x / y, W1, S1);
        c = a;
        c %= b;
        ok = ok && c.value() == wrap_ref(x % y, W1, S1);
      }
      if (!ok) {
        ++failures;
        ADD_FAILURE() << "x=" << static_cast<long long>(x) << " y=" << static_cast<long long>(y);
      }
    }
  }
}

template <int W1, bool S1, int... W2>
void check_row(std::integer_sequence<int, W2...>) {
  (check_pair<W1, S1, W2, false>(), ...);
  (check_pair<W1, S1, W2, true>(), ...);
}

template <int... W1>
void check_all(std::integer_sequence<int, W1...> widths) {
  (check_row<W1, false>(widths), ...);
  (check_row<W1, true>(widths), ...);
}

TEST(HlsIntExhaustive, BinaryOperatorsMatchExactArithmetic) { check_all(std::integer_sequence<int, 1, 2, 3, 5, 8>{}); }

template <int W, bool S>
void check_unary_and_shift() {
  using T = fixed_int<W, S>;
  SCOPED_TRACE(::testing::Message() << (S ? "int_t<" : "uint_t<") << W << ">");
  // Construction from any integer wraps modulo 2^W.
  for (long long v = -1100; v <= 1100; ++v) {
    ASSERT_EQ(T(v).value(), wrap_ref(v, W, S)) << "v=" << v;
    ASSERT_EQ(T(static_cast<unsigned long long>(v)).value(),
              wrap_ref(static_cast<i128>(static_cast<unsigned long long>(v)), W, S))
        << "v=" << v;
  }
  for (i128 x = lo_of(W, S); x <= hi_of(W, S); ++x) {
    const T a(static_cast<std::int64_t>(x));
    ASSERT_TRUE(holds_exactly(-a, -x));
    ASSERT_EQ((~a).value(), wrap_ref(~x, W, S));
    ASSERT_EQ(!a, x == 0);
    // Widening keeps the value (sign extension for signed, zero extension for unsigned).
    ASSERT_EQ((fixed_int<W + 7, S>(a).value()), x);
    ASSERT_EQ((fixed_int<W + 7, true>(a).value()), x);
    T inc = a;
    ASSERT_EQ((inc++).value(), x);
    ASSERT_EQ(inc.value(), wrap_ref(x + 1, W, S));
    ASSERT_EQ((--inc).value(), x);
    for (int n = -W - 2; n <= W + 2; ++n) {
      // Reference: shift the infinite-precision value, then keep W bits. A negative amount shifts
      // the other way; >> floors (arithmetic shift for signed values).
      const i128 left = n >= 0 ? (n >= W ? 0 : wrap_ref(x * (i128{1} << n), W, S)) : (x >> (-n >= W ? W : -n));
      const i128 right = n >= 0 ? (x >> (n >= W ? W : n)) : (-n >= W ? 0 : wrap_ref(x * (i128{1} << -n), W, S));
      ASSERT_EQ((a << n).value(), left) << "x=" << static_cast<long long>(x) << " n=" << n;
      ASSERT_EQ((a >> n).value(), right) << "x=" << static_cast<long long>(x) << " n=" << n;
      if (n >= 0) {
        // The amount may itself be an nf::hls integer.
        ASSERT_EQ((a << uint_t<4>(n)).value(), left);
        ASSERT_EQ((a >> int_t<5>(n)).value(), right);
        T b = a;
        b <<= n;
        ASSERT_EQ(b.value(), left);
        b = a;
        b >>= n;
        ASSERT_EQ(b.value(), right);
      }
    }
    // Bits and ranges read the two's complement pattern.
    const std::uint64_t pattern = static_cast<std::uint64_t>(wrap_ref(x, W, false));
    int ones = 0;
    for (int i = 0; i < W; ++i) {
      ASSERT_EQ(a[i], ((pattern >> i) & 1U) != 0);
      ones += static_cast<int>((pattern >> i) & 1U);
      for (int lo = 0; lo <= i; ++lo) {
        const std::uint64_t field = (pattern >> lo) & ((std::uint64_t{1} << (i - lo + 1)) - 1);
        ASSERT_EQ(a.range(i, lo), field);
        ASSERT_EQ(a(i, lo), field);
      }
    }
    ASSERT_EQ(a.or_reduce(), pattern != 0);
    ASSERT_EQ(a.and_reduce(), ones == W);
    ASSERT_EQ(a.xor_reduce(), (ones % 2) == 1);
    int clz = 0;
    while (clz < W && ((pattern >> (W - 1 - clz)) & 1U) == 0) ++clz;
    ASSERT_EQ(a.countLeadingZeros(), clz);
  }
}

template <int... W>
void check_unary_all(std::integer_sequence<int, W...>) {
  (check_unary_and_shift<W, false>(), ...);
  (check_unary_and_shift<W, true>(), ...);
}

TEST(HlsIntExhaustive, ConstructionNegationShiftsBitsAndRanges) {
  check_unary_all(std::integer_sequence<int, 1, 2, 3, 4, 5, 6, 7, 8, 9>{});
}

TEST(HlsIntExhaustive, BitAndRangeWritesChangeOnlyTheirBits) {
  for (int v = -128; v < 128; ++v) {
    for (int hi = 0; hi < 8; ++hi) {
      for (int lo = 0; lo <= hi; ++lo) {
        for (unsigned f = 0; f < (1U << (hi - lo + 1)); ++f) {
          int_t<8> a(v);
          a.range(hi, lo) = f;
          const unsigned mask = ((1U << (hi - lo + 1)) - 1) << lo;
          const unsigned expect = (static_cast<unsigned>(v) & 0xFFU & ~mask) | (f << lo);
          ASSERT_EQ(a.value(), wrap_ref(expect, 8, true)) << v << " " << hi << ":" << lo << "=" << f;
          uint_t<8> b(v);
          b(hi, lo) = int_t<9>(static_cast<int>(f));
          ASSERT_EQ(b.value(), expect);
        }
      }
      int_t<8> c(v);
      c[hi] = true;
      ASSERT_EQ(c.value(), wrap_ref(static_cast<unsigned>(v) | (1U << hi), 8, true));
      c[hi] = false;
      ASSERT_EQ(c.value(), wrap_ref(static_cast<unsigned>(v) & ~(1U << hi), 8, true));
      c.set_bit(hi, true);
      ASSERT_TRUE(c.test(hi));
      c.clear(hi);
      ASSERT_FALSE(c.get_bit(hi));
    }
  }
}

TEST(HlsIntExhaustive, ConcatAndSixtyFourBitEdges) {
  for (int hi = 0; hi < 16; ++hi) {
    for (int lo = -8; lo < 8; ++lo) {
      const auto c = uint_t<4>(hi).concat(int_t<4>(lo));
      static_assert(std::is_same_v<std::decay_t<decltype(c)>, uint_t<8>>);
      ASSERT_EQ(c.to_uint64(), (static_cast<unsigned>(hi) << 4) | (static_cast<unsigned>(lo) & 15U));
    }
  }
  const int_t<64> min64(INT64_MIN);
  EXPECT_EQ((min64 >> 63).to_int64(), -1);
  EXPECT_EQ((min64 >> 64).to_int64(), -1);
  EXPECT_EQ(uint_t<64>(~0ULL).to_uint64(), ~0ULL);
  EXPECT_EQ((uint_t<64>(~0ULL) >> 63).to_uint64(), 1U);
  int_t<64> w(INT64_MAX);
  ++w;
  EXPECT_EQ(w.to_int64(), INT64_MIN);
  EXPECT_EQ(uint_t<63>(1).concat(uint_t<1>(0)).to_uint64(), 2U);
  EXPECT_EQ(uint_t<1>(1).concat(uint_t<63>(0)).to_uint64(), 1ULL << 63);
}

}  // namespace
}  // namespace nf::hls
