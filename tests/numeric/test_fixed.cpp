// afo::num::Fixed<Q> (numeric/fixed.h) against exact arithmetic: conversions (truncation,
// saturation), wrapping + - and unary -, truncating multiply, truncating and saturating division,
// the explicit saturating operations, and the maximum error of sqrt, sin, cos and atan2 over
// their ranges, in LSB (2^-Q).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "numeric/convert.h"
#include "numeric/fixed.h"
#include "numeric/scalar.h"
#include "numeric/complex.h"

namespace {

using afo::num::Fixed;
using F = Fixed<24>;
constexpr int32_t kMax = std::numeric_limits<int32_t>::max();
constexpr int32_t kMin = std::numeric_limits<int32_t>::min();

F raw(int32_t r) { return F::from_raw(r); }
long double value(F x) { return static_cast<long double>(x.raw()) / 16777216.0L; }

// floor(a / 2^n) for any int64 (exact reference, no shift of negatives).
int64_t floor_div_pow2(__int128 a, int n) {
  const __int128 d = static_cast<__int128>(1) << n;
  __int128 q = a / d;
  if (a % d != 0 && a < 0) --q;
  return static_cast<int64_t>(q);
}
int32_t low32(int64_t v) { return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(v))); }

std::vector<int32_t> sample_raws(size_t n, uint32_t seed) {
  std::mt19937 g(seed);
  std::vector<int32_t> v = {0, 1, -1, 2, -2, kMax, kMin, kMax - 1, kMin + 1, 1 << 24, -(1 << 24), 1 << 23, -(1 << 23)};
  std::uniform_int_distribution<int32_t> all(kMin, kMax);
  std::uniform_int_distribution<int32_t> pu(-(1 << 26), 1 << 26);  // |x| < 4: the firmware's signals
  std::uniform_int_distribution<int32_t> small(-4096, 4096);
  while (v.size() < n) {
    v.push_back(all(g));
    v.push_back(pu(g));
    v.push_back(small(g));
  }
  return v;
}

TEST(FixedConversion, FromFloatTruncatesTowardZeroAndSaturates) {
  EXPECT_EQ(F(0.5f).raw(), 1 << 23);
  EXPECT_EQ(F(1.0f).raw(), 1 << 24);
  EXPECT_EQ(F(-2.25f).raw(), -(9 << 22));
  // 3.75 LSB -> 3, -3.75 LSB -> -3 (the _IQ() macro's cast)
  EXPECT_EQ(F(3.75f / 16777216.0f).raw(), 3);
  EXPECT_EQ(F(-3.75f / 16777216.0f).raw(), -3);
  EXPECT_EQ(F(0.1f).raw(), 1677721);  // 0.1f = 0.100000001490116..., * 2^24 = 1677721.6 -> 1677721
  EXPECT_EQ(F(127.99999f).raw(), static_cast<int32_t>(127.99999f * 16777216.0f));
  EXPECT_EQ(F(128.0f).raw(), kMax);
  EXPECT_EQ(F(1e30f).raw(), kMax);
  EXPECT_EQ(F(-128.0f).raw(), kMin);
  EXPECT_EQ(F(-1e30f).raw(), kMin);
  EXPECT_EQ(F(std::numeric_limits<float>::infinity()).raw(), kMax);
  EXPECT_EQ(F(-std::numeric_limits<float>::infinity()).raw(), kMin);
  EXPECT_EQ(F(std::numeric_limits<float>::quiet_NaN()).raw(), 0);
}

TEST(FixedConversion, ToFloatIsRawOverTwoToTheQRoundedToFloat) {
  for (int32_t r : sample_raws(3000, 1)) {
    EXPECT_EQ(raw(r).to_float(), static_cast<float>(static_cast<long double>(r) / 16777216.0L)) << r;
    EXPECT_EQ(afo::num::to_float(raw(r)), raw(r).to_float());
  }
  // Exactly representable values survive the round trip.
  for (int32_t r = -(1 << 24); r <= (1 << 24); r += 4099) EXPECT_EQ(F(raw(r).to_float()).raw(), r);
}

