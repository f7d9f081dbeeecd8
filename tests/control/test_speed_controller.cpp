// control/speed_controller.h: the speed PI designed for a double pole at -alpha_s on the
// mechanics J d omega/dt = T - T_L (kp = 2 alpha_s J, ki = alpha_s^2 J; docs/equations.md
// section 8.2). The closed loop is simulated with a step much shorter than 1/alpha_s and
// compared with the continuous closed forms. The low-speed gain schedule has its own tests
// (test_speed_schedule.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "control/speed_controller.h"

namespace {
using afo::ctl::SpeedControllerParams;
using afo::ctl::SpeedControllerState;

const double kStep = 1e-4;  // speed-loop period h [s]

SpeedControllerParams<float> design(double alpha, double inertia) {
  SpeedControllerParams<float> p;
  p.pi.kp = static_cast<float>(2.0 * alpha * inertia);
  p.pi.ki_step = static_cast<float>(alpha * alpha * inertia * kStep);
  p.pi_low_speed = p.pi;
  p.scheduled = false;
  p.low_speed_limit = 0.0f;
  p.low_speed_blend = 1.0f;
  p.max_accel_step = 0.0f;
  return p;
}

struct Loop {
  double alpha, inertia;
};
class DoublePole : public testing::TestWithParam<Loop> {};

// Reference step: Omega/Omega* = (2 a s + a^2)/(s + a)^2, so
//   omega(t) = 1 - e^{-a t} + a t e^{-a t},  overshoot e^{-2} at t = 2/a.
TEST_P(DoublePole, ReferenceStepResponse) {
  const Loop l = GetParam();
  const SpeedControllerParams<float> p = design(l.alpha, l.inertia);
  SpeedControllerState<float> s;
  double omega = 0.0, peak = 0.0, worst = 0.0;
  const int n = static_cast<int>(6.0 / l.alpha / kStep);
  for (int k = 0; k < n; ++k) {
    const double t = k * kStep;
    const double a = l.alpha * t;
    worst = std::fmax(worst, std::fabs(omega - (1.0 - std::exp(-a) + a * std::exp(-a))));
    const float torque = afo::ctl::speed_control(p, s, 1.0f, static_cast<float>(omega), -1e3f, 1e3f);
    omega += kStep * torque / l.inertia;
    peak = std::fmax(peak, omega);
  }
  // The discrete loop departs from the continuous one by O(alpha h): measured 0.40 alpha h at
  // most over the response and 0.14 alpha h at the peak.
  EXPECT_LT(worst, 0.6 * l.alpha * kStep) << "largest deviation from the closed form";
  EXPECT_NEAR(peak, 1.0 + std::exp(-2.0), 0.3 * l.alpha * kStep);
}

// Load step T_L at t = 0 from rest: Omega/T_L = -s/(J (s + a)^2), omega(t) = -(T_L/J) t e^{-a t},
// the largest dip T_L/(J a e) at t = 1/a, then back to the reference (integral action).
TEST_P(DoublePole, LoadStepResponse) {
  const Loop l = GetParam();
  const SpeedControllerParams<float> p = design(l.alpha, l.inertia);
  SpeedControllerState<float> s;
  const double load = 0.5;
  double omega = 0.0, dip = 0.0, worst = 0.0;
  const int n = static_cast<int>(10.0 / l.alpha / kStep);
  for (int k = 0; k < n; ++k) {
    const double t = k * kStep;
    worst = std::fmax(worst, std::fabs(omega + load / l.inertia * t * std::exp(-l.alpha * t)));
    const float torque = afo::ctl::speed_control(p, s, 0.0f, static_cast<float>(omega), -1e3f, 1e3f);
    omega += kStep * (torque - load) / l.inertia;
    dip = std::fmin(dip, omega);
  }
  const double dip_closed = load / (l.inertia * l.alpha * std::exp(1.0));
  // Measured: 0.63 alpha h of the dip at most over the response, 0.50 alpha h at the dip.
  EXPECT_LT(worst, 1.0 * l.alpha * kStep * dip_closed);
  EXPECT_NEAR(-dip, dip_closed, 0.75 * l.alpha * kStep * dip_closed);
  EXPECT_NEAR(s.pi.integral, load, 1e-3 * load);  // the integral carries the load
}

INSTANTIATE_TEST_SUITE_P(Table, DoublePole, testing::Values(Loop{20.0, 0.0007}, Loop{121.0, 0.0007}, Loop{50.0, 0.02}));

// The reference slew limit: the limited reference moves by max_accel_step per call towards the
// reference and then stays on it.
TEST(SpeedController, ReferenceSlewLimit) {
  SpeedControllerParams<float> p = design(20.0, 0.0007);
  p.max_accel_step = 0.125f;
  SpeedControllerState<float> s;
  for (int k = 1; k <= 8; ++k) {
    afo::ctl::speed_control(p, s, 1.0f, 0.0f, -1e3f, 1e3f);
    EXPECT_FLOAT_EQ(s.speed_ref_limited, 0.125f * static_cast<float>(k));
  }
  afo::ctl::speed_control(p, s, 1.0f, 0.0f, -1e3f, 1e3f);
  EXPECT_FLOAT_EQ(s.speed_ref_limited, 1.0f);
  afo::ctl::speed_control(p, s, 0.9f, 0.0f, -1e3f, 1e3f);
  EXPECT_FLOAT_EQ(s.speed_ref_limited, 0.9f);
}

// The torque limits of the call bound the output (asymmetric, as the voltage limits give them).
TEST(SpeedController, OutputWithinTheTorqueLimits) {
  const SpeedControllerParams<float> p = design(20.0, 0.0007);
  SpeedControllerState<float> s;
  for (int k = 0; k < 1000; ++k) {
    const float up = afo::ctl::speed_control(p, s, 10.0f, 0.0f, -0.2f, 0.3f);
    ASSERT_LE(up, 0.3f);
  }
  EXPECT_FLOAT_EQ(afo::ctl::speed_control(p, s, 10.0f, 0.0f, -0.2f, 0.3f), 0.3f);
  EXPECT_FLOAT_EQ(afo::ctl::speed_control(p, s, -100.0f, 0.0f, -0.2f, 0.3f), -0.2f);
}

}  // namespace
