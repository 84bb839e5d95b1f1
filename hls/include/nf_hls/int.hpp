#pragma once
// Portable fixed-width integers for HLS kernels: nf::hls::int_t<W> and nf::hls::uint_t<W>, 1 <= W <= 64.
//
// Under the vendor tool (__SYNTHESIS__, or NF_HLS_USE_AP_TYPES for a vendor C simulation) the two
// names are the vendor ap_int<W> / ap_uint<W>. On the host they are the class below, which follows
// the ap_int semantics for the subset kernels use, bit for bit:
//   - a value always holds exactly W bits: construction and assignment from any integer wrap
//     (two's complement, modulo 2^W), signed types sign-extend;
//   - binary + - * / % & | ^ return the wider type ap_int would return (RType rules: e.g.
//     int_t<16> * uint_t<16> is int_t<32>, int_t<16> + int_t<16> is int_t<17>), so an expression
//     does not overflow before it is assigned; a native int operand counts as int_t<32> (its width
//     and signedness, as in ap_int);
//   - compound assignment (+=, <<=, ...) and ++/-- wrap to the left operand's width;
//   - << and >> keep the left operand's type; >> is arithmetic for signed types; a negative signed
//     shift amount shifts the other way (ap_int does that); shifting by W or more gives 0 (or all
//     sign bits for >> of a negative value) -- well defined here, but do not rely on it in a kernel;
//   - x[i] reads/writes bit i; x.range(hi, lo) and x(hi, lo) read/write bits hi..lo (hi >= lo),
//     read as an unsigned value;
//   - comparisons compare the mathematical values.
// What is outside the subset does not compile on the host, by design: an expression whose exact
// result would need more than 64 bits (e.g. int_t<40> * int_t<40>) is a static_assert -- narrow an
// operand first. Floating-point conversions and concatenation by the comma operator are not
// provided (use concat()).

#if defined(__SYNTHESIS__) || defined(NF_HLS_USE_AP_TYPES)

#include <ap_int.h>

namespace nf::hls {
template <int W>
using int_t = ap_int<W>;
template <int W>
using uint_t = ap_uint<W>;
}  // namespace nf::hls

#else

#include <cassert>
#include <cstdint>
#include <ostream>
#include <type_traits>

