// estimator/speed_adaptation.h: the PI speed adaptation of eqs. (5)-(7) with the sign corrected
// and the flux normalisation (docs/equations.md section 4):
//   eps_n = Im(lam_hat conj(e)) / |lam_hat|^2,  e = i - i_hat,  omega_hat = Kp eps_n + Ki Int eps_n.
#include <gtest/gtest.h>

#include <cmath>

#include "estimator/speed_adaptation.h"

namespace {
using afo::est::SpeedAdaptationParams;
using afo::est::SpeedAdaptationState;
using afo::num::Complex;

SpeedAdaptationParams<float> params() {
  SpeedAdaptationParams<float> p;
  p.kp = 3.0f;
  p.ki_step = 0.03f;
  p.min_flux_sq = 0.01f;
  p.max_speed = 2.0f;
  return p;
}

Complex<float> polar(float r, float th) { return Complex<float>(r * std::cos(th), r * std::sin(th)); }

// The sign. A speed error dw = omega_r - omega_hat enters the current equation as
// Delta a12 lam = -n dw j lam (section 3, eq. (8)), so over a step the current error grows along
// -j lam dw. The law must raise the estimate for dw > 0 and lower it for dw < 0, at any flux
// angle and level.
struct SignCase {
  float flux, angle, speed_error;
};
class SpeedAdaptationSign : public testing::TestWithParam<SignCase> {};
TEST_P(SpeedAdaptationSign, EstimateMovesTowardsTheTrueSpeed) {
  const SignCase c = GetParam();
  const Complex<float> lam = polar(c.flux, c.angle);
  const float n_h = 0.08f;  // n h per unit, any positive value
  const Complex<float> e = afo::num::mul_j(lam) * (-n_h * c.speed_error);
  SpeedAdaptationState<float> s;
  ASSERT_TRUE(afo::est::speed_adaptation_step(params(), s, e, lam, true));
  EXPECT_GT(s.eps_n * c.speed_error, 0.0f);
  EXPECT_GT(s.estimate * c.speed_error, 0.0f);
  // Normalised: eps_n = n h dw whatever the flux level.
  EXPECT_NEAR(s.eps_n, n_h * c.speed_error, 1e-6f);
}
INSTANTIATE_TEST_SUITE_P(Table, SpeedAdaptationSign,
                         testing::Values(SignCase{0.6f, 0.0f, 0.1f}, SignCase{0.6f, 2.0f, -0.1f},
                                         SignCase{0.3f, -1.0f, 0.02f}, SignCase{1.2f, 3.0f, -0.5f},
                                         SignCase{0.2f, -2.5f, 0.3f}));

// A current error along the flux carries no speed information: eps = 0.
TEST(SpeedAdaptation, ErrorAlongTheFluxIsIgnored) {
  SpeedAdaptationState<float> s;
  const Complex<float> lam = polar(0.6f, 0.7f);
  afo::est::speed_adaptation_step(params(), s, lam * 0.1f, lam, true);
  EXPECT_NEAR(s.eps_n, 0.0f, 1e-7f);
  EXPECT_NEAR(s.estimate, 0.0f, 1e-7f);
}

// The integral: after k steps with a constant signal, integral = k ki_step eps_n and
// omega_hat = kp eps_n + integral (eq. (5)), until the clamp at max_speed.
TEST(SpeedAdaptation, ProportionalPlusIntegralAndClamp) {
  const SpeedAdaptationParams<float> p = params();
  SpeedAdaptationState<float> s;
  const Complex<float> lam(0.5f, 0.0f), e(0.0f, -0.05f);  // eps_n = cross(lam, e)/|lam|^2 = 0.1
  for (int k = 1; k <= 300; ++k) {
    afo::est::speed_adaptation_step(p, s, e, lam, true);
    ASSERT_NEAR(s.eps_n, 0.1f, 1e-6f);
    ASSERT_NEAR(s.integral, 0.003f * static_cast<float>(k), 2e-5f) << k;
    ASSERT_NEAR(s.estimate, 0.3f + 0.003f * static_cast<float>(k), 2e-5f) << k;
  }
  for (int k = 0; k < 1000; ++k) afo::est::speed_adaptation_step(p, s, e, lam, true);
  EXPECT_FLOAT_EQ(s.integral, 2.0f);
  EXPECT_FLOAT_EQ(s.estimate, 2.0f);
}

// Disabled, or a flux below min_flux_sq (start-up): estimate held, eps_n reported as 0.
TEST(SpeedAdaptation, HeldWhenDisabledOrWithoutFlux) {
  const SpeedAdaptationParams<float> p = params();
  SpeedAdaptationState<float> s;
  s.integral = 0.4f;
  s.estimate = 0.45f;
  const Complex<float> e(0.0f, -0.05f);
  EXPECT_FALSE(afo::est::speed_adaptation_step(p, s, e, Complex<float>(0.5f, 0.0f), false));
  EXPECT_FALSE(afo::est::speed_adaptation_step(p, s, e, Complex<float>(0.09f, 0.0f), true));
  EXPECT_FLOAT_EQ(s.estimate, 0.45f);
  EXPECT_FLOAT_EQ(s.integral, 0.4f);
  EXPECT_FLOAT_EQ(s.eps_n, 0.0f);
  EXPECT_TRUE(afo::est::speed_adaptation_step(p, s, e, Complex<float>(0.11f, 0.0f), true));
}

}  // namespace
