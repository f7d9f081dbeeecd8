// Tests of afodrive-design. Each compares against an independent computation or a
// published/derived reference number, so a wrong sign or formula makes it fail.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../common/scratch_dir.h"
#include "../common/source_path.h"
#include "config/config_error.h"
#include "design/analysis.h"
#include "design/design_file.h"

using namespace afo::design;
using afo::cfg::MotorParams;

namespace {
const MotorParams& motor() {
  static const MotorParams m = afo::cfg::paper_motor();
  return m;
}
constexpr double kLam = 0.85;

Linearised lin_at(double omega_m, double torque, GainDesign d, double k) {
  const OperatingPoint op = field_oriented(motor(), omega_m, torque, kLam);
  return linearise(motor(), op, observer_gains(motor(), d, k, op.omega_r, motor().rs));
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }
}  // namespace

TEST(DesignReference, FieldOrientedSteadyState150) {
  const OperatingPoint op = field_oriented(motor(), 150.0, 0.75, kLam);
  EXPECT_NEAR(op.omega_e, 309.6933, 5e-5);
  EXPECT_NEAR(std::abs(op.v), 318.481, 5e-4);
  // the reference value is printed as 0.92081; the exact value is 0.920801 (i_d = lam/Lm, i_q = omega_s lam T_r/Lm).
  EXPECT_NEAR(std::abs(op.i), 0.92081, 1.5e-5);
  EXPECT_NEAR(std::abs(op.i), 0.9208008, 1e-6);
  // The steady state satisfies the plant equations (torque = load).
  const double te = 1.5 * motor().pole_pairs * motor().lm / motor().lr *
                    (op.lam.real() * op.i.imag() - op.lam.imag() * op.i.real());
  EXPECT_NEAR(te, 0.75, 1e-12);
}

TEST(DesignReference, GsCoefficients150NoLoad) {
  const Linearised lin = lin_at(150.0, 0.0, GainDesign::zero, 1.0);
  const TransferFunction tf = transfer_function(lin);
  const double l2 = kLam * kLam;
  const double num[] = {2.900255, 644.4871, 2.700333e5, 2.461230e7};
  const double den[] = {1, 444.4348, 1.455940e5, 1.835325e7, 8.098354e8};
  ASSERT_EQ(tf.num.size(), 4u);
  ASSERT_EQ(tf.den.size(), 5u);
  for (int k = 0; k < 4; ++k) EXPECT_LT(rel(tf.num[k] / l2, num[k]), 5e-7) << "num " << k;
  for (int k = 0; k < 5; ++k) EXPECT_LT(rel(tf.den[k], den[k]), 5e-7) << "den " << k;
  EXPECT_NEAR(tf.dc(), 0.021958, 5e-7);
  // Poles of docs/equations.md section 12.
  std::vector<cd> p = roots(tf.den);
  std::sort(p.begin(), p.end(), [](cd a, cd b) { return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag(); });
  EXPECT_NEAR(p[0].real(), -89.57693, 1e-4);
  EXPECT_NEAR(std::abs(p[0].imag()), 32.84534, 1e-4);
  EXPECT_NEAR(p[2].real(), -132.64046, 1e-4);
  EXPECT_NEAR(std::abs(p[2].imag()), 267.15466, 1e-4);
}

TEST(DesignTransferFunction, PolynomialEqualsStateSpaceOnImaginaryAxis) {
  for (GainDesign d : {GainDesign::zero, GainDesign::pole_placement, GainDesign::stabilised})
    for (double w : {150.0, 115.0, 80.0, 50.0, 25.0, 2.0, 0.5})
      for (double t : {-1.5, -0.75, 0.0, 0.75, 1.5}) {
        const Linearised lin = lin_at(w, t, d, 1.5);
        const TransferFunction tf = transfer_function(lin);
        for (double f : {0.0, 0.1, 1.0, 10.0, 100.0, 1e3, 1e4}) {
          const cd s(0.0, f);
          const cd a = tf.eval(s), b = eval_state_space(lin, s);
          EXPECT_LT(std::abs(a - b), 1e-9 * std::max(std::abs(b), 1e-12))
              << to_string(d) << " w=" << w << " T=" << t << " f=" << f;
        }
      }
}