TEST(FixedArithmetic, AddSubtractNegateWrapModulo2To32) {
  EXPECT_EQ((raw(kMax) + raw(1)).raw(), kMin);
  EXPECT_EQ((raw(kMin) - raw(1)).raw(), kMax);
  EXPECT_EQ((-raw(kMin)).raw(), kMin);
  EXPECT_EQ((-raw(kMax)).raw(), kMin + 1);
  const auto v = sample_raws(3000, 2);
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const int64_t a = v[i], b = v[i + 1];
    EXPECT_EQ((raw(v[i]) + raw(v[i + 1])).raw(), low32(a + b));
    EXPECT_EQ((raw(v[i]) - raw(v[i + 1])).raw(), low32(a - b));
    EXPECT_EQ((-raw(v[i])).raw(), low32(-a));
  }
  F x(1.0f);
  x += F(0.5f);
  x -= F(0.25f);
  EXPECT_EQ(x, F(1.25f));
}

TEST(FixedArithmetic, MultiplyTruncatesTowardMinusInfinityAndWraps) {
  // IQmath's _IQmpy: ((int64) a * b) >> Q, the arithmetic shift floors.
  EXPECT_EQ((F(0.5f) * F(0.5f)).raw(), 1 << 22);
  EXPECT_EQ((raw(1) * F(0.5f)).raw(), 0);    //  0.5 LSB -> 0
  EXPECT_EQ((raw(-1) * F(0.5f)).raw(), -1);  // -0.5 LSB -> -1 (floor, not toward zero)
  EXPECT_EQ((raw(3) * F(0.5f)).raw(), 1);
  EXPECT_EQ((raw(-3) * F(0.5f)).raw(), -2);
  EXPECT_EQ((F(16.0f) * F(8.0f)).raw(), kMin);  // 128 wraps to -128
  const auto v = sample_raws(3000, 3);
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const __int128 p = static_cast<__int128>(v[i]) * v[i + 1];
    const int64_t exact = floor_div_pow2(p, 24);
    EXPECT_EQ((raw(v[i]) * raw(v[i + 1])).raw(), low32(exact)) << v[i] << " * " << v[i + 1];
    const int64_t sat = std::min<int64_t>(kMax, std::max<int64_t>(kMin, exact));
    EXPECT_EQ(afo::num::sat_mul(raw(v[i]), raw(v[i + 1])).raw(), sat);
  }
  F y(2.0f);
  y *= F(0.75f);
  EXPECT_EQ(y, F(1.5f));
}

TEST(FixedArithmetic, DivisionTruncatesTowardZeroAndSaturates) {
  EXPECT_EQ((F(1.0f) / F(4.0f)).raw(), 1 << 22);
  EXPECT_EQ((F(1.0f) / F(3.0f)).raw(), 5592405);     // 5592405.33 -> 5592405
  EXPECT_EQ((F(-1.0f) / F(3.0f)).raw(), -5592405);   // toward zero
  EXPECT_EQ((F(100.0f) / F(0.5f)).raw(), kMax);      // 200 saturates
  EXPECT_EQ((F(-100.0f) / F(0.5f)).raw(), kMin);
  EXPECT_EQ((F(100.0f) / F(-0.5f)).raw(), kMin);
  EXPECT_EQ((F(1.0f) / F()).raw(), kMax);
  EXPECT_EQ((F(-1.0f) / F()).raw(), kMin);
  EXPECT_EQ((F() / F()).raw(), kMax);
  EXPECT_EQ((raw(kMin) / F(-1.0f)).raw(), kMax);     // +128 saturates
  EXPECT_EQ((raw(kMin) / F(1.0f)).raw(), kMin);      // -128 is representable
  const auto v = sample_raws(3000, 4);
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    if (v[i + 1] == 0) continue;
    const __int128 n = static_cast<__int128>(v[i]) * (1 << 24);
    const __int128 q = n / v[i + 1];  // C++ truncates toward zero
    const int64_t sat = static_cast<int64_t>(std::min<__int128>(kMax, std::max<__int128>(kMin, q)));
    EXPECT_EQ((raw(v[i]) / raw(v[i + 1])).raw(), sat) << v[i] << " / " << v[i + 1];
    EXPECT_EQ(afo::num::div(raw(v[i]), raw(v[i + 1])).raw(), sat);
  }
}

