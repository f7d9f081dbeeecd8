// estimator/rs_adaptation.h, the product's decoupled law (docs/equations.md section 5): with the
// current error e = g_w dw + g_R dRs, g_w = u / D and g_R = v v_scale / D, the law's signal
//   dRs_est = cross(u, D e) / (v_scale cross(u, v))
// is exactly dRs, whatever the speed error dw; the PI drives it to zero, inside the gates and
// the clamp. (The Popov law of eq. (35), a research option, is in test_research_laws.cpp.)
#include <gtest/gtest.h>

#include <cmath>

#include "estimator/rs_adaptation.h"

namespace {
using afo::est::RsAdaptationParams;
using afo::est::RsAdaptationState;
using afo::est::RsErrorDirections;
using afo::num::Complex;

RsAdaptationParams<float> params() {
  RsAdaptationParams<float> p;
  p.min_sin_angle = 0.1f;
  p.kp = 0.5f;
  p.ki_step = 0.01f;
  p.rs_min = -1.0f;  // wide: the clamp has its own test
  p.rs_max = 1.0f;
  p.min_torque_current = 0.05f;
  p.min_stator_frequency = 0.01f;
  p.max_stator_frequency = 2.0f;
  p.max_speed_change = 1e-3f;
  p.change_filter = 0.5f;
  return p;
}

struct Geometry {
  Complex<float> u, v, det;
  float v_scale;
};
// The error the linearised steady state gives for speed error dw and Rs error dRs.
Complex<float> error_for(const Geometry& g, float dw, float drs) {
  const Complex<float> num = g.u * dw + g.v * (g.v_scale * drs);
  // num / det
  const float d2 = afo::num::norm2(g.det);
  return num * afo::num::conj(g.det) * (1.0f / d2);
}
RsErrorDirections<float> directions(const Geometry& g) {
  RsErrorDirections<float> d;
  d.u = g.u;
  d.v = g.v;
  d.det = g.det;
  d.v_scale = g.v_scale;
  return d;
}

struct Case {
  Geometry g;
  float dw, drs;
};
class DecoupledLaw : public testing::TestWithParam<Case> {};

// One step from Rs_hat = 0: the integral moves by ki_step dRs and the estimate is the integral
// plus kp dRs, for any speed error: the update has the direction of the Rs error and does not
// see the speed error.
TEST_P(DecoupledLaw, SignalIsTheRsErrorWhateverTheSpeedError) {
  const Case c = GetParam();
  const RsAdaptationParams<float> p = params();
  RsAdaptationState<float> s;
  afo::est::rs_adaptation_reset(s, 0.0f);
  afo::est::rs_adaptation_step(p, s, error_for(c.g, c.dw, c.drs), true, 0.2f, 0.1f,
                               directions(c.g), 0.0f);
  ASSERT_TRUE(s.active);
  const float tol = 1e-5f * (std::abs(c.drs) + std::abs(c.dw));
  EXPECT_NEAR(s.integral / p.ki_step, c.drs, tol);
  EXPECT_NEAR(s.estimate - s.integral, p.kp * c.drs, tol);
}
INSTANTIATE_TEST_SUITE_P(
    Table, DecoupledLaw,
    testing::Values(Case{{{1.0f, 0.2f}, {0.1f, 0.9f}, {0.02f, -0.01f}, 16.0f}, 0.0f, 0.05f},
                    Case{{{1.0f, 0.2f}, {0.1f, 0.9f}, {0.02f, -0.01f}, 16.0f}, 0.3f, 0.05f},
                    Case{{{1.0f, 0.2f}, {0.1f, 0.9f}, {0.02f, -0.01f}, 16.0f}, -0.3f, -0.02f},
                    Case{{{-0.4f, 0.7f}, {0.5f, 0.5f}, {-0.003f, 0.004f}, 2.0f}, 0.01f, -0.1f},
                    Case{{{0.2f, -0.1f}, {-0.3f, -0.8f}, {0.5f, 0.5f}, 1.0f}, -1.0f, 0.01f}));

// Freezing: nearly parallel directions (no load), each gate, and the frozen estimate is the
// integral (no proportional kick).
TEST(DecoupledLaw, FreezesWhenUnidentifiableOrOutsideTheGates) {
  const RsAdaptationParams<float> p = params();
  const Geometry good{{1.0f, 0.2f}, {0.1f, 0.9f}, {0.02f, -0.01f}, 16.0f};
  const Geometry parallel{{1.0f, 0.2f}, {1.0f, 0.29f}, {0.02f, -0.01f}, 16.0f};  // sin angle 0.085
  struct Gate {
    const char* what;
    Geometry g;
    bool enabled;
    float torque_current, stator_frequency, speed_change;
  };
  const Gate gates[] = {{"parallel directions", parallel, true, 0.2f, 0.1f, 0.0f},
                        {"switched off", good, false, 0.2f, 0.1f, 0.0f},
                        {"no torque current", good, true, 0.04f, 0.1f, 0.0f},
                        {"no stator frequency", good, true, -0.2f, -0.009f, 0.0f},
                        {"stator frequency above the upper gate", good, true, 0.2f, -2.01f, 0.0f},
                        {"accelerating", good, true, 0.2f, 0.1f, 2.1e-3f}};
  for (const Gate& gate : gates) {
    RsAdaptationState<float> s;
    afo::est::rs_adaptation_reset(s, 0.5f);
    s.estimate = 0.55f;  // a proportional part from the previous step
    afo::est::rs_adaptation_step(p, s, error_for(gate.g, 0.0f, 0.05f), gate.enabled,
                                 gate.torque_current, gate.stator_frequency, directions(gate.g), gate.speed_change);
    EXPECT_FALSE(s.active) << gate.what;
    EXPECT_FLOAT_EQ(s.integral, 0.5f) << gate.what;
    EXPECT_FLOAT_EQ(s.estimate, 0.5f) << gate.what;
  }
  // The same with both gates open and the directions apart: active (negative torque current and
  // stator frequency count by magnitude).
  RsAdaptationState<float> s;
  afo::est::rs_adaptation_reset(s, 0.5f);
  afo::est::rs_adaptation_step(p, s, error_for(good, 0.0f, 0.05f), true, -0.2f, -0.1f,
                               directions(good), 0.0f);
  EXPECT_TRUE(s.active);
  // ... and just below the upper stator-frequency gate.
  afo::est::rs_adaptation_step(p, s, error_for(good, 0.0f, 0.05f), true, 0.2f, -1.99f, directions(good), 0.0f);
  EXPECT_TRUE(s.active);
}

// The speed-change gate acts on a low-pass of the signed change: one spike does not freeze,
// a sustained acceleration does.
TEST(DecoupledLaw, SpeedChangeGateIsFiltered) {
  RsAdaptationParams<float> p = params();
  p.change_filter = 0.1f;
  const Geometry g{{1.0f, 0.2f}, {0.1f, 0.9f}, {0.02f, -0.01f}, 16.0f};
  RsAdaptationState<float> s;
  afo::est::rs_adaptation_reset(s, 0.5f);
  afo::est::rs_adaptation_step(p, s, error_for(g, 0.0f, 0.05f), true, 0.2f, 0.1f, directions(g), 5e-3f);
  EXPECT_TRUE(s.active);  // filtered change 5e-4
  for (int k = 0; k < 30; ++k)
    afo::est::rs_adaptation_step(p, s, error_for(g, 0.0f, 0.05f), true, 0.2f, 0.1f, directions(g), 5e-3f);
  EXPECT_FALSE(s.active);
}

// Clamp to [rs_min, rs_max] and the at_limit flag.
TEST(DecoupledLaw, ClampAndAtLimit) {
  RsAdaptationParams<float> p = params();
  p.rs_min = 0.2f;
  p.rs_max = 0.8f;
  const Geometry g{{1.0f, 0.2f}, {0.1f, 0.9f}, {0.02f, -0.01f}, 16.0f};
  RsAdaptationState<float> s;
  afo::est::rs_adaptation_reset(s, 0.5f);
  for (int k = 0; k < 2000; ++k)
    afo::est::rs_adaptation_step(p, s, error_for(g, 0.0f, 1.0f), true, 0.2f, 0.1f, directions(g), 0.0f);
  EXPECT_FLOAT_EQ(s.integral, 0.8f);
  EXPECT_FLOAT_EQ(s.estimate, 0.8f);
  EXPECT_TRUE(s.at_limit);
  for (int k = 0; k < 4000; ++k)
    afo::est::rs_adaptation_step(p, s, error_for(g, 0.0f, -1.0f), true, 0.2f, 0.1f, directions(g), 0.0f);
  EXPECT_FLOAT_EQ(s.integral, 0.2f);
  EXPECT_TRUE(s.at_limit);
  afo::est::rs_adaptation_step(p, s, error_for(g, 0.0f, 0.1f), true, 0.2f, 0.1f, directions(g), 0.0f);
  EXPECT_FALSE(s.at_limit);
}

}  // namespace