TEST(DesignTransferFunction, NumeratorEqualsDeterminantDifference) {
  // N(s) = det(sI - F + b c) - det(sI - F): the second, independent route to the numerator.
  const Linearised lin = lin_at(50.0, 0.75, GainDesign::pole_placement, 1.5);
  const TransferFunction tf = transfer_function(lin);
  const Poly dn = charpoly(lin.F - lin.b * lin.c);
  const Poly d = charpoly(lin.F);
  ASSERT_EQ(dn.size(), 5u);
  EXPECT_NEAR(dn[0] - d[0], 0.0, 1e-12);
  for (int k = 1; k < 5; ++k) EXPECT_LT(std::abs(dn[k] - d[k] - tf.num[k - 1]), 1e-7 * std::abs(d[k])) << k;
}

TEST(DesignTransferFunction, G0ClosedFormMatchesStateSpace) {
  for (GainDesign d : {GainDesign::zero, GainDesign::pole_placement, GainDesign::stabilised})
    for (double w : {150.0, 25.0, 2.0, -40.0})
      for (double t : {-1.5, -0.3, 0.0, 1.0}) {
        const OperatingPoint op = field_oriented(motor(), w, t, kLam);
        const Gains g = observer_gains(motor(), d, 1.5, op.omega_r, motor().rs);
        const Linearised lin = linearise(motor(), op, g);
        const double ss = eval_state_space(lin, 0.0).real();
        EXPECT_LT(std::abs(g0_closed_form(motor(), op, g) - ss), 1e-10 * std::max(std::abs(ss), 1e-6));
        EXPECT_LT(std::abs(im_det_m_closed_form(motor(), op, g) - lin.M.determinant().imag()),
                  1e-9 * std::abs(lin.M.determinant()));
      }
}

TEST(DesignAppendixD, PrintedFormulaHasRightHalfPlanePolesAt150) {
  const OperatingPoint op = field_oriented(motor(), 150.0, 0.0, kLam);
  const TransferFunction printed = appendix_d_printed(motor(), op);
  const std::vector<cd> p = roots(printed.den);
  EXPECT_GT(max_real_part(p), 0.0);
  bool found = false;
  for (const cd& z : p)
    if (std::abs(z.real() - 22.35) < 0.01 && std::abs(std::abs(z.imag()) - 26.27) < 0.01) found = true;
  EXPECT_TRUE(found) << "expected +22.35 +/- 26.27j";
  // The state-space G(s) at the same point is stable and differs from the printed one.
  const TransferFunction tf = transfer_function(lin_at(150.0, 0.0, GainDesign::zero, 1.0));
  EXPECT_LT(max_real_part(roots(tf.den)), 0.0);
  EXPECT_GT(rel(printed.den[3], tf.den[3]), 1e-3);
  EXPECT_NEAR(printed.den[1], tf.den[1], 1e-9 * tf.den[1]);  // d1 is right
}

TEST(DesignObserverGain, PolePlacementGivesKTimesMotorPoles) {
  for (double k : {1.0, 1.2, 1.5, 2.0, 3.0})
    for (double w_m : {0.0, 2.0, 25.0, 150.0, 300.0, -100.0}) {
      const double wr = motor().pole_pairs * w_m;
      const Gains g = observer_gains(motor(), GainDesign::pole_placement, k, wr, motor().rs);
      std::vector<cd> pm = eigenvalues(real_form(stationary_model(motor(), wr, motor().rs)));
      std::vector<cd> po = eigenvalues(real_form(stationary_observer(motor(), wr, motor().rs, g)));
      auto key = [](cd a, cd b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); };
      for (cd& z : pm) z *= k;
      std::sort(pm.begin(), pm.end(), key);
      std::sort(po.begin(), po.end(), key);
      // Match each observer pole to the nearest k x motor pole.
      for (const cd& z : po) {
        double best = 1e300;
        for (const cd& y : pm) best = std::min(best, std::abs(z - y));
        EXPECT_LT(best, 1e-9 * std::abs(z)) << "k=" << k << " w=" << w_m;
      }
    }
}

