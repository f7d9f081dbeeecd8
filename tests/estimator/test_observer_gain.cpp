// estimator/observer_gain.h, the product's stabilised gain (docs/equations.md section 7.3):
// pole placement's K1, K2, H1 and the flux-row H2 = (T_r d w_r beta - K2)/n, so that
//   Im(det M) = c w_e + d w_r (1 - beta),  c = gamma - K1 + 1/(sigma T_r),  d = K1 + n H1 - gamma,
// with the blend beta = 1 up to |w_r| = S and rho (1 - beta) = 1 - S/|w_r| beyond. Continuous
// model of the paper motor (h = 1 s, unit bases). The research designs: test_research_laws.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "gain_test_util.h"

namespace {
using namespace afo::test;

struct Terms {
  double c, d, rho;
};
// c, d and rho = -d/c of the design at pole factor k, from the gain itself (K1, H1 do not depend
// on the speed).
Terms terms(const afo::est::ObserverModel<float>& m, double k) {
  const afo::est::ObserverGain<float> g = product_gain(m, k, product_slip_margin(), 0.0);
  const double gamma = m.rs_nominal * m.rs_to_gamma;
  Terms t;
  t.c = gamma - g.current_row.re + m.inv_sigma_tr;
  t.d = g.current_row.re + m.n * g.flux_row.re - gamma;
  t.rho = -t.d / t.c;
  return t;
}

double beta_closed_form(double w_r, double s, double rho) {
  const double w = std::fabs(w_r);
  if (w <= s) return 1.0;
  return std::clamp(1.0 - (1.0 - s / w) / rho, 0.0, 1.0);
}

// The paper motor's numbers of section 7.3 (k = 1: the gain's pole-placement part is zero).
TEST(StabilisedGain, PaperMotorNumbers) {
  const afo::est::ObserverModel<float> m = continuous_model();
  const Terms t = terms(m, 1.0);
  EXPECT_NEAR(kTr * t.d, -5.268, 1e-3);
  EXPECT_NEAR(t.rho, 0.5757, 1e-4);
  EXPECT_NEAR(product_slip_margin(), 46.53, 0.01);
  EXPECT_NEAR(product_slip_margin() / (1.0 - t.rho), 109.7, 0.1);
}

// The blend beta(w_r) (stabilisation_weight) against its closed form, both signs of speed.
TEST(StabilisedGain, BlendWeight) {
  const afo::est::ObserverModel<float> m = continuous_model();
  for (double k : {1.0, 1.5}) {
    const Terms t = terms(m, k);
    const afo::est::ObserverGainPlan<float> plan =
        afo::est::plan_observer_gain(m, m.rs_nominal, static_cast<float>(k), static_cast<float>(product_slip_margin()));
    for (double w : {0.0, 20.0, 46.0, 47.0, 60.0, 80.0, 100.0, 109.0, 111.0, 200.0, 400.0}) {
      for (double sw : {1.0, -1.0}) {
        const double expected = beta_closed_form(sw * w, product_slip_margin(), t.rho);
        EXPECT_NEAR(afo::est::stabilisation_weight(plan, static_cast<float>(sw * w)), expected, 2e-5)
            << "k " << k << ", w_r " << sw * w;
      }
    }
  }
}

// The defining property: Im(det M) = c w_e + d w_r (1 - beta), on a grid of rotor speeds and
// stator frequencies that crosses the regenerating band.
class StabilisedDetM : public testing::TestWithParam<double> {};
TEST_P(StabilisedDetM, ImaginaryPartOfDetM) {
  const double k = GetParam();
  const afo::est::ObserverModel<float> m = continuous_model();
  const Terms t = terms(m, k);
  for (double w_r = -400.0; w_r <= 400.0; w_r += 12.5) {
    const Matrix2 f = observer_matrix(m, m.rs_nominal, w_r, product_gain(m, k, product_slip_margin(), w_r));
    const double beta = beta_closed_form(w_r, product_slip_margin(), t.rho);
    for (double ratio : {-0.5, 0.0, 0.2, 0.5, 0.8, 1.0, 1.3}) {
      const double w_e = ratio * w_r + 3.0;
      const double expected = t.c * w_e + t.d * w_r * (1.0 - beta);
      ASSERT_NEAR(det_sync(f, w_e).imag(), expected, 2e-5 * (std::fabs(t.c * w_e) + std::fabs(t.d * w_r)) + 1e-3)
          << "k " << k << ", w_r " << w_r << ", w_e " << w_e;
    }
  }
}
INSTANTIATE_TEST_SUITE_P(PoleFactor, StabilisedDetM, testing::Values(1.0, 1.5, 2.0));

// Consequence: G(0), which has the sign of w_e Im(det M) (section 11), is never negative where the
// drive can operate, |w_e - w_r| <= S (the slip bound), including the regenerating band where
// the pole-placement gain has G(0) < 0 (test_research_laws.cpp).
TEST(StabilisedGain, DcGainNonNegativeWithinTheSlipBound) {
  const afo::est::ObserverModel<float> m = continuous_model();
  const double s = product_slip_margin();
  for (double k : {1.0, 1.5}) {
    const Terms t = terms(m, k);
    int points = 0;
    for (double w_r = -500.0; w_r <= 500.0; w_r += 5.0) {
      const Matrix2 f = observer_matrix(m, m.rs_nominal, w_r, product_gain(m, k, s, w_r));
      for (double w_s = -s; w_s <= s * 1.0001; w_s += s / 20.0) {
        const double w_e = w_r + w_s;
        // float rounding of the gain, relative to the size of the terms that cancel
        const double rounding = 2e-5 * (std::fabs(t.c * w_e) + std::fabs(t.d * w_r)) * std::fabs(w_e);
        ASSERT_GE(w_e * det_sync(f, w_e).imag(), -rounding) << "k " << k << ", w_r " << w_r << ", w_e " << w_e;
        ++points;
      }
    }
    EXPECT_GT(points, 8000);
  }
}

// At zero speed the speed term vanishes and the stabilised gain is the pole placement:
// eig(F) = k eig(A).
TEST(StabilisedGain, AtStandstillObserverPolesAreKTimesMotorPoles) {
  const afo::est::ObserverModel<float> m = continuous_model();
  for (double k : {1.0, 1.5, 2.0}) {
    const Matrix2 f = observer_matrix(m, m.rs_nominal, 0.0, product_gain(m, k, product_slip_margin(), 0.0));
    std::array<cd, 2> motor = eigenvalues(motor_matrix(m, m.rs_nominal, 0.0));
    for (cd& z : motor) z *= k;
    EXPECT_LT(eigen_distance(eigenvalues(f), motor), 1e-4 * std::abs(motor[0])) << "k " << k;
  }
}

// k = 1 (the product's pole factor): K1 = H1 = K2 = 0, and above S/(1 - rho) (beta = 0) the gain
// is exactly zero, the open-loop model.
TEST(StabilisedGain, ProductPoleFactorGainVanishesAtHighSpeed) {
  const afo::est::ObserverModel<float> m = continuous_model();
  const double s = product_slip_margin(), top = s / (1.0 - terms(m, 1.0).rho);
  for (double w_r : {-300.0, 30.0, 80.0, 300.0}) {
    const afo::est::ObserverGain<float> g = product_gain(m, 1.0, s, w_r);
    EXPECT_FLOAT_EQ(g.current_row.re, 0.0f);
    EXPECT_FLOAT_EQ(g.current_row.im, 0.0f);
    EXPECT_FLOAT_EQ(g.flux_row.re, 0.0f);
    if (std::fabs(w_r) > top) EXPECT_FLOAT_EQ(g.flux_row.im, 0.0f) << w_r;
    else EXPECT_NE(g.flux_row.im, 0.0f) << w_r;
  }
}

}  // namespace