TEST(FixedArithmetic, ExplicitSaturatingOperations) {
  using afo::num::sat_add;
  using afo::num::sat_sub;
  using afo::num::saturate;
  EXPECT_EQ(sat_add(raw(kMax), raw(1)).raw(), kMax);
  EXPECT_EQ(sat_add(raw(kMin), raw(-1)).raw(), kMin);
  EXPECT_EQ(sat_sub(raw(kMin), raw(1)).raw(), kMin);
  EXPECT_EQ(sat_sub(raw(kMax), raw(-1)).raw(), kMax);
  EXPECT_EQ(sat_add(F(100.0f), F(100.0f)).raw(), kMax);
  EXPECT_EQ(sat_add(F(1.5f), F(-0.25f)), F(1.25f));
  EXPECT_EQ(saturate(F(2.0f), F(-1.0f), F(1.0f)), F(1.0f));
  EXPECT_EQ(saturate(F(-2.0f), F(-1.0f), F(1.0f)), F(-1.0f));
  EXPECT_EQ(saturate(F(0.5f), F(-1.0f), F(1.0f)), F(0.5f));
  const auto v = sample_raws(3000, 5);
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const int64_t s = static_cast<int64_t>(v[i]) + v[i + 1];
    const int64_t d = static_cast<int64_t>(v[i]) - v[i + 1];
    EXPECT_EQ(sat_add(raw(v[i]), raw(v[i + 1])).raw(), std::min<int64_t>(kMax, std::max<int64_t>(kMin, s)));
    EXPECT_EQ(sat_sub(raw(v[i]), raw(v[i + 1])).raw(), std::min<int64_t>(kMax, std::max<int64_t>(kMin, d)));
  }
  EXPECT_EQ(afo::num::abs(raw(kMin)).raw(), kMax);
  EXPECT_EQ(afo::num::abs(F(-0.75f)), F(0.75f));
  EXPECT_EQ(afo::num::abs(F(0.75f)), F(0.75f));
}

TEST(FixedArithmetic, QConversion) {
  using afo::num::q_convert;
  EXPECT_EQ(q_convert<16>(F(1.5f)).raw(), 3 << 15);
  EXPECT_EQ(q_convert<16>(raw(-1)).raw(), -1);  // floor
  EXPECT_EQ(q_convert<29>(F(3.0f)).raw(), 3 << 29);
  EXPECT_EQ(q_convert<29>(F(5.0f)).raw(), kMax);  // range of Q29 is [-4, 4)
  EXPECT_EQ(q_convert<29>(F(-5.0f)).raw(), kMin);
}

// num::convert to more fraction bits (the estimator group's inputs, Q24 -> Q26): the value
// saturated to the range, for every raw value near the limits and a sample of the rest.
template <int To, int From>
void expect_convert_saturates() {
  std::vector<int32_t> v = sample_raws(2000, 7);
  const int32_t edge = static_cast<int32_t>(kMax >> (To - From));
  for (int32_t d = -3; d <= 3; ++d) {
    v.push_back(edge + d);
    v.push_back(-edge - 1 + d);
  }
  v.push_back(kMax);
  v.push_back(kMin);
  v.push_back(0);
  for (int32_t r : v) {
    const int64_t exact = static_cast<int64_t>(r) * (int64_t{1} << (To - From));
    const int64_t expected = std::min<int64_t>(std::max<int64_t>(exact, kMin), kMax);
    EXPECT_EQ(afo::num::convert<Fixed<To> >(Fixed<From>::from_raw(r)).raw(), expected) << r;
  }
}
TEST(FixedArithmetic, ConvertToFinerSaturates) {
  expect_convert_saturates<26, 24>();
  expect_convert_saturates<27, 24>();
  expect_convert_saturates<30, 16>();
}

TEST(FixedComparisons, OrderIsTheOrderOfTheRawValue) {
  const auto v = sample_raws(600, 6);
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const F a = raw(v[i]), b = raw(v[i + 1]);
    EXPECT_EQ(a < b, v[i] < v[i + 1]);
    EXPECT_EQ(a <= b, v[i] <= v[i + 1]);
    EXPECT_EQ(a > b, v[i] > v[i + 1]);
    EXPECT_EQ(a >= b, v[i] >= v[i + 1]);
    EXPECT_EQ(a == b, v[i] == v[i + 1]);
    EXPECT_EQ(a != b, v[i] != v[i + 1]);
  }
  EXPECT_TRUE(afo::num::is_finite(raw(kMax)));
}