// The published design (observer_gain.h, docs/equations.md section 7.4): the stationary-frame
// error dynamics have the real poles -alpha_i = -k (Rs/L_sigma + r_r) and
// -b = -(0.5/T_r + 0.2 |omega_r|) at every speed, and Im(det M) = (alpha_i + b) omega_e.
TEST(DesignObserverGain, PublishedPlacesPolesAtAlphaIAndB) {
  const Coefficients c = coefficients(motor(), motor().rs);
  for (double k : {1.0, 1.5, 3.0})
    for (double w_m : {0.0, 0.3, 2.0, -5.0, 12.15, 25.0, 150.0, -300.0}) {
      const double wr = motor().pole_pairs * w_m;
      const Gains g = observer_gains(motor(), GainDesign::published, k, wr, motor().rs);
      const double alpha_i = -k * c.a1;
      // 0.2f: the header's float literal (firmware rule), 3e-9 away from 0.2 in double.
      const double b = 0.5 / c.t_r + static_cast<double>(0.2f) * std::abs(wr);
      const Eigen::Vector2cd po = stationary_observer(motor(), wr, motor().rs, g).eigenvalues();
      for (double target : {-alpha_i, -b}) {
        const double best = std::min(std::abs(po(0) - target), std::abs(po(1) - target));
        EXPECT_LT(best, 1e-9 * alpha_i) << "k=" << k << " w=" << w_m << " target " << target;
      }
      for (double t : {-1.5, 0.0, 0.75}) {
        const OperatingPoint op = field_oriented(motor(), w_m, t, kLam);
        EXPECT_NEAR(im_det_m_closed_form(motor(), op, g), (alpha_i + b) * op.omega_e,
                    1e-8 * (alpha_i + b) * (1.0 + std::abs(op.omega_e)))
            << "k=" << k << " w=" << w_m << " T=" << t;
      }
    }
}

// The product's configuration (stabilised, k = 1 as in the firmware default and k = 1.5 as in the
// design file, firmware slip margin) and the published design: G(0) >= 0 wherever |omega_e| is
// above 0.5 rad/s electrical, on the low-speed grid of the closed-loop maps (-30..30 rad/s mech
// every 0.25, +-1.5 N m every 0.075) and on the design file's map range (-300..300, 10 rad/s steps).
// The zero and pole-placement gains have negative G(0) on the same grid (the test can fail).
TEST(DesignRegen, ProductAndPublishedGainsHaveNonNegativeDcGainOffZeroFrequency) {
  struct Case { GainDesign d; double k; };
  int negative_zero = 0, negative_pp = 0;
  for (const Case cs : {Case{GainDesign::stabilised, 1.0}, Case{GainDesign::stabilised, 1.5},
                        Case{GainDesign::published, 1.0}, Case{GainDesign::published, 1.5},
                        Case{GainDesign::zero, 1.0}, Case{GainDesign::pole_placement, 1.5}}) {
    int checked = 0, negative = 0;
    std::vector<double> speeds;
    for (int i = 0; i <= 240; ++i) speeds.push_back(-30.0 + 0.25 * i);
    for (int i = 0; i <= 60; ++i) speeds.push_back(-300.0 + 10.0 * i);
    for (double w : speeds)
      for (int j = 0; j <= 40; ++j) {
        const double t = -1.5 + 0.075 * j;
        const OperatingPoint op = field_oriented(motor(), w, t, kLam);
        if (std::abs(op.omega_e) < 0.5) continue;
        const double g0 = eval_state_space(lin_at(w, t, cs.d, cs.k), 0.0).real();
        ++checked;
        if (g0 < 0.0) ++negative;
        if (cs.d == GainDesign::stabilised || cs.d == GainDesign::published) {
          EXPECT_GE(g0, 0.0) << to_string(cs.d) << " k=" << cs.k << " w=" << w << " T=" << t << " omega_e=" << op.omega_e;
        }
      }
    EXPECT_GT(checked, 12000);
    if (cs.d == GainDesign::zero) negative_zero = negative;
    if (cs.d == GainDesign::pole_placement) negative_pp = negative;
  }
  EXPECT_GT(negative_zero, 100);
  EXPECT_GT(negative_pp, negative_zero);
}

