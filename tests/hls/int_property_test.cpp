// nf::hls::int_t / uint_t against 128-bit integer arithmetic for wide widths (property tests:
// random operands, RapidCheck shrinks a failure to a minimal one and prints its seed).

#include "nf_hls/int.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cstdint>

namespace nf::hls {
namespace {

using detail::fixed_int;
using detail::i128;

constexpr i128 wrap_ref(i128 v, int w, bool s) {
  const i128 m = i128{1} << w;
  i128 r = v % m;
  if (r < 0) r += m;
  if (s && r >= (m >> 1)) r -= m;
  return r;
}

// A random W-bit value of signedness S, biased toward the edges of the range.
template <int W, bool S>
fixed_int<W, S> any_value() {
  const auto bits = *rc::gen::arbitrary<std::uint64_t>();
  const auto edge = *rc::gen::inRange(0, 8);
  std::uint64_t v = bits;
  if (edge == 0) v = 0;
  if (edge == 1) v = ~std::uint64_t{0};                  // -1 / all ones
  if (edge == 2) v = std::uint64_t{1} << (W - 1);        // most negative / top bit
  if (edge == 3) v = (std::uint64_t{1} << (W - 1)) - 1;  // most positive signed
  return fixed_int<W, S>::from_bits(v);
}

template <int W1, bool S1, int W2, bool S2>
void binary_property() {
  const auto a = any_value<W1, S1>();
  const auto b = any_value<W2, S2>();
  const i128 x = a.value();
  const i128 y = b.value();
  using R = detail::rtype<W1, S1, W2, S2>;
  if constexpr (R::plus_w <= 64) {
    RC_ASSERT((a + b).value() == x + y);
    RC_ASSERT((a - b).value() == x - y);
    RC_ASSERT((a & b).value() == (x & y));
    RC_ASSERT((a | b).value() == (x | y));
    RC_ASSERT((a ^ b).value() == (x ^ y));
  }
  if constexpr (R::mult_w <= 64) {
    RC_ASSERT((a * b).value() == x * y);
  }
  if constexpr (R::div_w <= 64) {
    if (y != 0) {
      RC_ASSERT((a / b).value() == x / y);
      RC_ASSERT((a % b).value() == x % y);
    }
  }
  RC_ASSERT((a < b) == (x < y));
  RC_ASSERT((a == b) == (x == y));
  RC_ASSERT((a >= b) == (x >= y));
  // Compound assignment is modular in the left operand's width, for every width up to 64.
  auto c = a;
  c += b;
  RC_ASSERT(c.value() == wrap_ref(x + y, W1, S1));
  c = a;
  c -= b;
  RC_ASSERT(c.value() == wrap_ref(x - y, W1, S1));
  c = a;
  c *= b;
  RC_ASSERT(c.value() ==
            wrap_ref(static_cast<i128>(static_cast<detail::u128>(x) * static_cast<detail::u128>(y)), W1, S1));
  c = a;
  c &= b;
  RC_ASSERT(c.value() == wrap_ref(x & y, W1, S1));
  // Assignment to the other type wraps.
  const fixed_int<W2, S2> d = a;
  RC_ASSERT(d.value() == wrap_ref(x, W2, S2));
}

template <int W, bool S>
void shift_property() {
  const auto a = any_value<W, S>();
  const int n = *rc::gen::inRange(0, W);
  const i128 x = a.value();
  RC_ASSERT((a << n).value() == wrap_ref(x * (i128{1} << n), W, S));
  RC_ASSERT((a >> n).value() == (x >> n));
  RC_ASSERT((a << -n).value() == (x >> n));
  const int lo = *rc::gen::inRange(0, W);
  const int hi = *rc::gen::inRange(lo, W);
  const int len = hi - lo + 1;
  const std::uint64_t field = len == 64 ? static_cast<std::uint64_t>(x)
                                        : ((static_cast<std::uint64_t>(x) >> lo) & ((std::uint64_t{1} << len) - 1));
  RC_ASSERT(a.range(hi, lo) == field);
  auto b = a;
  b.range(hi, lo) = ~field;
  RC_ASSERT(b.range(hi, lo) == (len == 64 ? ~field : (~field & ((std::uint64_t{1} << len) - 1))));
  if (lo > 0) RC_ASSERT(b.range(lo - 1, 0) == a.range(lo - 1, 0));
  if (hi < W - 1) RC_ASSERT(b.range(W - 1, hi + 1) == a.range(W - 1, hi + 1));
}

RC_GTEST_PROP(HlsIntProperty, Signed32TimesSigned32, ()) { binary_property<32, true, 32, true>(); }
RC_GTEST_PROP(HlsIntProperty, Unsigned31PlusSigned33, ()) { binary_property<31, false, 33, true>(); }
RC_GTEST_PROP(HlsIntProperty, Signed48WithUnsigned15, ()) { binary_property<48, true, 15, false>(); }
RC_GTEST_PROP(HlsIntProperty, Unsigned17WithUnsigned16, ()) { binary_property<17, false, 16, false>(); }
RC_GTEST_PROP(HlsIntProperty, Signed63WithUnsigned1, ()) { binary_property<63, true, 1, false>(); }
RC_GTEST_PROP(HlsIntProperty, Signed64Compound, ()) { binary_property<64, true, 64, true>(); }
RC_GTEST_PROP(HlsIntProperty, Unsigned64WithSigned13, ()) { binary_property<64, false, 13, true>(); }

RC_GTEST_PROP(HlsIntProperty, ShiftsAndRanges13, ()) { shift_property<13, true>(); }
RC_GTEST_PROP(HlsIntProperty, ShiftsAndRanges33, ()) { shift_property<33, false>(); }
RC_GTEST_PROP(HlsIntProperty, ShiftsAndRanges63, ()) { shift_property<63, true>(); }
RC_GTEST_PROP(HlsIntProperty, ShiftsAndRanges64Signed, ()) { shift_property<64, true>(); }
RC_GTEST_PROP(HlsIntProperty, ShiftsAndRanges64Unsigned, ()) { shift_property<64, false>(); }

RC_GTEST_PROP(HlsIntProperty, NativeOperandsActAsTheirWidth, (std::int32_t n, std::int16_t v)) {
  const int_t<16> a(v);
  RC_ASSERT((a + n).value() == static_cast<i128>(v) + n);
  RC_ASSERT((a * n).value() == static_cast<i128>(v) * n);
  RC_ASSERT((n - a).value() == static_cast<i128>(n) - v);
  RC_ASSERT((a < n) == (v < n));
  RC_ASSERT(int_t<16>(n).value() == wrap_ref(n, 16, true));
  RC_ASSERT(uint_t<16>(n).value() == wrap_ref(n, 16, false));
}

}  // namespace
}  // namespace nf::hls