namespace nf::hls {

namespace detail {

__extension__ using i128 = __int128;
__extension__ using u128 = unsigned __int128;

constexpr int max_i(int a, int b) { return a > b ? a : b; }
constexpr int min_i(int a, int b) { return a < b ? a : b; }

// Wrap the low W bits of v into the canonical storage of a W-bit value of signedness S.
template <int W, bool S>
constexpr std::uint64_t wrap_bits(std::uint64_t v) {
  if constexpr (W == 64) {
    return v;
  } else {
    const std::uint64_t mask = (std::uint64_t{1} << W) - 1;
    v &= mask;
    if constexpr (S) {
      const std::uint64_t sign = std::uint64_t{1} << (W - 1);
      v = (v ^ sign) - sign;  // sign-extend to 64 bits
    }
    return v;
  }
}

template <int W, bool S>
class fixed_int;

// Width and signedness ap_int gives a native integer operand.
template <class T>
struct native_traits {
  static constexpr int width = std::is_same_v<T, bool> ? 1 : static_cast<int>(sizeof(T) * 8);
  static constexpr bool is_signed = std::is_signed_v<T>;
  using type = fixed_int<width, is_signed>;
};

template <class T>
inline constexpr bool is_native_int_v = std::is_integral_v<T>;

template <class T>
struct is_fixed_int : std::false_type {};
template <int W, bool S>
struct is_fixed_int<fixed_int<W, S> > : std::true_type {};

// Result types of binary operators, the ap_int RType rules.
template <int W1, bool S1, int W2, bool S2>
struct rtype {
  static constexpr int ext1 = W1 + ((S2 && !S1) ? 1 : 0);  // unsigned operand widened to signed
  static constexpr int ext2 = W2 + ((S1 && !S2) ? 1 : 0);
  static constexpr int logic_w = max_i(ext1, ext2);
  static constexpr int plus_w = logic_w + 1;
  static constexpr int mult_w = W1 + W2;
  static constexpr int div_w = W1 + (S2 ? 1 : 0);
  static constexpr int mod_w = min_i(W1, W2 + ((!S2 && S1) ? 1 : 0));
  static constexpr bool any_s = S1 || S2;
  using plus = fixed_int<plus_w, any_s>;
  using minus = fixed_int<plus_w, true>;
  using mult = fixed_int<mult_w, any_s>;
  using div = fixed_int<div_w, any_s>;
  using mod = fixed_int<mod_w, S1>;
  using logic = fixed_int<logic_w, any_s>;
};

template <int W>
inline constexpr bool fits_host_v = (W >= 1 && W <= 64);

// Read/write view of bits hi..lo of a fixed_int.
template <int W, bool S>
class range_ref {
 public:
  constexpr range_ref(fixed_int<W, S>& ref, int hi, int lo) : ref_(ref), hi_(hi), lo_(lo) {
    assert(hi >= lo && lo >= 0 && hi < W);
  }
  constexpr int length() const { return hi_ - lo_ + 1; }
  constexpr std::uint64_t to_uint64() const {
    const std::uint64_t v = static_cast<std::uint64_t>(ref_.raw()) >> lo_;
    return length() == 64 ? v : (v & ((std::uint64_t{1} << length()) - 1));
  }
  constexpr operator unsigned long long() const { return to_uint64(); }  // NOLINT: ap_range_ref does
  constexpr range_ref& operator=(std::uint64_t v) {
    const std::uint64_t field = length() == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << length()) - 1);
    std::uint64_t bits = static_cast<std::uint64_t>(ref_.raw());
    bits = (bits & ~(field << lo_)) | ((v & field) << lo_);
    ref_ = fixed_int<W, S>::from_bits(bits);
    return *this;
  }
  template <int W2, bool S2>
  constexpr range_ref& operator=(const fixed_int<W2, S2>& v) {
    return *this = static_cast<std::uint64_t>(v.raw());
  }
  constexpr range_ref& operator=(const range_ref& other) { return *this = other.to_uint64(); }

 private:
  fixed_int<W, S>& ref_;
  int hi_;
  int lo_;
};

// Read/write view of one bit.
template <int W, bool S>
class bit_ref {
 public:
  constexpr bit_ref(fixed_int<W, S>& ref, int index) : ref_(ref), index_(index) { assert(index >= 0 && index < W); }
  constexpr operator bool() const { return ref_.test(index_); }  // NOLINT: ap_bit_ref does
  constexpr bit_ref& operator=(bool b) {
    ref_.set_bit(index_, b);
    return *this;
  }
  constexpr bit_ref& operator=(const bit_ref& other) { return *this = static_cast<bool>(other); }

 private:
  fixed_int<W, S>& ref_;
  int index_;
};

template <int W, bool S>
class fixed_int {
  static_assert(fits_host_v<W>, "nf::hls int types hold 1 to 64 bits");

 public:
  using storage_type = std::conditional_t<S, std::int64_t, std::uint64_t>;
  static constexpr int width = W;
  static constexpr bool is_signed = S;

  constexpr fixed_int() = default;
  template <class T, std::enable_if_t<is_native_int_v<T>, int> = 0>
  constexpr fixed_int(T v)  // NOLINT(google-explicit-constructor): ap_int converts implicitly
      : v_(static_cast<storage_type>(wrap_bits<W, S>(static_cast<std::uint64_t>(v)))) {}
  template <int W2, bool S2>
  constexpr fixed_int(const fixed_int<W2, S2>& o)  // NOLINT(google-explicit-constructor)
      : v_(static_cast<storage_type>(wrap_bits<W, S>(static_cast<std::uint64_t>(o.raw())))) {}
  template <int W2, bool S2>
  constexpr fixed_int(const range_ref<W2, S2>& r)  // NOLINT(google-explicit-constructor)
      : fixed_int(r.to_uint64()) {}
  template <int W2, bool S2>
  constexpr fixed_int(const bit_ref<W2, S2>& b)  // NOLINT(google-explicit-constructor)
      : fixed_int(static_cast<bool>(b)) {}