TEST(DesignClosedLoop, PolynomialMatchesFiveByFiveEigenvalues) {
  const Linearised lin = normalised(lin_at(25.0, 0.5, GainDesign::stabilised, 1.5));
  const TransferFunction tf = transfer_function(lin);
  const double kp = 20.0, ki = 2000.0;
  std::vector<cd> a = roots(closed_loop_poly(tf, kp, ki));
  std::vector<cd> b = eigenvalues(closed_loop_matrix(lin, kp, ki));
  ASSERT_EQ(a.size(), 5u);
  for (const cd& z : a) {
    double best = 1e300;
    for (const cd& y : b) best = std::min(best, std::abs(z - y));
    EXPECT_LT(best, 1e-6 * std::max(1.0, std::abs(z)));
  }
}

TEST(DesignClosedLoop, RouthHurwitzAgreesWithEigenvaluesOnGrid) {
  int stable = 0, unstable = 0;
  for (GainDesign d : {GainDesign::zero, GainDesign::pole_placement})
    for (double w : {150.0, 25.0, 2.0})
      for (double t : {-1.5, -0.5, 0.0, 0.75}) {
        const Linearised lin = normalised(lin_at(w, t, d, 2.0));
        const TransferFunction tf = transfer_function(lin);
        for (int i = 0; i <= 20; ++i)
          for (int j = 0; j <= 20; ++j) {
            const double kp = -50.0 + 10.0 * i;        // includes negative gains
            const double ki = -5000.0 + 500.0 * j + 1.0;
            const bool rh = lienard_chipart_stable(closed_loop_poly(tf, kp, ki));
            const double re = max_real_part_eig(closed_loop_matrix(lin, kp, ki));
            if (std::abs(re) < 1e-6) continue;  // on the boundary: undecidable numerically
            EXPECT_EQ(rh, re < 0.0) << to_string(d) << " w=" << w << " T=" << t << " kp=" << kp
                                    << " ki=" << ki << " re=" << re;
            (rh ? stable : unstable)++;
          }
      }
  EXPECT_GT(stable, 100);
  EXPECT_GT(unstable, 100);
}

TEST(DesignClosedLoop, LienardChipartKnownPolynomials) {
  EXPECT_TRUE(lienard_chipart_stable(poly_mul(poly_mul({1, 1}, {1, 2}), {1, 2, 5})));
  EXPECT_FALSE(lienard_chipart_stable(poly_mul(poly_mul({1, 1}, {1, 2}), {1, -2, 5})));
  EXPECT_FALSE(lienard_chipart_stable({1, 0, 1}));  // marginal
  EXPECT_FALSE(lienard_chipart_stable(poly_mul({1, 1}, {1, 0.1, 100})) == false);
}

TEST(DesignClosedLoop, DesignRuleReachesTargetBandwidth) {
  const Linearised lin = normalised(lin_at(150.0, 0.0, GainDesign::stabilised, 1.5));
  const TransferFunction tf = transfer_function(lin);
  const PiDesign d = design_pi(tf, 30.0, 100.0);
  ASSERT_TRUE(d.reached);
  EXPECT_NEAR(d.slowest, -30.0, 1e-6);
  EXPECT_NEAR(d.ki / d.kp, 100.0, 1e-9);
  EXPECT_NEAR(max_real_part_eig(closed_loop_matrix(lin, d.kp, d.ki)), -30.0, 1e-5);
}

TEST(DesignRegen, ZeroGainBandBoundaryIsTrOverTsPlusTr) {
  const double rho = regen_band_closed_form(motor());
  EXPECT_NEAR(rho, 0.575678, 1e-6);
  for (double w : {10.0, 50.0, 150.0, 300.0}) {
    const double r = regen_band_boundary(motor(), GainDesign::zero, 1.0, w, kLam, 0.2, 0.95);
    EXPECT_NEAR(r, rho, 1e-6) << "w=" << w;
  }
  // Inside the band G(0) < 0, outside > 0.
  auto g0_at = [](double ratio) {
    const double wr = 2.0 * 50.0, ws = ratio * wr - wr;
    const double t = 1.5 * 2 * kLam * kLam * ws / motor().rr;
    return eval_state_space(lin_at(50.0, t, GainDesign::zero, 1.0), 0.0).real();
  };
  EXPECT_LT(g0_at(0.3), 0.0);
  EXPECT_GT(g0_at(0.8), 0.0);
  // Pole placement: k times wider (docs/equations.md section 11).
  const double rk = regen_band_boundary(motor(), GainDesign::pole_placement, 1.5, 50.0, kLam, 0.2, 0.99);
  EXPECT_NEAR(rk, 1.5 * rho, 1e-6);
}

