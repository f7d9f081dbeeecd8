// control/current_balance.h: the current-sensor gain mismatch identified from the three-wire
// constraint. With measured phases (1 + g_k) i_k the sum is Re(c i_s), c = sum_k g_k a^-k, and
// the Clarke vector carries the negative-sequence error (c/3) conj(i_s); the NLMS identifies c
// (held times kCurrentBalanceScale) and the correction removes that error.
#include <gtest/gtest.h>

#include <cmath>

#include "control/current_balance.h"
#include "control/transforms.h"

namespace {
using afo::ctl::CurrentBalanceParams;
using afo::ctl::CurrentBalanceState;
using afo::num::Complex;
const double kTwoPi = 6.283185307179586;
const double kScale = afo::ctl::kCurrentBalanceScale;

CurrentBalanceParams<float> params() {
  CurrentBalanceParams<float> p;
  p.enabled = true;
  p.step = static_cast<float>(kScale * 2e-3);
  p.offset_step = static_cast<float>(kScale * 1e-3);
  p.min_current_sq = 0.01f;
  p.limit = static_cast<float>(kScale * 0.05);
  p.significant = static_cast<float>(kScale * 1e-3);
  return p;
}

struct Mismatch {
  double ga, gb, gc;
};
class CurrentBalance : public testing::TestWithParam<Mismatch> {};

TEST_P(CurrentBalance, IdentifiesTheMismatchAndRemovesTheNegativeSequence) {
  const Mismatch g = GetParam();
  const CurrentBalanceParams<float> p = params();
  CurrentBalanceState<float> s;
  const double amp = 0.6, w = kTwoPi * 20.0 * 1e-4;  // 20 Hz at 10 kHz
  Complex<float> last_raw, last_corrected;
  double last_th = 0;
  for (int k = 0; k < 200000; ++k) {
    const double th = w * k;
    const double ia = amp * std::cos(th), ib = amp * std::cos(th - kTwoPi / 3), ic = amp * std::cos(th + kTwoPi / 3);
    float i[3] = {static_cast<float>((1 + g.ga) * ia), static_cast<float>((1 + g.gb) * ib),
                  static_cast<float>((1 + g.gc) * ic)};
    const Complex<float> i_ab = afo::ctl::clarke(i[0], i[1], i[2]);
    afo::ctl::current_balance_update(p, s, i, i_ab);
    last_raw = i_ab;
    last_corrected = afo::ctl::current_balance_correct(p, s, i_ab);
    last_th = th;
  }
  // c = g_a + g_b a^-1 + g_c a^-2, a = e^{j 2 pi/3}.
  const double c_re = g.ga + g.gb * std::cos(kTwoPi / 3) + g.gc * std::cos(2 * kTwoPi / 3);
  const double c_im = -g.gb * std::sin(kTwoPi / 3) - g.gc * std::sin(2 * kTwoPi / 3);
  // The regressor is the measured vector, itself off by (c/3) conj(i_s): the identified c is
  // exact to first order and biased by about |c|^2/3 (2.3e-4 for the second case, the same in
  // double precision).
  const double second_order = 0.5 * (c_re * c_re + c_im * c_im) + 1e-5;
  EXPECT_NEAR(s.c.re / kScale, c_re, second_order);
  EXPECT_NEAR(s.c.im / kScale, c_im, second_order);
  EXPECT_NEAR(s.z0, 0.0f, 1e-4f);
  // Corrected: (1 + g_mean) amp e^{j th} up to second order in g; uncorrected it is off by |c|/3.
  const double gm = (g.ga + g.gb + g.gc) / 3;
  const double ref_re = (1 + gm) * amp * std::cos(last_th), ref_im = (1 + gm) * amp * std::sin(last_th);
  const double err = std::hypot(last_corrected.re - ref_re, last_corrected.im - ref_im);
  const double raw = std::hypot(last_raw.re - ref_re, last_raw.im - ref_im);
  EXPECT_NEAR(raw, std::hypot(c_re, c_im) / 3 * amp, 1e-4);
  EXPECT_LT(err, 0.05 * raw);
}
INSTANTIATE_TEST_SUITE_P(Table, CurrentBalance,
                         testing::Values(Mismatch{0.01, -0.005, 0.0}, Mismatch{0.0, 0.02, -0.01}, Mismatch{-0.015, 0.0, 0.015}));

// Matched sensors: nothing is corrected (the estimate stays below `significant`); disabled: the
// state does not move and the correction is the identity.
TEST(CurrentBalanceOff, MatchedSensorsAndDisabled) {
  CurrentBalanceParams<float> p = params();
  CurrentBalanceState<float> s;
  for (int k = 0; k < 50000; ++k) {
    const double th = 0.01 * k;
    float i[3] = {static_cast<float>(0.5 * std::cos(th)), static_cast<float>(0.5 * std::cos(th - kTwoPi / 3)),
                  static_cast<float>(0.5 * std::cos(th + kTwoPi / 3))};
    afo::ctl::current_balance_update(p, s, i, afo::ctl::clarke(i[0], i[1], i[2]));
  }
  EXPECT_LT(std::fabs(s.c.re), p.significant);
  EXPECT_LT(std::fabs(s.c.im), p.significant);
  const Complex<float> x(0.3f, -0.2f);
  EXPECT_FLOAT_EQ(afo::ctl::current_balance_correct(p, s, x).re, 0.3f);
  p.enabled = false;
  CurrentBalanceState<float> t;
  float i[3] = {0.5f, -0.2f, -0.2f};
  afo::ctl::current_balance_update(p, t, i, afo::ctl::clarke(i[0], i[1], i[2]));
  EXPECT_FLOAT_EQ(t.z0, 0.0f);
  EXPECT_FLOAT_EQ(t.c.re, 0.0f);
}

}  // namespace