  static constexpr fixed_int from_bits(std::uint64_t bits) {
    fixed_int r;
    r.v_ = static_cast<storage_type>(wrap_bits<W, S>(bits));
    return r;
  }

  // The value, sign- or zero-extended.
  constexpr storage_type raw() const { return v_; }
  constexpr i128 value() const { return static_cast<i128>(v_); }

  constexpr std::int64_t to_int64() const { return static_cast<std::int64_t>(v_); }
  constexpr std::uint64_t to_uint64() const { return static_cast<std::uint64_t>(v_); }
  constexpr int to_int() const { return static_cast<int>(v_); }
  constexpr unsigned to_uint() const { return static_cast<unsigned>(v_); }
  constexpr long to_long() const { return static_cast<long>(v_); }
  constexpr unsigned long to_ulong() const { return static_cast<unsigned long>(v_); }
  constexpr bool to_bool() const { return v_ != 0; }
  // ap_int converts implicitly to a native integer of its signedness.
  constexpr operator std::conditional_t<S, long long, unsigned long long>() const {  // NOLINT
    return static_cast<std::conditional_t<S, long long, unsigned long long> >(v_);
  }

  static constexpr int length() { return W; }

  // Bits.
  constexpr bool test(int i) const {
    assert(i >= 0 && i < W);
    return ((static_cast<std::uint64_t>(v_) >> i) & 1U) != 0;
  }
  constexpr bool get_bit(int i) const { return test(i); }
  constexpr void set_bit(int i, bool b) {
    assert(i >= 0 && i < W);
    std::uint64_t bits = static_cast<std::uint64_t>(v_);
    bits = b ? (bits | (std::uint64_t{1} << i)) : (bits & ~(std::uint64_t{1} << i));
    *this = from_bits(bits);
  }
  constexpr void set(int i) { set_bit(i, true); }
  constexpr void clear(int i) { set_bit(i, false); }
  constexpr bool operator[](int i) const { return test(i); }
  constexpr bit_ref<W, S> operator[](int i) { return bit_ref<W, S>(*this, i); }

  constexpr std::uint64_t range(int hi, int lo) const {
    assert(hi >= lo && lo >= 0 && hi < W);
    const int len = hi - lo + 1;
    const std::uint64_t v = static_cast<std::uint64_t>(v_) >> lo;
    return len == 64 ? v : (v & ((std::uint64_t{1} << len) - 1));
  }
  constexpr range_ref<W, S> range(int hi, int lo) { return range_ref<W, S>(*this, hi, lo); }
  constexpr std::uint64_t operator()(int hi, int lo) const { return range(hi, lo); }
  constexpr range_ref<W, S> operator()(int hi, int lo) { return range(hi, lo); }

  constexpr bool and_reduce() const {
    return fixed_int<W, false>(*this).to_uint64() == fixed_int<W, false>(-1).to_uint64();
  }
  constexpr bool or_reduce() const { return v_ != 0; }
  constexpr bool xor_reduce() const {
    std::uint64_t b = fixed_int<W, false>(*this).to_uint64();
    bool p = false;
    while (b != 0) {
      p = !p;
      b &= b - 1;
    }
    return p;
  }
  constexpr int countLeadingZeros() const {  // NOLINT(readability-identifier-naming): ap_int name
    int n = 0;
    for (int i = W - 1; i >= 0 && !test(i); --i) ++n;
    return n;
  }

  // Concatenation: this value in the high bits, `low` in the low bits.
  template <int W2, bool S2>
  constexpr fixed_int<W + W2, false> concat(const fixed_int<W2, S2>& low) const {
    static_assert(W + W2 <= 64, "concatenation wider than 64 bits");
    const std::uint64_t hi = fixed_int<W, false>(*this).to_uint64();
    const std::uint64_t lo = fixed_int<W2, false>(low).to_uint64();
    if constexpr (W2 == 64) {
      return fixed_int<W + W2, false>::from_bits(lo);
    } else {
      return fixed_int<W + W2, false>::from_bits((hi << W2) | lo);
    }
  }

