// estimator/observer_model.h: the model coefficients of docs/equations.md section 1, with h = 1 s
// and unit bases (the continuous-time SI values the design tool uses), against the numbers of
// sections 7.3 and 10; and the per-unit, per-step scaling rules of the header.
#include <gtest/gtest.h>

#include <cmath>

#include "../common/observer_fixture.h"

namespace {
using namespace afo::test;

TEST(ObserverModel, ContinuousCoefficientsOfThePaperMotor) {
  const afo::est::ObserverModel<float> m = continuous_model();
  EXPECT_NEAR(m.rs_to_gamma * m.rs_nominal, 127.93, 0.01);  // gamma = Rs / L_sigma [1/s]
  EXPECT_NEAR(m.inv_sigma_tr, 94.29, 0.01);                 // 1 / (sigma T_r)
  EXPECT_NEAR(m.n, 2.90025, 1e-4);                          // Lm / (Lr L_sigma) [1/H]
  EXPECT_NEAR(m.tr_over_h, 0.041177, 1e-6);                 // T_r [s]
  EXPECT_NEAR(m.a5, -1.0 / 0.041177, 1e-3);
  EXPECT_NEAR(m.a2, 2.90025 / 0.041177, 0.01);
  EXPECT_NEAR(m.a4, 0.993924 / 0.041177, 1e-3);
  EXPECT_NEAR(m.b, 1.0 / 0.297095, 1e-4);
  // r_r = Lm^2 Rr / (Lr^2 L_sigma) = n a4 (section 1)
  EXPECT_NEAR(m.r_r, m.n * m.a4, 1e-3);
  // n a4 + 1/T_r = 1/(sigma T_r)
  EXPECT_NEAR(m.n * m.a4 - m.a5, m.inv_sigma_tr, 1e-3);
  EXPECT_NEAR(m.inv_n * m.n, 1.0, 1e-7);
}

// Every coefficient against section 1 written out in double, for a motor whose stator and rotor
// inductances differ (the paper motor has Ls = Lr, where some wrong formulas agree).
TEST(ObserverModel, CoefficientsOfSectionOneForUnequalInductances) {
  afo::est::MotorModelParams<float> p;
  p.rs = 2.1f;
  p.rr = 1.7f;
  p.ls = 0.205f;
  p.lr = 0.212f;
  p.lm = 0.196f;
  p.current_base = p.flux_base = p.voltage_base = p.speed_base = 1.0f;
  const afo::est::ObserverModel<float> m = afo::est::make_observer_model(p, 1.0f);
  const double rs = 2.1, rr = 1.7, ls = 0.205, lr = 0.212, lm = 0.196;
  const double l_sigma = ls - lm * lm / lr, t_r = lr / rr, sigma = 1.0 - lm * lm / (ls * lr), n = lm / (lr * l_sigma);
  auto near = [](double a, double b) { return std::fabs(a - b) <= 2e-6 * std::fabs(b); };
  EXPECT_PRED2(near, m.rs_to_gamma * m.rs_nominal, rs / l_sigma);
  EXPECT_PRED2(near, m.r_r, lm * lm * rr / (lr * lr * l_sigma));
  EXPECT_PRED2(near, m.n, n);
  EXPECT_PRED2(near, m.a2, n / t_r);
  EXPECT_PRED2(near, m.a4, lm / t_r);
  EXPECT_PRED2(near, m.a5, -1.0 / t_r);
  EXPECT_PRED2(near, m.b, 1.0 / l_sigma);
  EXPECT_PRED2(near, m.inv_sigma_tr, 1.0 / (sigma * t_r));
  EXPECT_PRED2(near, m.tr_over_h, t_r);
}

// i = I_b i', lam = psi_b lam', v = V_b v' and every rate times h: n' = n psi_b/I_b,
// a4' = a4 I_b/psi_b, b' = b V_b/I_b; a1, a5 keep their values; Rs in per unit of Z_b.
TEST(ObserverModel, PerUnitPerStepScaling) {
  const afo::est::ObserverModel<float> c = continuous_model(), m = per_unit_model();
  const double h = kStep;
  EXPECT_NEAR(m.step, h, 1e-11);  // float
  EXPECT_NEAR(m.n / c.n, kFluxBase / kCurrentBase, 1e-6 * kFluxBase / kCurrentBase);
  EXPECT_NEAR(m.a4 / (c.a4 * h), kCurrentBase / kFluxBase, 1e-5);
  EXPECT_NEAR(m.a2 / (c.a2 * h), kFluxBase / kCurrentBase, 1e-5);
  EXPECT_NEAR(m.b / (c.b * h), kVoltageBase / kCurrentBase, 1e-3);
  EXPECT_NEAR(m.a5 / (c.a5 * h), 1.0, 1e-6);
  EXPECT_NEAR(m.r_r / (c.r_r * h), 1.0, 1e-6);
  EXPECT_NEAR(m.rs_nominal, kRs / (kVoltageBase / kCurrentBase), 1e-7);
  EXPECT_NEAR(m.rs_nominal * m.rs_to_gamma, c.rs_nominal * c.rs_to_gamma * h, 1e-7);  // gamma h
  EXPECT_NEAR(m.inv_sigma_tr / (c.inv_sigma_tr * h), 1.0, 1e-6);
  EXPECT_NEAR(m.tr_over_h * h, kTr, 1e-7);
  EXPECT_NEAR(m.tr_over_h_128 * 128.0, m.tr_over_h, 1e-3);
  EXPECT_NEAR(m.speed_to_step, kSpeedBase * h, 1e-7);
}

// The steady state built from the coefficients is a steady state of the continuous model:
// for x = X e^{j w_e t}, p x = j w_e x in both equations (1s), (2s).
TEST(ObserverModel, SteadyStateSatisfiesTheModel) {
  const afo::est::ObserverModel<float> m = continuous_model();
  const double w_r = 60.0, w_e = 70.0;  // [rad/s electrical]
  const SteadyState s = steady_state(m, m.rs_nominal, w_r, w_e, 0.85);
  const std::complex<double> j(0, 1);
  // (2s): Lm/T_r i - (1/T_r - j w_r) lam = j w_e lam, i.e. i = (1 + j (w_e - w_r) T_r) lam / Lm
  EXPECT_NEAR(std::abs(s.i - (1.0 + j * (w_e - w_r) * kTr) * 0.85 / kLm), 0.0, 1e-5);
  // (1s) with the SI coefficients directly
  const double gamma = kRs / kLsigma, n = kLm / (kLr * kLsigma);
  const std::complex<double> lhs = j * w_e * s.i;
  const std::complex<double> rhs = -(gamma + n * kLm / kTr) * s.i + n * (1.0 / kTr - j * w_r) * s.lam + s.v / kLsigma;
  EXPECT_NEAR(std::abs(lhs - rhs), 0.0, 1e-3);
}

}  // namespace
