// control/current_controller.h: the synchronous-frame current PIs designed by internal-model
// control (kp = a L_sigma, ki = a R_sigma: the PI zero cancels the circuit's pole, the loop is
// a/s and the closed loop first order at a; docs/equations.md section 8.1) with decoupling and
// back-EMF feed-forward, and the voltage-circle limit with anti-windup. The plant below is the
// stator transient circuit of the current_controller.h header, in per unit with omega_b = 1:
//   L_sigma di_d/dt = v_d - R_sigma i_d + omega_e L_sigma i_q
//   L_sigma di_q/dt = v_q - R_sigma i_q - omega_e L_sigma i_d - omega_e (Lm/Lr) lam_r
#include <gtest/gtest.h>

#include <cmath>

#include "control/current_controller.h"

namespace {
using afo::ctl::CurrentControllerParams;
using afo::ctl::CurrentControllerState;
using afo::num::Complex;

const double kStep = 1e-5;    // h [s]: 1/(a h) = 50 steps per time constant
const double kL = 0.3;        // L_sigma
const double kR = 60.0;       // R_sigma
const double kBandwidth = 2000.0;  // a [rad/s]
const float kLmOverLr = 0.86f;

CurrentControllerParams<float> design() {
  CurrentControllerParams<float> p;
  p.pi.kp = static_cast<float>(kBandwidth * kL);
  p.pi.ki_step = static_cast<float>(kBandwidth * kR * kStep);
  p.x_sigma = static_cast<float>(kL);
  p.lm_over_lr = kLmOverLr;
  return p;
}

struct Plant {
  double d = 0.0, q = 0.0;
  // One step with the voltage held (forward Euler at h << L/R, 1/a).
  void step(const Complex<float>& v, double omega_e, double lam) {
    const double dd = (v.re - kR * d + omega_e * kL * q) / kL;
    const double dq = (v.im - kR * q - omega_e * kL * d - omega_e * kLmOverLr * lam) / kL;
    d += kStep * dd;
    q += kStep * dq;
  }
};

// omega_e = 0: each axis is L s + R alone and the closed loop is a/(s + a):
// i(t) = i*(1 - e^{-a t}) on both axes.
TEST(CurrentController, ImcGivesAFirstOrderStepResponse) {
  const CurrentControllerParams<float> p = design();
  CurrentControllerState<float> s;
  Plant m;
  const Complex<float> ref(0.6f, -0.4f);
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double t = k * kStep;
    const double shape = 1.0 - std::exp(-kBandwidth * t);
    worst = std::fmax(worst, std::fabs(m.d - 0.6 * shape));
    worst = std::fmax(worst, std::fabs(m.q + 0.4 * shape));
    bool saturated = true;
    const Complex<float> v = afo::ctl::current_control(p, s, ref, Complex<float>(static_cast<float>(m.d), static_cast<float>(m.q)),
                                                      0.0f, 0.0f, 1e3f, saturated);
    ASSERT_FALSE(saturated);
    m.step(v, 0.0, 0.0);
  }
  // O(a h) from the discrete loop: measured 0.19 a h of the step.
  EXPECT_LT(worst, 0.3 * kBandwidth * kStep * 0.6) << "largest deviation from i*(1 - e^{-a t})";
}

// At speed the feed-forward supplies the coupling and the back-EMF: in steady state each
// integral holds only the resistive drop R_sigma i*, whatever omega_e and the flux.
class Decoupling : public testing::TestWithParam<double> {};
TEST_P(Decoupling, IntegralsHoldOnlyTheResistiveDrop) {
  const double omega_e = GetParam(), lam = 0.8;
  const CurrentControllerParams<float> p = design();
  CurrentControllerState<float> s;
  Plant m;
  const Complex<float> ref(0.5f, 0.7f);
  for (int k = 0; k < 20000; ++k) {
    bool saturated = true;
    const Complex<float> v = afo::ctl::current_control(p, s, ref, Complex<float>(static_cast<float>(m.d), static_cast<float>(m.q)),
                                                      static_cast<float>(omega_e), static_cast<float>(lam), 1e4f, saturated);
    m.step(v, omega_e, lam);
  }
  EXPECT_NEAR(m.d, 0.5, 1e-4);
  EXPECT_NEAR(m.q, 0.7, 1e-4);
  EXPECT_NEAR(s.d.integral, kR * 0.5, 1e-3 * kR);
  EXPECT_NEAR(s.q.integral, kR * 0.7, 1e-3 * kR);
}
INSTANTIATE_TEST_SUITE_P(Table, Decoupling, testing::Values(0.0, 100.0, -300.0, 600.0));

// The feed-forward terms themselves, with zero error and zero integrals:
// v_d = -omega_e L_sigma i_q*, v_q = omega_e (L_sigma i_d* + (Lm/Lr) lam).
TEST(CurrentController, FeedForwardTerms) {
  const CurrentControllerParams<float> p = design();
  CurrentControllerState<float> s;
  bool saturated = true;
  const Complex<float> ref(0.5f, 0.7f);
  const Complex<float> v = afo::ctl::current_control(p, s, ref, ref, 200.0f, 0.8f, 1e4f, saturated);
  EXPECT_FALSE(saturated);
  EXPECT_NEAR(v.re, -200.0 * kL * 0.7, 1e-3);
  EXPECT_NEAR(v.im, 200.0 * (kL * 0.5 + kLmOverLr * 0.8), 1e-3);
}

// Beyond the circle the whole vector is scaled onto it, keeping its direction, and an integral
// moves only where it shrinks its axis's voltage.
TEST(CurrentController, VoltageCircleLimitAndAntiWindup) {
  const CurrentControllerParams<float> p = design();
  CurrentControllerState<float> s;
  s.d.integral = 1.0f;
  s.q.integral = 2.0f;
  bool saturated = false;
  const Complex<float> ref(0.01f, 0.02f);  // e = (0.01, 0.02): unlimited v = (6 + 1, 12 + 2)
  const Complex<float> v = afo::ctl::current_control(p, s, ref, Complex<float>(), 0.0f, 0.0f, 5.0f, saturated);
  EXPECT_TRUE(saturated);
  EXPECT_NEAR(std::sqrt(afo::num::norm2(v)), 5.0, 1e-5);
  EXPECT_NEAR(v.im / v.re, 14.0 / 7.0, 1e-5);
  EXPECT_FLOAT_EQ(s.d.integral, 1.0f);  // increments push outwards: held
  EXPECT_FLOAT_EQ(s.q.integral, 2.0f);
  // An error of the other sign on q, still saturated (v_q > 0 from the integral): q integrates.
  s.q.integral = 9.0f;
  const Complex<float> w =
      afo::ctl::current_control(p, s, Complex<float>(0.01f, -0.001f), Complex<float>(), 0.0f, 0.0f, 5.0f, saturated);
  EXPECT_TRUE(saturated);
  EXPECT_GT(w.im, 0.0f);
  EXPECT_FLOAT_EQ(s.q.integral, 9.0f - static_cast<float>(kBandwidth * kR * kStep) * 0.001f);
  EXPECT_FLOAT_EQ(s.d.integral, 1.0f);
}

}  // namespace
