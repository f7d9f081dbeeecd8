#ifndef AFODRIVE_NUMERIC_FIXED_H
#define AFODRIVE_NUMERIC_FIXED_H
// Q-format fixed-point scalar with the semantics of TI's IQmath, for the fixed-point build of the
// firmware math (numeric/scalar.h is the float backend; this header specialises its ScalarOps).
//
// Representation: Fixed<Q> holds an int32_t `raw`; the value is raw / 2^Q. The firmware uses
// Fixed<24> (IQmath's default GLOBAL_Q = 24): range [-128, 128), resolution 2^-24 = 6.0e-8.
// Every firmware signal is per unit, O(1), so Q24 keeps seven octaves of headroom above 1 pu for
// intermediate products (|x y| < 128) and 24 bits below it. Constants above 128 (a time constant
// over the step, counts) or far below 2^-24 relative precision need another Q or a rescaling; see
// hal/cortex_m/README.md for the list of what the firmware would need.
//
// Semantics, as IQmath on the C28x:
//   a + b, a - b, -a     wrap modulo 2^32 (two's complement), computed through uint32_t, so no
//                        signed overflow (which would be undefined behaviour) ever happens.
//   a * b                ((int64) a * b) >> Q: truncating toward minus infinity (arithmetic shift,
//                        as _IQmpy), low 32 bits kept (wraps on overflow).
//   a / b, div(a, b)     (a * 2^Q) / b truncated toward zero (as _IQdiv), saturated to the range;
//                        b == 0 gives the range limit with the sign of a (max for a == 0).
//   Fixed<Q>(float)      explicit, truncating toward zero (as the _IQ() macro), saturating to the
//                        range; NaN gives 0.
//   sat_add, sat_sub, sat_mul, saturate(x, lo, hi)   the explicit saturating operations
//                        (_IQsat is saturate with the limits swapped in order).
//   abs                  saturates: abs(min) = max (the C28x ABS instruction with OVM set).
//   sqrt                 floor(sqrt(x)) to the last bit (digit-by-digit integer root); x <= 0 -> 0.
//   sin, cos             angle in radians Q, any representable value; odd polynomial of degree 11
//                        on the quarter wave, evaluated in Q30; error < 1 LSB (Q24: 0.76 LSB measured
//                        over [-128, 128), tests/numeric/test_fixed.cpp).
//   atan2(y, x)          radians in [-pi, pi]; octant reduction, one Q30 division, odd polynomial
//                        of degree 11 on [-tan(pi/8), tan(pi/8)]; atan2(0, 0) = 0; Q <= 29; error < 1 LSB
//                        (Q24: 0.56 LSB measured).
// No float arithmetic is used except in the two conversions (constructor and to_float).
//
// Implementation-defined behaviour relied on (true for GCC, Clang and TI cl2000, checked below):
// >> of a negative integer is an arithmetic shift.
#include <stdint.h>

#include "numeric/compile_assert.h"
#include "numeric/scalar.h"