TEST(FixedFunctions, SqrtIsTheExactFloorOverTheWholeRange) {
  EXPECT_EQ(afo::num::sqrt(F(4.0f)), F(2.0f));
  EXPECT_EQ(afo::num::sqrt(F(0.25f)), F(0.5f));
  EXPECT_EQ(afo::num::sqrt(F()).raw(), 0);
  EXPECT_EQ(afo::num::sqrt(F(-1.0f)).raw(), 0);
  EXPECT_EQ(afo::num::sqrt(raw(1)).raw(), 4096);  // sqrt(2^-24) = 2^-12
  auto v = sample_raws(20000, 7);
  for (int32_t r : v) {
    if (r <= 0) continue;
    const unsigned __int128 x = static_cast<unsigned __int128>(r) << 24;
    const unsigned __int128 s = static_cast<uint32_t>(afo::num::sqrt(raw(r)).raw());
    ASSERT_TRUE(s * s <= x && (s + 1) * (s + 1) > x) << r;
  }
}

struct ErrorStats {
  long double max_lsb = 0;
  void add(long double got, long double exact) { max_lsb = std::max(max_lsb, std::fabs(got - exact) * 16777216.0L); }
};

TEST(FixedFunctions, SinCosErrorBelowOneLsbOverTheWholeRange) {
  ErrorStats s, c;
  std::mt19937 g(8);
  std::uniform_int_distribution<int32_t> all(kMin, kMax);
  std::uniform_int_distribution<int32_t> turn(-52707179, 52707179);  // [-pi, pi]
  auto check = [&](int32_t r) {
    const long double th = value(raw(r));
    s.add(value(afo::num::sin(raw(r))), std::sin(th));
    c.add(value(afo::num::cos(raw(r))), std::cos(th));
  };
  for (int k = 0; k < 200000; ++k) {
    check(all(g));
    check(turn(g));
  }
  for (int32_t r : {0, 1, -1, kMax, kMin, 26353589, -26353589, 52707179, -52707179, 13176794}) check(r);
  RecordProperty("sin_max_error_lsb", std::to_string(static_cast<double>(s.max_lsb)));
  RecordProperty("cos_max_error_lsb", std::to_string(static_cast<double>(c.max_lsb)));
  EXPECT_LT(s.max_lsb, 1.0L);
  EXPECT_LT(c.max_lsb, 1.0L);
  std::printf("sin max error %.3f LSB, cos %.3f LSB (LSB = 2^-24) over [-128, 128)\n",
              static_cast<double>(s.max_lsb), static_cast<double>(c.max_lsb));
  EXPECT_EQ(afo::num::sin(F()).raw(), 0);
  EXPECT_EQ(afo::num::cos(F()).raw(), 1 << 24);
}

TEST(FixedFunctions, Atan2ErrorBelowOneLsbInEveryOctant) {
  ErrorStats e;
  std::mt19937 g(9);
  std::uniform_int_distribution<int32_t> all(kMin, kMax);
  std::uniform_int_distribution<int32_t> pu(-(1 << 25), 1 << 25);
  std::uniform_int_distribution<int32_t> small(-50, 50);
  auto check = [&](int32_t y, int32_t x) {
    if (x == 0 && y == 0) return;
    e.add(value(afo::num::atan2(raw(y), raw(x))), std::atan2(static_cast<long double>(y), static_cast<long double>(x)));
  };
  for (int k = 0; k < 200000; ++k) {
    check(all(g), all(g));
    check(pu(g), pu(g));
    check(small(g), small(g));
    check(all(g), small(g));
  }
  for (int32_t a : {1, -1, kMax, kMin, 1 << 24})
    for (int32_t b : {0, 1, -1, kMax, kMin, 1 << 24}) {
      check(a, b);
      check(b, a);
    }
  RecordProperty("atan2_max_error_lsb", std::to_string(static_cast<double>(e.max_lsb)));
  std::printf("atan2 max error %.3f LSB\n", static_cast<double>(e.max_lsb));
  EXPECT_LT(e.max_lsb, 1.0L);
  EXPECT_EQ(afo::num::atan2(F(), F()).raw(), 0);
  EXPECT_EQ(afo::num::atan2(F(), F(-1.0f)).raw(), 52707179);  // pi, rounded
  EXPECT_EQ(afo::num::atan2(F(1.0f), F()).raw(), 26353589);   // pi/2
}