  // Shifts keep the type.
  constexpr fixed_int shifted_left(long long n) const {
    if (n < 0) return shifted_right(-n);
    if (n >= W) return fixed_int(0);
    return from_bits(static_cast<std::uint64_t>(v_) << n);
  }
  constexpr fixed_int shifted_right(long long n) const {
    if (n < 0) return shifted_left(-n);
    if constexpr (S) {
      if (n >= W) return fixed_int(v_ < 0 ? -1 : 0);
      return from_bits(static_cast<std::uint64_t>(v_ >> n));  // arithmetic (GCC, and C++20)
    } else {
      if (n >= W) return fixed_int(0);
      return from_bits(v_ >> n);
    }
  }
  template <class T, std::enable_if_t<is_native_int_v<T>, int> = 0>
  constexpr fixed_int operator<<(T n) const {
    return shifted_left(static_cast<long long>(n));
  }
  template <class T, std::enable_if_t<is_native_int_v<T>, int> = 0>
  constexpr fixed_int operator>>(T n) const {
    return shifted_right(static_cast<long long>(n));
  }
  template <int W2, bool S2>
  constexpr fixed_int operator<<(const fixed_int<W2, S2>& n) const {
    return shifted_left(static_cast<long long>(n.raw()));
  }
  template <int W2, bool S2>
  constexpr fixed_int operator>>(const fixed_int<W2, S2>& n) const {
    return shifted_right(static_cast<long long>(n.raw()));
  }
  template <class T>
  constexpr fixed_int& operator<<=(const T& n) {
    return *this = *this << n;
  }
  template <class T>
  constexpr fixed_int& operator>>=(const T& n) {
    return *this = *this >> n;
  }

  // Unary.
  constexpr fixed_int operator~() const { return from_bits(~static_cast<std::uint64_t>(v_)); }
  constexpr bool operator!() const { return v_ == 0; }
  constexpr fixed_int operator+() const { return *this; }
  constexpr auto operator-() const {
    using R = typename rtype<W, S, 1, false>::minus;
    static_assert(R::width <= 64, "negation result wider than 64 bits: narrow the operand first");
    return R::from_bits(static_cast<std::uint64_t>(-value()));
  }

  // Compound assignment wraps to this width. + - * & | ^ keep only the low W bits, which depend only
  // on the operands' low bits; / and % are computed exactly and then wrapped.
  template <class T>
  constexpr fixed_int& operator+=(const T& o) {
    return *this = from_bits(static_cast<std::uint64_t>(v_) + low_bits(o));
  }
  template <class T>
  constexpr fixed_int& operator-=(const T& o) {
    return *this = from_bits(static_cast<std::uint64_t>(v_) - low_bits(o));
  }
  template <class T>
  constexpr fixed_int& operator*=(const T& o) {
    return *this = from_bits(static_cast<std::uint64_t>(v_) * low_bits(o));
  }
  template <class T>
  constexpr fixed_int& operator&=(const T& o) {
    return *this = from_bits(static_cast<std::uint64_t>(v_) & low_bits(o));
  }
  template <class T>
  constexpr fixed_int& operator|=(const T& o) {
    return *this = from_bits(static_cast<std::uint64_t>(v_) | low_bits(o));
  }
  template <class T>
  constexpr fixed_int& operator^=(const T& o) {
    return *this = from_bits(static_cast<std::uint64_t>(v_) ^ low_bits(o));
  }
  template <class T>
  constexpr fixed_int& operator/=(const T& o) {
    const i128 d = exact(o);
    assert(d != 0);
    return *this = from_bits(static_cast<std::uint64_t>(value() / d));
  }
  template <class T>
  constexpr fixed_int& operator%=(const T& o) {
    const i128 d = exact(o);
    assert(d != 0);
    return *this = from_bits(static_cast<std::uint64_t>(value() % d));
  }
  constexpr fixed_int& operator++() { return *this += 1; }
  constexpr fixed_int& operator--() { return *this -= 1; }
  constexpr fixed_int operator++(int) {
    const fixed_int old = *this;
    ++*this;
    return old;
  }
  constexpr fixed_int operator--(int) {
    const fixed_int old = *this;
    --*this;
    return old;
  }