namespace afo {
namespace num {

namespace fixed_detail {

AFO_COMPILE_ASSERT((-1 >> 1) == -1, arithmetic_right_shift);
AFO_COMPILE_ASSERT(sizeof(int32_t) == 4 && sizeof(int64_t) == 8, fixed_storage_sizes);

// uint32_t -> int32_t modulo 2^32 without implementation-defined conversion.
inline int32_t wrap(uint32_t u) {
  return u < 0x80000000u ? static_cast<int32_t>(u) : -static_cast<int32_t>(~u) - 1;
}
inline int32_t wrap64(int64_t v) { return wrap(static_cast<uint32_t>(static_cast<uint64_t>(v))); }
inline uint32_t magnitude(int32_t v) {
  return v < 0 ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
}
inline int32_t saturate64(int64_t v) {
  const int64_t hi = 2147483647;
  const int64_t lo = -hi - 1;
  return v > hi ? static_cast<int32_t>(hi) : (v < lo ? static_cast<int32_t>(lo) : static_cast<int32_t>(v));
}
// Signed magnitude -> int32_t with saturation.
inline int32_t signed_saturate(bool negative, uint64_t m) {
  if (negative) return m >= 0x80000000u ? -2147483647 - 1 : -static_cast<int32_t>(m);
  return m > 0x7FFFFFFFu ? 2147483647 : static_cast<int32_t>(m);
}
// v / 2^n rounded to nearest (ties up), n in [0, 31].
inline int32_t round_shift(int32_t v, int n) {
  if (n <= 0) return v;
  return wrap64((static_cast<int64_t>(v) + (static_cast<int64_t>(1) << (n - 1))) >> n);
}
// floor(sqrt(v)), exact, digit by digit (the reference of isqrt_shifted; any v).
inline uint64_t isqrt64(uint64_t v) {
  uint64_t rem = v, root = 0;
  uint64_t bit = static_cast<uint64_t>(1) << 62;
  while (bit > rem) bit >>= 2;
  while (bit != 0) {
    if (rem >= root + bit) {
      rem -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return root;
}
// Leading zero bits of a 32-bit word (32 for 0): one instruction with GCC/Clang (CLZ on the
// Cortex-M), a five-step binary search elsewhere (TI cl2000 has its own intrinsic, not used here).
inline int32_t leading_zeros(uint32_t x) {
  if (x == 0u) return 32;
#if defined(__GNUC__) && !defined(__TI_COMPILER_VERSION__)
  return static_cast<int32_t>(__builtin_clzl(static_cast<unsigned long>(x))) -
         static_cast<int32_t>(8 * sizeof(unsigned long) - 32);
#else
  int32_t n = 0;
  if (x <= 0x0000FFFFu) { n += 16; x <<= 16; }
  if (x <= 0x00FFFFFFu) { n += 8; x <<= 8; }
  if (x <= 0x0FFFFFFFu) { n += 4; x <<= 4; }
  if (x <= 0x3FFFFFFFu) { n += 2; x <<= 2; }
  if (x <= 0x7FFFFFFFu) { n += 1; }
  return n;
#endif
}
// Two more result bits of the digit-by-digit root from the two bits `pair` of the radicand.
// After k result bits the remainder is at most 2 root < 2^(k+1), so for a root below 2^30 the
// shifted remainder stays below 2^32: the whole root in 32-bit arithmetic.
inline void isqrt_step(uint32_t& rem, uint32_t& root, uint32_t pair) {
  rem = (rem << 2) | pair;
  const uint32_t trial = (root << 2) | 1u;
  root <<= 1;
  if (rem >= trial) {
    rem -= trial;
    root |= 1u;
  }
}
// floor(sqrt(raw 2^q)) for raw < 2^31 and q in [0, 28] (the radicand below 2^59, the root below
// 2^30): the same bits as isqrt64 (tests/numeric/test_fixed.cpp), in 32-bit words and starting at
// the radicand's leading bit pair, so a per-unit value costs about 25 steps instead of 31 steps on
// 64-bit words plus the search for the leading bit.
inline uint32_t isqrt_shifted(uint32_t raw, int32_t q) {
  const uint32_t hi = q == 0 ? 0u : raw >> (32 - q);
  const uint32_t lo = raw << q;
  uint32_t rem = 0u, root = 0u;
  if (hi != 0u) {
    for (int32_t shift = (31 - leading_zeros(hi)) & ~static_cast<int32_t>(1); shift >= 0; shift -= 2)
      isqrt_step(rem, root, (hi >> shift) & 3u);
    for (int32_t shift = 30; shift >= 0; shift -= 2) isqrt_step(rem, root, (lo >> shift) & 3u);
  } else if (lo != 0u) {
    for (int32_t shift = (31 - leading_zeros(lo)) & ~static_cast<int32_t>(1); shift >= 0; shift -= 2)
      isqrt_step(rem, root, (lo >> shift) & 3u);
  }
  return root;
}
// floor((n1 2^32 + n0) / d) for n1 < d (the quotient fits 32 bits), exact: long division in
// 16-bit digits with the processor's 32-bit divide (Hacker's Delight, divlu), about 40
// instructions on the Cortex-M4 where the C library's 64-bit divide takes a few hundred.
inline uint32_t divide_64_by_32(uint32_t n1, uint32_t n0, uint32_t d) {
  const uint32_t base = 65536u;
  const int32_t s = leading_zeros(d);
  d <<= s;
  const uint32_t d1 = d >> 16, d0 = d & 0xFFFFu;
  const uint32_t n32 = s == 0 ? n1 : (n1 << s) | (n0 >> (32 - s));
  const uint32_t n10 = n0 << s;
  const uint32_t n_1 = n10 >> 16, n_0 = n10 & 0xFFFFu;
  uint32_t q1 = n32 / d1;
  uint32_t rhat = n32 - q1 * d1;
  while (q1 >= base || q1 * d0 > ((rhat << 16) | n_1)) {  // at most twice
    --q1;
    rhat += d1;
    if (rhat >= base) break;
  }
  const uint32_t n21 = ((n32 << 16) | n_1) - q1 * d;  // modulo 2^32: the true value is below d
  uint32_t q0 = n21 / d1;
  rhat = n21 - q0 * d1;
  while (q0 >= base || q0 * d0 > ((rhat << 16) | n_0)) {
    --q0;
    rhat += d1;
    if (rhat >= base) break;
  }
  return (q1 << 16) | q0;
}
// Bits n .. n + 31 of the 64-bit product a b: (a b) >> n, wrapped to 32 bits (operator*).
// On the Cortex-M4 one SMULL and two shifts. GCC, given many products of the same operands (the
// observer's complex products), shares their sign extensions and then multiplies the 64-bit
// values (UMULL and two MLA, with the extensions spilled to the stack) instead of SMULL; the
// instruction itself keeps the 32 x 32 -> 64 form. The same bits as the portable expression
// (tests/numeric: the host build uses it, and the PIL replay is bit-identical).
template <int n>
inline int32_t mul_shift(int32_t a, int32_t b) {
#if defined(__GNUC__) && defined(__ARM_ARCH_7EM__)
  int32_t lo, hi;
  __asm__("smull %0, %1, %2, %3" : "=&r"(lo), "=&r"(hi) : "r"(a), "r"(b));
  return wrap((static_cast<uint32_t>(lo) >> n) | (static_cast<uint32_t>(hi) << (32 - n)));
#else
  return wrap64((static_cast<int64_t>(a) * b) >> n);
#endif
}
// Q30 helpers for the function kernels.
inline int32_t mul_q30(int32_t a, int32_t b) { return mul_shift<30>(a, b); }
// sin(pi/2 u) for u in [0, 1] (Q30), result in Q30. Odd minimax polynomial, |error| < 1.4e-11.
inline int32_t sin_quarter_q30(int32_t u) {
  const int32_t z = mul_q30(u, u);
  int32_t p = -3670;
  p = 172032 + mul_q30(p, z);
  p = -5026852 + mul_q30(p, z);
  p = 85569264 + mul_q30(p, z);
  p = -693598663 + mul_q30(p, z);
  p = 1686629713 + mul_q30(p, z);
  return mul_q30(p, u);
}
// atan(r) for |r| <= tan(pi/8) (Q30), result in Q30. Odd minimax polynomial, |error| < 1.2e-10.
inline int32_t atan_q30(int32_t r) {
  const int32_t z = mul_q30(r, r);
  int32_t p = -62682819;
  p = 112534556 + mul_q30(p, z);
  p = -152730767 + mul_q30(p, z);
  p = 214716401 + mul_q30(p, z);
  p = -357913273 + mul_q30(p, z);
  p = 1073741820 + mul_q30(p, z);
  return mul_q30(p, r);
}
// Radians in Q -> binary angle (2^32 per turn), floor. 2734261102 = round(2^34 / (2 pi)); the
// product stays below 2^63 for any int32 input.
template <int Q>
inline uint32_t turns(int32_t theta_raw) {
  const int64_t k = static_cast<int64_t>(2734261102u);
  return static_cast<uint32_t>(static_cast<uint64_t>((static_cast<int64_t>(theta_raw) * k) >> (Q + 2)));
}
// sin and cos of a binary angle, Q30.
inline void sin_cos_q30(uint32_t t, int32_t& s, int32_t& c) {
  const uint32_t quadrant = t >> 30;
  const int32_t u = static_cast<int32_t>(t & 0x3FFFFFFFu);          // Q30 fraction of the quarter
  const int32_t a = sin_quarter_q30(u);                             // sin(pi/2 u)
  const int32_t b = sin_quarter_q30(0x40000000 - u);                // cos(pi/2 u)
  switch (quadrant) {
    case 0: s = a; c = b; break;
    case 1: s = b; c = -a; break;
    case 2: s = -a; c = -b; break;
    default: s = -b; c = a; break;
  }
}

}  // namespace fixed_detail

template <int Q>
class Fixed {
  AFO_COMPILE_ASSERT(Q >= 1 && Q <= 30, q_in_1_to_30);

 public:
  enum { kQ = Q };

  Fixed() : raw_(0) {}
  // Truncates toward zero and saturates (the _IQ() macro, made safe); NaN -> 0.
  explicit Fixed(float x) : raw_(from_float(x)) {}

  static Fixed from_raw(int32_t r) {
    Fixed f;
    f.raw_ = r;
    return f;
  }
  static Fixed max() { return from_raw(2147483647); }
  static Fixed min() { return from_raw(-2147483647 - 1); }
  static Fixed lsb() { return from_raw(1); }

  int32_t raw() const { return raw_; }
  // this * n for an integer n, exact (wrapping like operator*).
  Fixed times(int32_t n) const {
    return from_raw(fixed_detail::wrap64(static_cast<int64_t>(raw_) * n));
  }
  float to_float() const { return static_cast<float>(raw_) * (1.0f / static_cast<float>(static_cast<int32_t>(1) << Q)); }

  Fixed operator-() const { return from_raw(fixed_detail::wrap(0u - static_cast<uint32_t>(raw_))); }
  Fixed operator+(Fixed b) const {
    return from_raw(fixed_detail::wrap(static_cast<uint32_t>(raw_) + static_cast<uint32_t>(b.raw_)));
  }
  Fixed operator-(Fixed b) const {
    return from_raw(fixed_detail::wrap(static_cast<uint32_t>(raw_) - static_cast<uint32_t>(b.raw_)));
  }
  Fixed operator*(Fixed b) const { return from_raw(fixed_detail::mul_shift<Q>(raw_, b.raw_)); }
  Fixed operator/(Fixed b) const {
    if (b.raw_ == 0) return raw_ < 0 ? min() : max();
    const bool negative = (raw_ < 0) != (b.raw_ < 0);
    // |a| 2^Q / |b| with the numerator in two words; a quotient of 2^32 or more saturates anyway.
    const uint32_t a = fixed_detail::magnitude(raw_), d = fixed_detail::magnitude(b.raw_);
    const uint32_t n1 = a >> (32 - Q), n0 = a << Q;
    if (n1 >= d) return negative ? min() : max();
    return from_raw(fixed_detail::signed_saturate(negative, fixed_detail::divide_64_by_32(n1, n0, d)));
  }
  Fixed& operator+=(Fixed b) { return *this = *this + b; }
  Fixed& operator-=(Fixed b) { return *this = *this - b; }
  Fixed& operator*=(Fixed b) { return *this = *this * b; }
  Fixed& operator/=(Fixed b) { return *this = *this / b; }

  bool operator==(Fixed b) const { return raw_ == b.raw_; }
  bool operator!=(Fixed b) const { return raw_ != b.raw_; }
  bool operator<(Fixed b) const { return raw_ < b.raw_; }
  bool operator<=(Fixed b) const { return raw_ <= b.raw_; }
  bool operator>(Fixed b) const { return raw_ > b.raw_; }
  bool operator>=(Fixed b) const { return raw_ >= b.raw_; }

 private:
  static int32_t from_float(float x) {
    const float scaled = x * static_cast<float>(static_cast<int32_t>(1) << Q);  // exact: power of two
    if (!(scaled == scaled)) return 0;
    if (scaled >= 2147483648.0f) return 2147483647;
    if (scaled <= -2147483648.0f) return -2147483647 - 1;
    return static_cast<int32_t>(scaled);
  }
  int32_t raw_;
};

// --- explicit saturating operations ------------------------------------------------------------
template <int Q>
inline Fixed<Q> sat_add(Fixed<Q> a, Fixed<Q> b) {
  return Fixed<Q>::from_raw(fixed_detail::saturate64(static_cast<int64_t>(a.raw()) + b.raw()));
}
template <int Q>
inline Fixed<Q> sat_sub(Fixed<Q> a, Fixed<Q> b) {
  return Fixed<Q>::from_raw(fixed_detail::saturate64(static_cast<int64_t>(a.raw()) - b.raw()));
}
template <int Q>
inline Fixed<Q> sat_mul(Fixed<Q> a, Fixed<Q> b) {
  return Fixed<Q>::from_raw(fixed_detail::saturate64((static_cast<int64_t>(a.raw()) * b.raw()) >> Q));
}
// x limited to [lo, hi] (IQmath's _IQsat(x, hi, lo)).
template <int Q>
inline Fixed<Q> saturate(Fixed<Q> x, Fixed<Q> lo, Fixed<Q> hi) {
  return x < lo ? lo : (hi < x ? hi : x);
}
// Conversion between Q formats: truncating toward minus infinity when losing bits, saturating
// when the range shrinks.
template <int QOut, int QIn>
inline Fixed<QOut> q_convert(Fixed<QIn> x) {
  const int64_t v = static_cast<int64_t>(x.raw());
  if (QOut >= QIn) return Fixed<QOut>::from_raw(fixed_detail::saturate64(v * (static_cast<int64_t>(1) << (QOut >= QIn ? QOut - QIn : 0))));
  return Fixed<QOut>::from_raw(fixed_detail::saturate64(v >> (QIn > QOut ? QIn - QOut : 0)));
}

// --- the scalar.h operations (ScalarOps, numeric/scalar.h) -------------------------------------
template <int Q>
struct ScalarOps<Fixed<Q> > {
  typedef Fixed<Q> F;
  static float to_float(F x) { return x.to_float(); }
  static bool is_finite(F) { return true; }  // every bit pattern is a number; saturation and wrap are the failure modes
  static F abs(F x) {
    if (x.raw() >= 0) return x;
    return x == F::min() ? F::max() : -x;
  }
  static F times_int(F step, int32_t n) { return step.times(n); }
  // x - 2 pi k with k the nearest integer to x / 2 pi, for any x (num::wrap_pi): one integer
  // division of the magnitudes (no implementation-defined rounding of a negative quotient in
  // C++03); exact in the raw values. Needs 2 pi in range: Q <= 28.
  static F reduce_angle(F x) {
    (void)sizeof(char[Q <= 28 ? 1 : -1]);
    const uint32_t two_pi = static_cast<uint32_t>(F(6.28318530717959f).raw());
    const uint32_t m = fixed_detail::magnitude(x.raw());
    const uint32_t k = (m + two_pi / 2u) / two_pi;  // m < 2^31, so the sum stays below 2^32
    const uint32_t r = m - k * two_pi;              // modulo 2^32: k two_pi <= m + two_pi / 2
    const int32_t reduced = fixed_detail::wrap(r);  // in [-two_pi / 2, two_pi / 2]
    return F::from_raw(x.raw() < 0 ? -reduced : reduced);
  }
  static F div(F num, F den) { return num / den; }
  static F sqrt(F x) {
    if (x.raw() <= 0) return F();
    (void)sizeof(char[Q <= 28 ? 1 : -1]);  // isqrt_shifted's range
    return F::from_raw(static_cast<int32_t>(fixed_detail::isqrt_shifted(static_cast<uint32_t>(x.raw()), Q)));
  }
  static void sin_cos(F theta, F& sin_out, F& cos_out) {
    int32_t s, c;
    fixed_detail::sin_cos_q30(fixed_detail::turns<Q>(theta.raw()), s, c);
    sin_out = F::from_raw(fixed_detail::round_shift(s, 30 - Q));
    cos_out = F::from_raw(fixed_detail::round_shift(c, 30 - Q));
  }
  static F atan2(F y, F x) {
    (void)sizeof(char[Q <= 29 ? 1 : -1]);  // pi must be representable
    const uint32_t ax = fixed_detail::magnitude(x.raw());
    const uint32_t ay = fixed_detail::magnitude(y.raw());
    const bool swapped = ay > ax;
    const uint32_t lo = swapped ? ax : ay;
    const uint32_t hi = swapped ? ay : ax;
    if (hi == 0) return F();
    // angle of (hi, lo) in [0, pi/4], Q29
    int32_t angle;
    const uint64_t tan_pi8_q32 = 1779033704u;
    if (static_cast<uint64_t>(lo) << 32 > tan_pi8_q32 * hi) {
      // atan(lo/hi) = pi/4 + atan((lo - hi)/(lo + hi)), the argument in [-tan(pi/8), 0]
      const uint64_t n = static_cast<uint64_t>(hi - lo) << 30;
      const uint64_t d = static_cast<uint64_t>(hi) + lo;
      const int32_t r = -static_cast<int32_t>(n / d);
      angle = 421657428 + (fixed_detail::atan_q30(r) >> 1);
    } else {
      const int32_t r = static_cast<int32_t>((static_cast<uint64_t>(lo) << 30) / hi);
      angle = fixed_detail::atan_q30(r) >> 1;
    }
    if (swapped) angle = 843314857 - angle;         // pi/2 - angle
    if (x.raw() < 0) angle = 1686629713 - angle;    // pi - angle
    if (y.raw() < 0) angle = -angle;
    return F::from_raw(fixed_detail::round_shift(angle, 29 - Q));
  }
};

}  // namespace num
}  // namespace afo

#endif
