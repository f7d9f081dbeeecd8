// The speed loop's low-speed bandwidth schedule (control/speed_controller.h): the gains at and
// between the two speeds, what make_drive_params derives from the configuration, and that
// crossing the blend moves no output (the integral is held in torque units).
#include <gtest/gtest.h>

#include <cmath>

#include "../common/source_path.h"
#include "control/speed_controller.h"
#include "firmware/drive_params.h"
#include "hal_host/scenario.h"

namespace {
using afo::ctl::PiGains;
using afo::ctl::SpeedControllerParams;

SpeedControllerParams<float> params() {
  SpeedControllerParams<float> p;
  p.pi.kp = 1.0f;
  p.pi.ki_step = 0.01f;
  p.pi_low_speed.kp = 6.0f;
  p.pi_low_speed.ki_step = 0.36f;
  p.scheduled = true;
  p.low_speed_limit = 0.1f;
  p.low_speed_blend = 0.2f;
  p.max_accel_step = 0.0f;
  return p;
}

TEST(SpeedSchedule, GainsAtAndBetweenTheTwoSpeeds) {
  const SpeedControllerParams<float> p = params();
  for (float x : {0.0f, 0.05f, 0.1f}) {
    EXPECT_FLOAT_EQ(afo::ctl::speed_gains(p, x).kp, 6.0f) << x;
    EXPECT_FLOAT_EQ(afo::ctl::speed_gains(p, x).ki_step, 0.36f) << x;
  }
  EXPECT_FLOAT_EQ(afo::ctl::speed_gains(p, 0.2f).kp, 3.5f);  // half way through the blend
  EXPECT_FLOAT_EQ(afo::ctl::speed_gains(p, 0.2f).ki_step, 0.185f);
  for (float x : {0.3f, 0.5f, 10.0f}) {
    EXPECT_FLOAT_EQ(afo::ctl::speed_gains(p, x).kp, 1.0f) << x;
    EXPECT_FLOAT_EQ(afo::ctl::speed_gains(p, x).ki_step, 0.01f) << x;
  }
  SpeedControllerParams<float> off = p;
  off.scheduled = false;
  EXPECT_FLOAT_EQ(afo::ctl::speed_gains(off, 0.0f).kp, 1.0f);
}

TEST(SpeedSchedule, TheScheduleUsesTheLargerOfReferenceAndFeedback) {
  const SpeedControllerParams<float> p = params();
  afo::ctl::SpeedControllerState<float> s;
  // Reference at high speed, feedback at zero: the high-speed gains act (kp = 1 on error 1).
  EXPECT_FLOAT_EQ(afo::ctl::speed_control(p, s, 1.0f, 0.0f, -100.0f, 100.0f), 1.0f);
  afo::ctl::SpeedControllerState<float> s2;
  // Both at low speed: kp = 6 on error 0.05.
  EXPECT_NEAR(afo::ctl::speed_control(p, s2, 0.05f, 0.0f, -100.0f, 100.0f), 0.3f, 1e-6f);
}

TEST(SpeedSchedule, CrossingTheBlendMovesNoOutput) {
  // A slow speed ramp through the whole blend with zero error: the output is the integral, and
  // changing gains must not step it.
  const SpeedControllerParams<float> p = params();
  afo::ctl::SpeedControllerState<float> s;
  s.pi.integral = 0.7f;
  float last = 0.7f;
  for (int k = 0; k <= 1000; ++k) {
    const float w = 0.5f * static_cast<float>(k) / 1000.0f;
    const float out = afo::ctl::speed_control(p, s, w, w, -100.0f, 100.0f);
    EXPECT_FLOAT_EQ(out, last) << "at speed " << w;
    last = out;
  }
}

TEST(SpeedSchedule, DriveParamsScaleTheGainsWithTheBandwidth) {
  const afo::host::Scenario sc = afo::host::load_scenario(afo::test::source_path("scenarios/paper_fig11_zero_speed_rs_mismatch.toml"));
  const afo::fw::DriveConfig& c = sc.drive;
  ASSERT_GT(c.control.speed_bandwidth_low_speed, 0.0f);
  const afo::fw::DriveParams<float> p = afo::fw::make_drive_params<float>(c);
  ASSERT_TRUE(p.speed.scheduled);
  const float r = c.control.speed_bandwidth_low_speed / c.control.speed_bandwidth;  // about 6 on the paper motor
  EXPECT_NEAR(p.speed.pi_low_speed.kp / p.speed.pi.kp, r, 1e-4f * r);            // kp = 2 a J
  EXPECT_NEAR(p.speed.pi_low_speed.ki_step / p.speed.pi.ki_step, r * r, 1e-4f * r * r);  // ki = a^2 J
  // The product's rule (docs/equations.md 8.8): the speed adaptation's crossover Kp n over 7.2,
  // 870.076 / 7.2 = 120.84 rad/s for every motor.
  EXPECT_NEAR(c.control.speed_bandwidth_low_speed, 870.075867 / 7.2, 1e-3);
  EXPECT_NEAR(c.estimator.speed_kp * (c.motor.lm / (c.motor.lr * (c.motor.ls - c.motor.lm * c.motor.lm / c.motor.lr))),
              870.075867, 1e-2);
  // Limits in per unit of the mechanical base speed.
  EXPECT_NEAR(p.speed.low_speed_limit * p.base.mech_speed, c.control.low_speed_limit, 1e-4);
  EXPECT_NEAR(p.speed.low_speed_blend * p.base.mech_speed, c.control.low_speed_blend, 1e-4);
}
}  // namespace