TEST(FixedFunctions, OtherQFormats) {
  using F30 = Fixed<30>;
  using F16 = Fixed<16>;
  EXPECT_EQ(afo::num::cos(F30()).raw(), 1 << 30);
  EXPECT_NEAR(afo::num::sin(F30(1.0f)).to_float(), std::sin(1.0f), 3e-9);
  EXPECT_NEAR(afo::num::atan2(Fixed<29>(1.0f), Fixed<29>(-1.0f)).to_float(), 2.35619449f, 1e-7);
  EXPECT_NEAR(afo::num::sin(F16(100.0f)).to_float(), std::sin(100.0f), 2.0f / 65536.0f);
  EXPECT_EQ(afo::num::sqrt(F16(2.25f)), F16(1.5f));
  EXPECT_EQ((F16(3.0f) / F16(2.0f)), F16(1.5f));
}

TEST(FixedGenericTemplates, ScalarAndComplexTemplatesWorkOverFixed) {
  const F w = afo::num::wrap_pi(F(7.0f));
  EXPECT_NEAR(w.to_float(), 7.0f - 6.28318531f, 2e-7f);
  EXPECT_EQ(afo::num::clamp(F(3.0f), F(-1.0f), F(1.0f)), F(1.0f));
  EXPECT_EQ(afo::num::min_of(F(3.0f), F(-1.0f)), F(-1.0f));
  EXPECT_EQ(afo::num::max_of(F(3.0f), F(-1.0f)), F(3.0f));
  const afo::num::Complex<F> u = afo::num::unit_vector(F(0.5f));
  EXPECT_NEAR(afo::num::norm2(u).to_float(), 1.0f, 4e-7f);
}

}  // namespace

// The division and the root in the estimator's Q27 (and the root's largest Q, 28) through their
// 32-bit word algorithms (fixed_detail::divide_64_by_32, isqrt_shifted) against exact 128-bit
// arithmetic, with divisors whose normalisation shifts and digit corrections cover every branch.
template <int Q>
void check_division_and_root(uint32_t seed) {
  typedef afo::num::Fixed<Q> G;
  std::vector<int32_t> v = sample_raws(20000, seed);
  for (int32_t s = 0; s < 31; ++s) {  // every leading-zero count of the divisor, both signs
    v.push_back(static_cast<int32_t>(1u << s));
    v.push_back(static_cast<int32_t>((1u << s) | 0xFFFFu) & kMax);
    v.push_back(-static_cast<int32_t>(1u << s));
  }
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    if (v[i + 1] == 0) continue;
    const __int128 n = static_cast<__int128>(v[i]) * (static_cast<int64_t>(1) << Q);
    const __int128 q = n / v[i + 1];
    const int64_t sat = static_cast<int64_t>(std::min<__int128>(kMax, std::max<__int128>(kMin, q)));
    ASSERT_EQ((G::from_raw(v[i]) / G::from_raw(v[i + 1])).raw(), sat) << "Q" << Q << ": " << v[i] << " / " << v[i + 1];
  }
  for (int32_t r : v) {
    if (r <= 0) continue;
    const unsigned __int128 x = static_cast<unsigned __int128>(r) << Q;
    const unsigned __int128 s = static_cast<uint32_t>(afo::num::sqrt(G::from_raw(r)).raw());
    ASSERT_TRUE(s * s <= x && (s + 1) * (s + 1) > x) << "Q" << Q << ": " << r;
    ASSERT_EQ(s, afo::num::fixed_detail::isqrt64(static_cast<uint64_t>(x)));
  }
}

TEST(FixedFunctions, DivisionAndSqrtExactInEveryQOfTheFirmware) {
  check_division_and_root<24>(11);
  check_division_and_root<27>(12);
  check_division_and_root<28>(13);
  check_division_and_root<1>(14);
}