TEST(DesignRegen, StabilisedGainHasNonNegativeDcGainOutsideZeroFrequency) {
  int checked = 0;
  for (int i = 0; i <= 30; ++i)
    for (int j = 0; j <= 30; ++j) {
      const double w = -300.0 + 20.0 * i;
      const double t = -1.5 + 0.1 * j;
      const OperatingPoint op = field_oriented(motor(), w, t, kLam);
      if (std::abs(op.omega_e) < 1.0) continue;  // the unobservable point
      const double g0 = eval_state_space(lin_at(w, t, GainDesign::stabilised, 1.5), 0.0).real();
      EXPECT_GE(g0, 0.0) << "w=" << w << " T=" << t;
      ++checked;
    }
  EXPECT_GT(checked, 900);
  // And the zero gain does have negative G(0) somewhere on that grid (the test can fail).
  const OperatingPoint op = field_oriented(motor(), 10.0, -1.5, kLam);
  EXPECT_LT(eval_state_space(lin_at(10.0, -1.5, GainDesign::zero, 1.0), 0.0).real(), 0.0) << op.omega_e;
}

TEST(DesignSensitivity, NoLoadSlopeMatchesClosedForm) {
  for (GainDesign d : {GainDesign::zero, GainDesign::pole_placement, GainDesign::stabilised})
    for (double w : {0.5, 2.0, 5.0, 100.0}) {
      const OperatingPoint op = field_oriented(motor(), w, 0.0, kLam);
      const double slope = rs_sensitivity_slope(motor(), op, d, 1.5, 1e-5 * motor().rs);
      const double closed = motor().rr / (motor().lm * motor().lm * op.omega_e);
      EXPECT_LT(rel(slope, closed), 1e-6) << to_string(d) << " w=" << w << " slope=" << slope;
    }
}

TEST(DesignSensitivity, ContinuationStartsAtTrueSpeedAndLosesEquilibriumAtLowSpeed) {
  const OperatingPoint op = field_oriented(motor(), 100.0, 0.0, kLam);
  const auto pts = rs_sensitivity(motor(), op, GainDesign::stabilised, 1.5, 20.0, 2000.0, {0.5, 1.0, 2.0, 3.0});
  ASSERT_EQ(pts.size(), 4u);
  EXPECT_TRUE(pts[1].found);
  EXPECT_NEAR(pts[1].omega_hat, op.omega_r, 1e-8);
  for (const auto& p : pts) EXPECT_TRUE(p.found) << p.rs_ratio;
  // Higher Rs_hat -> overestimated speed (the sign of Rr / (Lm^2 omega_e)).
  EXPECT_GT(pts[2].omega_hat, op.omega_r);
  EXPECT_LT(pts[0].omega_hat, op.omega_r);
}

TEST(DesignFile, RepositoryDesignLoadsAndUnknownKeyIsRejected) {
  const DesignSpec d = load_design_file(afo::test::source_path("designs/paper_250w.toml"));
  EXPECT_NEAR(d.motor.rs, 38.0061, 1e-3);
  const std::string bad = afo::test::scratch_file("afo_test_design_", "bad_design.toml");
  {
    std::ofstream f(bad);
    f << "[design]\nmotor = \"" << afo::test::source_path("motors/paper_250w.toml") << "\"\n[observer]\nk = 1.5\nkk = 2\n";
  }
  try {
    load_design_file(bad);
    FAIL() << "unknown key accepted";
  } catch (const afo::cfg::ConfigError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(std::string(e.what()).find("kk"), std::string::npos) << e.what();
  }
  {
    std::ofstream f(bad);
    f << "[design]\nmotor = \"" << afo::test::source_path("motors/paper_250w.toml") << "\"\n[observer]\ngain = \"big\"\n";
  }
  try {
    load_design_file(bad);
    FAIL() << "bad gain accepted";
  } catch (const afo::cfg::ConfigError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_EQ(e.key(), "observer.gain");
  }
}
