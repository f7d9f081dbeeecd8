// control/zero_frequency_guard.h (docs/equations.md 8.10): regenerating near the speed where the
// slip cancels the rotor frequency, the flux is lowered so that the steady stator frequency
// omega_r + omega_s0 / x stays k |omega_s0| on the slip's side; above the hand-over it is rated
// flux with the stator frequency on the rotor's side, with hysteresis; motoring, light load and
// k = 0 leave the flux alone.
#include <gtest/gtest.h>

#include <cmath>

#include "control/zero_frequency_guard.h"

namespace {
using afo::ctl::ZeroFrequencyParams;
using afo::ctl::ZeroFrequencyState;
using afo::ctl::zero_frequency_band;
using afo::ctl::zero_frequency_flux;

const float kMargin = 0.3f;
ZeroFrequencyParams<float> params(float k = kMargin) {
  ZeroFrequencyParams<float> p;
  p.slip_per_torque = 0.05f;  // omega_s0 = 0.05 T
  p.margin = k;
  p.hand_over = 1.0f + 1.5f * k;
  p.release = 1.0f + k;
  p.band_start = 1.0f - k;
  p.min_slip = 0.05f * 0.1f;  // 10 % of a 1 pu torque
  p.filter = 1.0f;            // unfiltered: each call sees its own inputs
  return p;
}

// The steady stator frequency with the guard's flux: omega_r + omega_s0 / x, x = flux^2.
float stator_frequency(float torque, float omega_r, float flux) { return omega_r + 0.05f * torque / (flux * flux); }

// At the rated-flux zero point and around it, the stator frequency sits at k of the slip, on the
// slip's side, for both signs of the torque.
TEST(ZeroFrequencyGuard, HoldsTheStatorFrequencyAtTheMarginOnTheSlipSide) {
  for (float torque : {-1.0f, 1.0f}) {
    const float slip = 0.05f * torque;
    for (float ratio : {0.75f, 1.0f, 1.2f, 1.4f}) {  // |omega_r| / |omega_s0|, below the hand-over
      ZeroFrequencyState<float> s;
      const float omega_r = -ratio * slip;  // regenerating: opposite to the slip
      const float flux = zero_frequency_flux(params(), s, torque, omega_r);
      EXPECT_LT(flux, 1.0f) << ratio;
      EXPECT_NEAR(stator_frequency(torque, omega_r, flux), kMargin * slip, 1e-6f) << torque << " " << ratio;
    }
  }
}

// Far from the zero point (below (1 - k) |omega_s0|), motoring, light load, k = 0: rated flux.
TEST(ZeroFrequencyGuard, LeavesTheFluxAloneAwayFromTheZeroPoint) {
  ZeroFrequencyState<float> s;
  EXPECT_EQ(zero_frequency_flux(params(), s, -1.0f, 0.5f * 0.05f), 1.0f);   // regenerating, |w| = 0.5 slip
  EXPECT_EQ(zero_frequency_flux(params(), s, -1.0f, -1.0f * 0.05f), 1.0f);  // motoring
  EXPECT_EQ(zero_frequency_flux(params(), s, -0.05f, 0.05f * 0.05f), 1.0f);  // 5 % torque
  EXPECT_EQ(zero_frequency_flux(params(0.0f), s, -1.0f, 0.05f), 1.0f);      // off
  EXPECT_EQ(zero_frequency_flux(params(), s, std::nanf(""), 0.05f), 1.0f);  // NaN torque
}

// Rising speed: the slip branch up to the hand-over, then rated flux with the stator frequency on
// the rotor's side (at least k of the slip); falling, rated flux until (1 + k) |omega_s0|.
TEST(ZeroFrequencyGuard, HandsOverToTheRotorSideWithHysteresis) {
  const ZeroFrequencyParams<float> p = params();
  ZeroFrequencyState<float> s;
  const float torque = -1.0f, slip = 0.05f * torque;
  float lowest = 1.0f;
  for (float ratio = 0.0f; ratio < 2.0f; ratio += 0.01f) {
    const float flux = zero_frequency_flux(p, s, torque, -ratio * slip);
    lowest = std::fmin(lowest, flux);
    const float w_e = stator_frequency(torque, -ratio * slip, flux);
    EXPECT_GE(std::fabs(w_e), kMargin * std::fabs(slip) - 1e-6f) << ratio;  // never inside the margin
    if (ratio > p.hand_over + 0.01f) {
      EXPECT_TRUE(s.rotor_side) << ratio;
    }
    if (ratio < p.hand_over - 0.01f) {
      EXPECT_FALSE(s.rotor_side) << ratio;
    }
  }
  EXPECT_NEAR(lowest, 1.0f / std::sqrt(1.0f + 2.5f * kMargin), 2e-3f);
  // Down again: rated flux down to the release point, then the slip branch.
  for (float ratio = 2.0f; ratio > 0.5f; ratio -= 0.01f) {
    const float flux = zero_frequency_flux(p, s, torque, -ratio * slip);
    if (ratio > p.release + 0.01f) {
      EXPECT_EQ(flux, 1.0f) << ratio;
    }
    if (ratio < p.release - 0.01f && ratio > 1.0f - kMargin + 0.01f) {
      EXPECT_LT(flux, 1.0f) << ratio;
    }
    EXPECT_GE(std::fabs(stator_frequency(torque, -ratio * slip, flux)), kMargin * std::fabs(slip) - 1e-6f) << ratio;
  }
}

// Inside the hysteresis (|omega_r| = 1.37 |omega_s0|) with +-20 % noise on the speed: the
// low-passed inputs keep the slip branch; unfiltered the noise crosses the hand-over and the
// guard switches to rated flux.
TEST(ZeroFrequencyGuard, LowPassKeepsTheBranchUnderNoise) {
  for (float filter : {0.01f, 1.0f}) {
    ZeroFrequencyParams<float> p = params();
    p.filter = filter;
    ZeroFrequencyState<float> s;
    const float torque = -1.0f, omega = 1.37f * 0.05f;
    // Approach on the slip branch: a slow ramp up to the point.
    for (int k = 0; k <= 2000; ++k) zero_frequency_flux(p, s, torque, omega * static_cast<float>(k) / 2000.0f);
    int flips = 0;
    float last = 0.0f;
    for (int k = 0; k < 2000; ++k) {
      const float flux = zero_frequency_flux(p, s, torque, omega * (k % 2 ? 1.2f : 0.8f));
      if (k > 0 && (flux == 1.0f) != (last == 1.0f)) ++flips;
      last = flux;
    }
    if (filter < 1.0f) {
      EXPECT_EQ(flips, 0);
      EXPECT_FALSE(s.rotor_side);
      EXPECT_NEAR(last, std::sqrt(1.0f / (1.37f + kMargin)), 0.02f);
    } else {
      EXPECT_GT(flips, 0);
    }
  }
}
// The band in which the Rs law freezes: regenerating above 10 % torque, (1 - k) .. (1 + 3k/2) of
// the slip, on the unfiltered inputs; outside it (standstill under load, the rotor's side past
// the hand-over, motoring, light load, k = 0, NaN) the Rs law runs.
TEST(ZeroFrequencyGuard, BandOfTheRsFreeze) {
  const ZeroFrequencyParams<float> p = params();
  for (float torque : {-1.0f, 1.0f}) {
    const float slip = 0.05f * torque;
    for (float ratio : {0.75f, 1.0f, 1.4f}) EXPECT_TRUE(zero_frequency_band(p, torque, -ratio * slip)) << ratio;
    for (float ratio : {0.0f, 0.65f, 1.5f, 3.0f}) EXPECT_FALSE(zero_frequency_band(p, torque, -ratio * slip)) << ratio;
    EXPECT_FALSE(zero_frequency_band(p, torque, slip));  // motoring
  }
  EXPECT_FALSE(zero_frequency_band(p, -0.05f, 0.05f * 0.05f));  // 5 % torque
  EXPECT_FALSE(zero_frequency_band(params(0.0f), -1.0f, 0.05f));
  EXPECT_FALSE(zero_frequency_band(p, std::nanf(""), 0.05f));
  EXPECT_FALSE(zero_frequency_band(p, -1.0f, std::nanf("")));
}

}  // namespace
