// control/pi_controller.h: the discrete PI (forward-Euler integrator, conditional-integration
// anti-windup; docs/equations.md section 8.1), against its closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "control/pi_controller.h"

namespace {
using afo::ctl::PiGains;
using afo::ctl::PiState;
using afo::ctl::pi_step;

PiGains<float> gains(float kp, float ki_step) {
  PiGains<float> g;
  g.kp = kp;
  g.ki_step = ki_step;
  return g;
}

// Step response inside the limits: u_k = kp e + k ki_step e (the integral after k steps; the
// output of step k uses the integral before its own increment).
struct StepCase {
  float kp, ki_step, error;
};
class PiStepResponse : public testing::TestWithParam<StepCase> {};

TEST_P(PiStepResponse, OutputIsProportionalPlusIntegralOfTheError) {
  const StepCase c = GetParam();
  const PiGains<float> g = gains(c.kp, c.ki_step);
  PiState<float> s;
  for (int k = 0; k < 200; ++k) {
    bool saturated = true;
    const float u = pi_step(g, s, c.error, -1e6f, 1e6f, saturated);
    const float expected = c.kp * c.error + static_cast<float>(k) * c.ki_step * c.error;
    ASSERT_NEAR(u, expected, 1e-5f * (1.0f + std::abs(expected))) << "step " << k;
    ASSERT_FALSE(saturated);
  }
  EXPECT_NEAR(s.integral, 200.0f * c.ki_step * c.error, 1e-4f * (1.0f + std::abs(s.integral)));
}

INSTANTIATE_TEST_SUITE_P(Table, PiStepResponse,
                         testing::Values(StepCase{0.5f, 0.125f, 1.0f}, StepCase{2.0f, 0.01f, -0.3f},
                                         StepCase{0.0f, 0.25f, 2.0f}, StepCase{1.5f, 0.0f, 0.7f}));

// Anti-windup. kp = 0.5, ki_step = 0.125, e = 1, limit 1: the unlimited output reaches exactly 1
// after 4 steps (integral 0.5), the fifth step still integrates (1.0 is not above the limit) and
// from then on the integral would push the output out, so it stays at 0.625.
TEST(PiAntiWindup, IntegralStopsWhereItWouldPushTheOutputOut) {
  const PiGains<float> g = gains(0.5f, 0.125f);
  PiState<float> s;
  bool saturated = false;
  for (int k = 0; k < 1000; ++k) pi_step(g, s, 1.0f, -1.0f, 1.0f, saturated);
  EXPECT_TRUE(saturated);
  EXPECT_FLOAT_EQ(s.integral, 0.625f);
  EXPECT_FLOAT_EQ(pi_step(g, s, 1.0f, -1.0f, 1.0f, saturated), 1.0f);
  // Reversing the error leaves saturation in the first step (no stale integral to unwind):
  // u = -0.5 + 0.625.
  EXPECT_FLOAT_EQ(pi_step(g, s, -1.0f, -1.0f, 1.0f, saturated), 0.125f);
  EXPECT_FALSE(saturated);
}

TEST(PiAntiWindup, LowerLimitTheSame) {
  const PiGains<float> g = gains(0.5f, 0.125f);
  PiState<float> s;
  bool saturated = false;
  for (int k = 0; k < 1000; ++k) pi_step(g, s, -1.0f, -1.0f, 1.0f, saturated);
  EXPECT_FLOAT_EQ(s.integral, -0.625f);
  EXPECT_FLOAT_EQ(pi_step(g, s, -1.0f, -1.0f, 1.0f, saturated), -1.0f);
  EXPECT_TRUE(saturated);
}

// While the output is saturated an increment is held only if it pushes further out; one that
// pulls the output back in is taken, and the integral itself stays inside the limits.
TEST(PiAntiWindup, IntegratesTowardsTheInsideWhileSaturated) {
  const PiGains<float> g = gains(4.0f, 0.125f);
  PiState<float> s;
  s.integral = 0.5f;
  bool saturated = false;
  // e = -0.5: u = -2 + 0.5 below -1, the increment -0.0625 pushes out: held.
  EXPECT_FLOAT_EQ(pi_step(g, s, -0.5f, -1.0f, 1.0f, saturated), -1.0f);
  EXPECT_TRUE(saturated);
  EXPECT_FLOAT_EQ(s.integral, 0.5f);
  // Integral 1.5 (left outside by a limit change), e = -0.1: u = -0.4 + 1.5 = 1.1 above 1, the
  // increment -0.0125 pulls in: taken, and the result 1.4875 is clamped to the limit 1.
  s.integral = 1.5f;
  EXPECT_FLOAT_EQ(pi_step(g, s, -0.1f, -1.0f, 1.0f, saturated), 1.0f);
  EXPECT_TRUE(saturated);
  EXPECT_FLOAT_EQ(s.integral, 1.0f);
}

}  // namespace