 private:
  template <class T>
  static constexpr std::uint64_t low_bits(const T& o) {
    if constexpr (is_fixed_int<T>::value) {
      return static_cast<std::uint64_t>(o.raw());
    } else {
      static_assert(is_native_int_v<T>, "operand must be an integer or an nf::hls int type");
      return static_cast<std::uint64_t>(o);
    }
  }
  template <class T>
  static constexpr i128 exact(const T& o) {
    if constexpr (is_fixed_int<T>::value) {
      return o.value();
    } else {
      static_assert(is_native_int_v<T>, "operand must be an integer or an nf::hls int type");
      return static_cast<i128>(o);
    }
  }

  storage_type v_ = 0;
};

// A native integer operand behaves as the fixed_int of its width and signedness.
template <class T>
constexpr auto as_fixed(const T& v) {
  if constexpr (is_fixed_int<T>::value) {
    return v;
  } else {
    return typename native_traits<T>::type(v);
  }
}

template <class A, class B>
inline constexpr bool binary_operands_v = (is_fixed_int<A>::value && (is_fixed_int<B>::value || is_native_int_v<B>)) ||
                                          (is_native_int_v<A> && is_fixed_int<B>::value);

#define NF_HLS_BINARY_OP(op, kind, expr)                                                        \
  template <class A, class B, std::enable_if_t<binary_operands_v<A, B>, int> = 0>               \
  constexpr auto operator op(const A& a_in, const B& b_in) {                                    \
    const auto a = as_fixed(a_in);                                                              \
    const auto b = as_fixed(b_in);                                                              \
    using FA = std::decay_t<decltype(a)>;                                                       \
    using FB = std::decay_t<decltype(b)>;                                                       \
    using R = typename rtype<FA::width, FA::is_signed, FB::width, FB::is_signed>::kind;         \
    static_assert(R::width <= 64, "result of " #op                                              \
                                  " wider than 64 bits: narrow an operand first (ap_int would " \
                                  "keep the extra bits, the host type cannot)");                \
    return R::from_bits(static_cast<std::uint64_t>(expr));                                      \
  }

NF_HLS_BINARY_OP(+, plus, a.value() + b.value())
NF_HLS_BINARY_OP(-, minus, a.value() - b.value())
NF_HLS_BINARY_OP(*, mult, a.value() * b.value())
NF_HLS_BINARY_OP(/, div, (assert(b.value() != 0), a.value() / b.value()))
NF_HLS_BINARY_OP(%, mod, (assert(b.value() != 0), a.value() % b.value()))
NF_HLS_BINARY_OP(&, logic, a.value() & b.value())
NF_HLS_BINARY_OP(|, logic, a.value() | b.value())
NF_HLS_BINARY_OP(^, logic, a.value() ^ b.value())
#undef NF_HLS_BINARY_OP

#define NF_HLS_COMPARE_OP(op)                                                     \
  template <class A, class B, std::enable_if_t<binary_operands_v<A, B>, int> = 0> \
  constexpr bool operator op(const A& a, const B& b) {                            \
    return as_fixed(a).value() op as_fixed(b).value();                            \
  }

NF_HLS_COMPARE_OP(==)
NF_HLS_COMPARE_OP(!=)
NF_HLS_COMPARE_OP(<)
NF_HLS_COMPARE_OP(<=)
NF_HLS_COMPARE_OP(>)
NF_HLS_COMPARE_OP(>=)
#undef NF_HLS_COMPARE_OP

template <int W, bool S>
std::ostream& operator<<(std::ostream& os, const fixed_int<W, S>& v) {
  return S ? (os << v.to_int64()) : (os << v.to_uint64());
}

}  // namespace detail

template <int W>
using int_t = detail::fixed_int<W, true>;
template <int W>
using uint_t = detail::fixed_int<W, false>;

}  // namespace nf::hls

#endif
