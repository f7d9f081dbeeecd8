// control/voltage_limit.h: the steady-state torque-current limits from the voltage circle (the
// roots of a i_q^2 + b |i_q| + c = 0) and the maximum-torque-per-voltage flux floor
// (docs/equations.md section 8.3a), against the steady-state voltage they are derived from:
//   v_d = Rs i_d - w L_sigma i_q,   v_q = Rs i_q + w Ls i_d.
#include <gtest/gtest.h>

#include <cmath>

#include "control/voltage_limit.h"

namespace {
using afo::ctl::VoltageLimitParams;
using afo::ctl::VoltageLimitState;
using afo::ctl::VoltageLimits;

VoltageLimitParams<float> params() {
  VoltageLimitParams<float> p;
  p.ls = 2.4f;
  p.l_sigma = 0.62f;
  p.lm_over_ls = 0.86f;
  p.rs = 0.41f;
  p.min_speed = 0.05f;
  p.filter = 0.05f;
  return p;
}

double voltage(const VoltageLimitParams<float>& p, double w, double i_d, double i_q) {
  const double vd = p.rs * i_d - w * p.l_sigma * i_q;
  const double vq = p.rs * i_q + w * p.ls * i_d;
  return std::sqrt(vd * vd + vq * vq);
}

// A settled filter: the limits at |omega_e| = w exactly.
VoltageLimits<float> settled(const VoltageLimitParams<float>& p, float w, float v_max) {
  VoltageLimitState<float> s;
  s.omega_e = w;
  return afo::ctl::voltage_limits(p, s, w, v_max);
}

struct Point {
  float w, i_d;
};
class OnTheCircle : public testing::TestWithParam<Point> {};
// Motoring (i_q with the sign of omega_e) and generating (the opposite sign) limits put the
// steady-state voltage exactly on the circle.
TEST_P(OnTheCircle, BothRootsGiveVMax) {
  const VoltageLimitParams<float> p = params();
  const float v_max = 1.0f;
  const VoltageLimits<float> l = settled(p, GetParam().w, v_max);
  ASSERT_TRUE(l.active);
  float mot = 0, gen = 0;
  afo::ctl::voltage_limited_iq(p, l, GetParam().i_d, 100.0f, mot, gen);
  ASSERT_GT(mot, 0.0f);
  EXPECT_GT(gen, mot);  // the resistive drop helps when generating
  EXPECT_NEAR(voltage(p, GetParam().w, GetParam().i_d, mot), v_max, 2e-5);
  EXPECT_NEAR(voltage(p, GetParam().w, GetParam().i_d, -gen), v_max, 2e-5);
}
INSTANTIATE_TEST_SUITE_P(Table, OnTheCircle,
                         testing::Values(Point{1.0f, 0.3f}, Point{1.5f, 0.2f}, Point{2.5f, 0.1f}, Point{1.2f, 0.05f}));

TEST(VoltageLimits, FallbackCapsAndInactiveAndNoRoom) {
  const VoltageLimitParams<float> p = params();
  float mot = 0, gen = 0;
  // Plenty of voltage: both capped at the fallback.
  afo::ctl::voltage_limited_iq(p, settled(p, 0.1f, 1.0f), 0.3f, 0.5f, mot, gen);
  EXPECT_FLOAT_EQ(mot, 0.5f);
  EXPECT_FLOAT_EQ(gen, 0.5f);
  // Below min_speed no limit applies.
  const VoltageLimits<float> idle = settled(p, 0.04f, 0.01f);
  EXPECT_FALSE(idle.active);
  EXPECT_FLOAT_EQ(idle.flux_floor, 0.0f);
  afo::ctl::voltage_limited_iq(p, idle, 0.3f, 0.5f, mot, gen);
  EXPECT_FLOAT_EQ(mot, 0.5f);
  // The flux current alone exceeds the circle: no torque current fits.
  afo::ctl::voltage_limited_iq(p, settled(p, 3.0f, 1.0f), 0.3f, 0.5f, mot, gen);
  EXPECT_FLOAT_EQ(mot, 0.0f);
  EXPECT_FLOAT_EQ(gen, 0.0f);
}

// lam_floor = (Lm/Ls)(v_max/|w|)/sqrt(2), and the frequency filter is a first-order low-pass
// of |omega_e|: after k steps |w| (1 - (1 - filter)^k).
TEST(VoltageLimits, FluxFloorAndFilter) {
  const VoltageLimitParams<float> p = params();
  EXPECT_NEAR(settled(p, 2.0f, 1.1f).flux_floor, 0.86 * 1.1 / 2.0 / std::sqrt(2.0), 1e-6);
  VoltageLimitState<float> s;
  for (int k = 1; k <= 60; ++k) {
    const VoltageLimits<float> l = afo::ctl::voltage_limits(p, s, -2.0f, 1.0f);
    ASSERT_NEAR(l.omega, 2.0 * (1.0 - std::pow(0.95, k)), 1e-5) << k;
  }
}

}  // namespace
