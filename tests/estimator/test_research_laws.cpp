// The estimator's research options (estimator/research), beside the product's laws
// (test_observer_gain.cpp, test_rs_adaptation.cpp): the observer-gain designs zero,
// pole_placement and published (docs/equations.md sections 7.1, 7.2, 7.4) and the Popov Rs law of
// eq. (35) (section 5). Continuous model of the paper motor (h = 1 s, unit bases).
#include <gtest/gtest.h>

#include <cmath>

#include "estimator_research/observer_gain_designs.h"
#include "estimator_research/popov_rs_law.h"
#include "gain_test_util.h"

namespace {
using namespace afo::test;
using afo::num::Complex;
namespace research = afo::est::research;

afo::est::ObserverGain<float> gain(const afo::est::ObserverModel<float>& m, research::ObserverGainDesign design, double k,
                                   double slip_margin, double w_r) {
  const research::GainPlan<float> plan =
      research::plan_gain(m, m.rs_nominal, design, static_cast<float>(k), static_cast<float>(slip_margin));
  return research::gain(plan, static_cast<float>(w_r));
}

// The research selector's stabilised design is the product's gain.
TEST(ResearchGain, StabilisedIsTheProductGain) {
  const afo::est::ObserverModel<float> m = continuous_model();
  for (double w_r : {-300.0, 0.0, 30.0, 80.0, 400.0}) {
    const afo::est::ObserverGain<float> a = gain(m, research::kGainStabilised, 1.5, product_slip_margin(), w_r);
    const afo::est::ObserverGain<float> b = product_gain(m, 1.5, product_slip_margin(), w_r);
    EXPECT_EQ(a.current_row.re, b.current_row.re);
    EXPECT_EQ(a.current_row.im, b.current_row.im);
    EXPECT_EQ(a.flux_row.re, b.flux_row.re);
    EXPECT_EQ(a.flux_row.im, b.flux_row.im);
  }
}

TEST(ZeroGain, NoCorrectionAtAnySpeed) {
  const afo::est::ObserverModel<float> m = continuous_model();
  for (double w_r : {-300.0, 0.0, 17.0, 400.0}) {
    const afo::est::ObserverGain<float> g = gain(m, research::kGainZero, 1.7, product_slip_margin(), w_r);
    EXPECT_EQ(g.current_row.re, 0.0f);
    EXPECT_EQ(g.current_row.im, 0.0f);
    EXPECT_EQ(g.flux_row.re, 0.0f);
    EXPECT_EQ(g.flux_row.im, 0.0f);
  }
}

// Section 7.2: with both rows the observer poles are k times the motor poles at every speed.
struct PoleCase {
  double k, w_r;
};
class PolePlacement : public testing::TestWithParam<PoleCase> {};
TEST_P(PolePlacement, ObserverPolesAreKTimesMotorPoles) {
  const afo::est::ObserverModel<float> m = continuous_model();
  const PoleCase c = GetParam();
  const Matrix2 f = observer_matrix(m, m.rs_nominal, c.w_r,
                                    gain(m, research::kGainPolePlacement, c.k, product_slip_margin(), c.w_r));
  std::array<cd, 2> motor = eigenvalues(motor_matrix(m, m.rs_nominal, c.w_r));
  for (cd& z : motor) z *= c.k;
  EXPECT_LT(eigen_distance(eigenvalues(f), motor), 2e-5 * std::abs(motor[0]) + 1e-3);
}
INSTANTIATE_TEST_SUITE_P(Table, PolePlacement,
                         testing::Values(PoleCase{1.5, 0.0}, PoleCase{1.5, 100.0}, PoleCase{1.5, -314.0},
                                         PoleCase{2.0, 50.0}, PoleCase{3.0, 500.0}, PoleCase{1.0, 200.0}));

// Section 7.3: pole placement (K2 + n H2 = 0) has Im(det M) = c w_e + d w_r and, with d < 0, the
// regenerating band 0 < w_e/w_r < rho = -d/c where G(0) < 0 (the band the stabilised gain
// closes): rho = 0.8635 at k = 1.5.
TEST(PolePlacementBand, DcGainNegativeInTheRegeneratingBand) {
  const afo::est::ObserverModel<float> m = continuous_model();
  const double k = 1.5;
  const afo::est::ObserverGain<float> g0 = gain(m, research::kGainPolePlacement, k, 0.0, 0.0);
  const double gamma = m.rs_nominal * m.rs_to_gamma;
  const double c = gamma - g0.current_row.re + m.inv_sigma_tr, d = g0.current_row.re + m.n * g0.flux_row.re - gamma;
  EXPECT_NEAR(-d / c, 0.8635, 1e-4);
  for (double w_r : {20.0, 60.0, -100.0}) {
    const Matrix2 f = observer_matrix(m, m.rs_nominal, w_r, gain(m, research::kGainPolePlacement, k, 0.0, w_r));
    for (double ratio : {0.1, 0.4, 0.8}) {
      const double w_e = ratio * w_r;
      EXPECT_NEAR(det_sync(f, w_e).imag(), c * w_e + d * w_r, 1e-4 * std::fabs(c * w_e) + 1e-2);
      EXPECT_LT(w_e * det_sync(f, w_e).imag(), 0.0) << "w_r " << w_r << ", ratio " << ratio;
    }
    EXPECT_GT(w_r * det_sync(f, 0.9 * w_r).imag(), 0.0);  // outside the band
  }
}

// Section 7.4: the published design places the stationary-frame error poles at -alpha_i and -b,
// alpha_i = k (gamma + r_r), b = (0.5 + 0.2 |w_r T_r|)/T_r, and gives Im(det M) = (alpha_i + b) w_e.
class Published : public testing::TestWithParam<double> {};
TEST_P(Published, PolesAndDetM) {
  const afo::est::ObserverModel<float> m = continuous_model();
  const double k = 1.0, w_r = GetParam();
  const Matrix2 f = observer_matrix(m, m.rs_nominal, w_r, gain(m, research::kGainPublished, k, 0.0, w_r));
  const double alpha_i = k * (m.rs_nominal * m.rs_to_gamma + m.r_r);
  const double b = (0.5 + 0.2 * std::fabs(w_r * kTr)) / kTr;
  EXPECT_LT(eigen_distance(eigenvalues(f), {cd(-alpha_i), cd(-b)}), 2e-5 * alpha_i + 1e-3) << w_r;
  for (double w_e : {-50.0, 5.0, 0.3 * w_r, w_r}) {
    EXPECT_NEAR(det_sync(f, w_e).imag(), (alpha_i + b) * w_e, 1e-4 * (alpha_i + b) * (std::fabs(w_e) + std::fabs(w_r)) + 1e-2)
        << "w_r " << w_r << ", w_e " << w_e;
  }
}
INSTANTIATE_TEST_SUITE_P(RotorSpeed, Published, testing::Values(0.0, 10.0, 24.0, -60.0, 300.0));

// The Popov law, eq. (35) with the sign corrected: eps_R = Re(e conj(i_hat)) / |i_hat|^2 and
// Rs_hat = Rs_I - K_PR eps_R, Rs_I -= K_IR h eps_R. A measured current larger than the estimate
// along i_hat means the observer's Rs is too high: Rs_hat falls; an error orthogonal to i_hat
// changes nothing.
struct PopovCase {
  Complex<float> e;
  float expected_eps;  // Re(e conj(i_hat)) / |i_hat|^2 with i_hat = (0.3, 0.4)
};
class PopovLaw : public testing::TestWithParam<PopovCase> {};

// The gates open for the inputs used below (|i_q| 0.2, |omega_e| 0.1 pu, no acceleration), the
// clamp out of the way; the decoupled law's own gains unused (the Popov law brings its own).
afo::est::RsAdaptationParams<float> open_gates() {
  afo::est::RsAdaptationParams<float> p = afo::test::observer_params().rs;
  p.kp = 0.0f;
  p.ki_step = 0.0f;
  p.rs_min = -1.0f;
  p.rs_max = 1.0f;
  return p;
}
research::PopovRsParams<float> popov_params(float kp, float ki_step) {
  research::PopovRsParams<float> popov;
  popov.kp = kp;
  popov.ki_step = ki_step;
  popov.min_current_sq = 0.01f;
  return popov;
}

TEST_P(PopovLaw, UpdateDirection) {
  afo::est::RsAdaptationState<float> s;
  afo::est::rs_adaptation_reset(s, 0.0f);
  research::popov_rs_step(open_gates(), popov_params(0.2f, 0.01f), s, GetParam().e, Complex<float>(0.3f, 0.4f), true,
                          0.2f, 0.1f, 0.0f);
  ASSERT_TRUE(s.active);
  EXPECT_NEAR(s.integral, -0.01f * GetParam().expected_eps, 1e-7f);
  EXPECT_NEAR(s.estimate, -0.21f * GetParam().expected_eps, 1e-6f);
}
INSTANTIATE_TEST_SUITE_P(Table, PopovLaw,
                         testing::Values(PopovCase{{0.03f, 0.04f}, 0.1f},       // along i_hat: Rs_hat falls
                                         PopovCase{{-0.06f, -0.08f}, -0.2f},   // against: rises
                                         PopovCase{{0.4f, -0.3f}, 0.0f},        // orthogonal: no change
                                         PopovCase{{0.1f, 0.0f}, 0.12f}));

// The normalisation floor: below min_current_sq the error is divided by the floor.
TEST(PopovLawFloor, SmallCurrentUsesTheFloor) {
  afo::est::RsAdaptationState<float> s;
  afo::est::rs_adaptation_reset(s, 0.0f);
  // i_hat = (0.05, 0): |i_hat|^2 = 0.0025 below the floor 0.01; e = (0.001, 0): eps = 5e-5 / 0.01.
  research::popov_rs_step(open_gates(), popov_params(0.0f, 1.0f), s, Complex<float>(0.001f, 0.0f),
                          Complex<float>(0.05f, 0.0f), true, 0.2f, 0.1f, 0.0f);
  ASSERT_TRUE(s.active);
  EXPECT_NEAR(s.integral, -0.005f, 1e-7f);
}

}  // namespace
