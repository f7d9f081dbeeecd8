// The magnetising curve psi_m(i_m) (config/magnetising_curve.h): the table passes through its
// knots, is odd, increasing and C1, its inverse is exact, and the analytic form is the
// motulator L_m(psi) = L_mu / (1 + (beta psi)^S).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "config/magnetising_curve.h"

using afo::cfg::MagnetisingCurve;

namespace {
// A saturating curve: 0.3 H up to 2 A, then bending over (the shape of a real no-load curve).
const std::vector<double> kI = {1.0, 2.0, 3.0, 4.0, 6.0, 9.0};
const std::vector<double> kPsi = {0.30, 0.60, 0.82, 0.95, 1.08, 1.17};
}  // namespace

TEST(MagnetisingCurve, TablePassesThroughItsKnotsAndTheOrigin) {
  const MagnetisingCurve c = MagnetisingCurve::table(kI, kPsi);
  EXPECT_DOUBLE_EQ(c.psi_m(0.0), 0.0);
  for (size_t k = 0; k < kI.size(); ++k) {
    EXPECT_NEAR(c.psi_m(kI[k]), kPsi[k], 1e-12) << k;
    EXPECT_NEAR(c.i_m(kPsi[k]), kI[k], 1e-9) << k;
  }
  ASSERT_EQ(c.knot_current().size(), kI.size() + 1);
  EXPECT_EQ(c.knot_current().front(), 0.0);
}

TEST(MagnetisingCurve, TableIsOddIncreasingAndItsInverseIsExact) {
  const MagnetisingCurve c = MagnetisingCurve::table(kI, kPsi);
  double prev = -1e9;
  for (double i = -15.0; i <= 15.0; i += 0.01) {
    const double psi = c.psi_m(i);
    EXPECT_GT(psi, prev) << i;
    EXPECT_NEAR(c.psi_m(-i), -psi, 1e-14) << i;
    EXPECT_NEAR(c.i_m(psi), i, 1e-9 * std::max(1.0, std::abs(i))) << i;
    EXPECT_GT(c.lm_incremental(i), 0.0) << i;
    prev = psi;
  }
}

TEST(MagnetisingCurve, TableIncrementalInductanceIsTheContinuousSlope) {
  const MagnetisingCurve c = MagnetisingCurve::table(kI, kPsi);
  const double h = 1e-6;
  for (double i = 0.05; i < 12.0; i += 0.05) {
    const double numeric = (c.psi_m(i + h) - c.psi_m(i - h)) / (2.0 * h);
    EXPECT_NEAR(c.lm_incremental(i), numeric, 1e-5) << i;
  }
  // C1 at a knot: the slope from both sides agrees.
  for (double knot : kI) EXPECT_NEAR(c.lm_incremental(knot - 1e-9), c.lm_incremental(knot + 1e-9), 1e-6) << knot;
  // Beyond the last knot the curve goes on straight with the last secant.
  const double last_secant = (1.17 - 1.08) / (9.0 - 6.0);
  EXPECT_NEAR(c.lm_incremental(20.0), last_secant, 1e-12);
  EXPECT_NEAR(c.psi_m(20.0), 1.17 + last_secant * 11.0, 1e-12);
  // At the origin, the first secant (odd symmetry).
  EXPECT_NEAR(c.lm_static(0.0), 0.30, 1e-12);
  EXPECT_NEAR(c.lm_incremental(0.0), 0.30, 1e-12);
}

TEST(MagnetisingCurve, TableStaticInductanceIsFluxOverCurrent) {
  const MagnetisingCurve c = MagnetisingCurve::table(kI, kPsi);
  EXPECT_NEAR(c.lm_static(4.0), 0.95 / 4.0, 1e-12);
  EXPECT_NEAR(c.lm_static(-4.0), 0.95 / 4.0, 1e-12);
  EXPECT_NEAR(c.lm_static(2.5), c.psi_m(2.5) / 2.5, 1e-15);
}

TEST(MagnetisingCurve, TableRejectsCurvesThatDoNotRise) {
  EXPECT_THROW(MagnetisingCurve::table({1.0, 2.0}, {0.3, 0.3}), std::invalid_argument);
  EXPECT_THROW(MagnetisingCurve::table({1.0, 1.0}, {0.3, 0.4}), std::invalid_argument);
  EXPECT_THROW(MagnetisingCurve::table({1.0, 2.0}, {0.3}), std::invalid_argument);
  EXPECT_THROW(MagnetisingCurve::table({0.0, 2.0}, {0.0, 0.4}), std::invalid_argument);
}

TEST(MagnetisingCurve, InversePowerIsTheMotulatorForm) {
  // The 2.2 kW machine of motors/motulator_2p2kw.toml's source: L_su 0.34 H, beta 0.84, S 7.
  const MagnetisingCurve c = MagnetisingCurve::inverse_power(0.34, 0.84, 7.0);
  for (double psi : {0.1, 0.5, 1.0, 1.04, 1.3, 2.0}) {
    const double l = 0.34 / (1.0 + std::pow(0.84 * psi, 7.0));
    const double i = psi / l;
    EXPECT_NEAR(c.i_m(psi), i, 1e-12 * i) << psi;
    EXPECT_NEAR(c.psi_m(i), psi, 1e-12) << psi;
    EXPECT_NEAR(c.lm_static(i), l, 1e-12) << psi;
    EXPECT_NEAR(c.lm_incremental(i), 0.34 / (1.0 + 8.0 * std::pow(0.84 * psi, 7.0)), 1e-12) << psi;
    EXPECT_NEAR(c.psi_m(-i), -psi, 1e-12) << psi;
  }
  EXPECT_DOUBLE_EQ(c.lm_static(0.0), 0.34);
  EXPECT_THROW(MagnetisingCurve::inverse_power(0.34, -0.84, 7.0), std::invalid_argument);
  EXPECT_THROW(MagnetisingCurve::inverse_power(0.34, 0.84, 0.0), std::invalid_argument);
}

// A curve that bends sharply (the flux nearly stops rising after a knee): an interpolant with
// plain averaged slopes would overshoot and fall behind the knee; the shape-preserving one
// stays increasing.
TEST(MagnetisingCurve, TableStaysIncreasingAtASharpKnee) {
  const MagnetisingCurve c = MagnetisingCurve::table({1.0, 2.0, 3.0, 4.0}, {1.0, 2.0, 2.02, 2.04});
  double prev = 0.0;
  for (double i = 0.001; i <= 5.0; i += 0.001) {
    EXPECT_GT(c.psi_m(i), prev) << i;
    EXPECT_GT(c.lm_incremental(i), 0.0) << i;
    EXPECT_LE(c.psi_m(i), 2.04 + 0.02 * (i > 4.0 ? i - 4.0 : 0.0) + 1e-12) << i;
    prev = c.psi_m(i);
  }
}
