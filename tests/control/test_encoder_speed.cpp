// control/encoder_speed.h: the encoder tracking loop theta_hat += w_hat + kp e, w_hat += ki e with
// kp = 2 alpha h, ki = (alpha h)^2 (docs/equations.md section 8.7). Its error obeys
//   e_{k+2} = (2 - kp) e_{k+1} - (1 - kp + ki) e_k,
// whose characteristic polynomial is (z - (1 - alpha h))^2: a double pole, critically damped.
#include <gtest/gtest.h>

#include <cmath>
#include <stdint.h>
#include <vector>

#include "control/encoder_speed.h"

namespace {
using afo::ctl::EncoderSpeedParams;
using afo::ctl::EncoderSpeedState;

const double kStep = 1e-4;
const int kCpr = 4096;
const double kTwoPi = 6.283185307179586;

EncoderSpeedParams<float> params(double alpha) {
  EncoderSpeedParams<float> p;
  p.rad_per_count = static_cast<float>(kTwoPi / kCpr);
  p.kp = static_cast<float>(2.0 * alpha * kStep);
  p.ki = static_cast<float>(alpha * kStep * alpha * kStep);
  p.step_to_speed = static_cast<float>(2.0 / (314.159265 * kStep));  // p_p = 2, omega_b = 314.16
  p.pole_pairs = 2;
  return p;
}

// A constant count rate from rest: the speed error decays on the double pole and the estimate
// settles on the count rate (a ramp is tracked without steady-state error).
TEST(EncoderSpeed, DoublePoleAndExactSteadyState) {
  const double alpha = 300.0;
  const EncoderSpeedParams<float> p = params(alpha);
  EncoderSpeedState<float> s;
  const int counts_per_step = 3;  // 3 counts per 100 us: 46 rad/s mechanical
  const double w_true = counts_per_step * kTwoPi / kCpr;
  uint32_t count = 0;
  std::vector<double> d;  // speed error w_hat - w
  for (int k = 0; k < 1500; ++k) {
    count += counts_per_step;
    afo::ctl::encoder_speed_update(p, s, count);
    d.push_back(s.w_hat - w_true);
  }
  const double z = 1.0 - alpha * kStep;
  for (size_t k = 2; k < 60; ++k)
    EXPECT_NEAR(d[k], 2.0 * z * d[k - 1] - z * z * d[k - 2], 1e-7) << "step " << k;
  EXPECT_NEAR(d.back(), 0.0, 4e-6 * w_true);  // float rounding of the tracked angle
  EXPECT_NEAR(afo::ctl::encoder_speed_pu(p, s), w_true * p.step_to_speed, 1e-6);
}

// The 32-bit counter wraps: the delta is taken modulo 2^32, so crossing the wrap moves the angle
// by the true number of counts, in both directions.
TEST(EncoderSpeed, CounterWrap) {
  const EncoderSpeedParams<float> p = params(300.0);
  EncoderSpeedState<float> s;
  afo::ctl::encoder_speed_update(p, s, 0xFFFFFFF0u);
  EXPECT_FLOAT_EQ(s.theta, 0.0f);
  afo::ctl::encoder_speed_update(p, s, 0x00000010u);  // +32 counts
  EXPECT_NEAR(s.theta, 32.0 * kTwoPi / kCpr, 1e-6);
  afo::ctl::encoder_speed_update(p, s, 0xFFFFFFF8u);  // -24 counts
  EXPECT_NEAR(s.theta, 8.0 * kTwoPi / kCpr, 1e-6);
}

}  // namespace
