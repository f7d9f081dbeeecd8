// control/modulator.h: min-max SVPWM with dead-time compensation (docs/equations.md section 8.6):
// the linear limit V_dc/sqrt(3), duty span and clipping, the dead-time loss characteristic and
// its vector, and the applied-voltage estimate that the observer is fed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "control/modulator.h"

namespace {
using afo::ctl::ModulatorOutput;
using afo::ctl::ModulatorParams;
using afo::num::Complex;
const float kPi = 3.14159265f;
const float kSqrt3 = 1.7320508f;

ModulatorParams<float> params(bool compensate) {
  ModulatorParams<float> p;
  p.dead_time_fraction = 0.01f;  // t_d / T
  p.device_drop = 0.002f;        // v_0
  p.current_band = 0.01f;        // i_band
  p.max_modulation = 0.95f;
  p.compensate = compensate;
  return p;
}
const float kVdc = 1.2f;
// Loss amplitude of one leg far from a zero crossing: V_dc t_d/T + v_0.
const float kLegLoss = kVdc * 0.01f + 0.002f;

Complex<float> polar(float r, float th) { return Complex<float>(r * std::cos(th), r * std::sin(th)); }

TEST(Modulator, VoltageLimitIsTheLinearCircleTimesTheMargin) {
  EXPECT_NEAR(afo::ctl::voltage_limit(params(false), kVdc), kVdc / kSqrt3 * 0.95f, 1e-6f);
}

// Without compensation, inside the linear range: duties in [0, 1], no clipping, the duty span is
// (v_max - v_min)/V_dc of the phase references, the duties are centred on 1/2 (min-max
// injection) and the applied-voltage estimate is the reference itself.
TEST(Modulator, LinearRangeReproducesTheReference) {
  const ModulatorParams<float> p = params(false);
  for (float th = -kPi; th < kPi; th += 0.05f) {
    const Complex<float> v = polar(0.999f * kVdc / kSqrt3, th);
    const ModulatorOutput<float> o = afo::ctl::modulate(p, v, Complex<float>(), kVdc);
    ASSERT_FALSE(o.clipped) << th;
    float ph[3];
    afo::ctl::inverse_clarke(v, ph[0], ph[1], ph[2]);
    const float dmax = std::max(o.duty[0], std::max(o.duty[1], o.duty[2]));
    const float dmin = std::min(o.duty[0], std::min(o.duty[1], o.duty[2]));
    EXPECT_NEAR(dmax - dmin, (std::max(ph[0], std::max(ph[1], ph[2])) - std::min(ph[0], std::min(ph[1], ph[2]))) / kVdc, 1e-5f);
    EXPECT_NEAR(0.5f * (dmax + dmin), 0.5f, 1e-6f);
    EXPECT_GE(dmin, 0.0f);
    EXPECT_LE(dmax, 1.0f);
    EXPECT_NEAR(o.v_applied.re, v.re, 1e-5f) << th;
    EXPECT_NEAR(o.v_applied.im, v.im, 1e-5f) << th;
  }
}

// The linear limit is V_dc/sqrt(3): at 30 degrees (a line-line voltage at its peak) the duties
// reach 0 and 1 exactly there, and just beyond they clip; the clipped estimate is shorter than
// the reference and the duties stay in [0, 1].
TEST(Modulator, LinearLimitAndClipping) {
  const ModulatorParams<float> p = params(false);
  const float th = kPi / 6.0f;
  const ModulatorOutput<float> at = afo::ctl::modulate(p, polar(kVdc / kSqrt3, th), Complex<float>(), kVdc);
  EXPECT_NEAR(std::max(at.duty[0], std::max(at.duty[1], at.duty[2])), 1.0f, 2e-6f);
  EXPECT_NEAR(std::min(at.duty[0], std::min(at.duty[1], at.duty[2])), 0.0f, 2e-6f);
  const Complex<float> v = polar(1.2f * kVdc / kSqrt3, th);
  const ModulatorOutput<float> o = afo::ctl::modulate(p, v, Complex<float>(), kVdc);
  EXPECT_TRUE(o.clipped);
  for (float d : o.duty) {
    EXPECT_GE(d, 0.0f);
    EXPECT_LE(d, 1.0f);
  }
  EXPECT_LT(afo::num::norm2(o.v_applied), afo::num::norm2(v));
  EXPECT_NEAR(std::sqrt(afo::num::norm2(o.v_applied)), kVdc / kSqrt3, 1e-5f);
}

// The smooth dead-time characteristic (V_dc t_d/T + v_0) clamp(i/i_band, -1, 1).
struct LossCase {
  float current, expected_fraction;
};
class DeadTimeLoss : public testing::TestWithParam<LossCase> {};
TEST_P(DeadTimeLoss, Characteristic) {
  EXPECT_NEAR(afo::ctl::dead_time_loss(params(true), kVdc, GetParam().current), kLegLoss * GetParam().expected_fraction,
              1e-7f);
}
INSTANTIATE_TEST_SUITE_P(Table, DeadTimeLoss,
                         testing::Values(LossCase{0.0f, 0.0f}, LossCase{0.005f, 0.5f}, LossCase{-0.0025f, -0.25f},
                                         LossCase{0.01f, 1.0f}, LossCase{0.5f, 1.0f}, LossCase{-3.0f, -1.0f}));

// The loss vector far from the zero crossings: with the current on phase a the legs lose
// (L, -L, -L), the vector (4/3) L on alpha; at 30 degrees phase b carries no current, (L, 0, -L)
// gives 2L/sqrt(3) at 30 degrees. The loss opposes the current.
// f(i) = clamp(i / i_band, -1, 1), and NaN for a NaN: the float build's division-only form gives
// exactly these values (bit for bit) for every finite current: across and around the band, at its
// edges, +-0, the smallest and the largest magnitudes. (+-inf gives NaN, documented there.)
TEST(DeadTimeShape, IsTheClampedQuotientBitForBit) {
  const ModulatorParams<float> p = params(true);
  const float big = std::numeric_limits<float>::max();
  std::vector<float> currents = {0.0f, -0.0f, p.current_band, -p.current_band, std::nextafter(p.current_band, 1.0f),
                                 std::nextafter(p.current_band, 0.0f), -std::nextafter(p.current_band, 1.0f),
                                 big, -big, std::numeric_limits<float>::denorm_min(), 1e30f, -1e30f};
  for (int k = -3000; k <= 3000; ++k) currents.push_back(static_cast<float>(k) * 1.3e-5f);
  for (float i : currents) {
    const float expected = i > p.current_band ? 1.0f : (i < -p.current_band ? -1.0f : i / p.current_band);
    const float got = afo::ctl::dead_time_shape(p, i);
    EXPECT_EQ(std::memcmp(&got, &expected, sizeof(float)), 0) << i << ": " << got << " against " << expected;
  }
  EXPECT_TRUE(std::isnan(afo::ctl::dead_time_shape(p, std::nanf(""))));
}

TEST(DeadTimeLossVector, SixStepValues) {
  const ModulatorParams<float> p = params(true);
  const Complex<float> on_a = afo::ctl::dead_time_loss_vector(p, kVdc, Complex<float>(1.0f, 0.0f));
  EXPECT_NEAR(on_a.re, 4.0f / 3.0f * kLegLoss, 1e-7f);
  EXPECT_NEAR(on_a.im, 0.0f, 1e-7f);
  const Complex<float> at30 = afo::ctl::dead_time_loss_vector(p, kVdc, polar(1.0f, kPi / 6.0f));
  EXPECT_NEAR(std::sqrt(afo::num::norm2(at30)), 2.0f / kSqrt3 * kLegLoss, 2e-6f);
  EXPECT_NEAR(std::atan2(at30.im, at30.re), kPi / 6.0f, 1e-3f);
  const Complex<float> opp = afo::ctl::dead_time_loss_vector(p, kVdc, polar(1.0f, kPi));
  EXPECT_NEAR(opp.re, -4.0f / 3.0f * kLegLoss, 1e-7f);
}

// With compensation on, the modulator adds each leg's loss for the expected current to its
// reference: the duties move by loss_k / V_dc (less the common shift), the reported loss is the
// loss vector, and the estimate of the applied voltage (hardware loss subtracted) is again the
// reference.
TEST(Modulator, CompensationAddsTheLossAndTheEstimateRemovesIt) {
  const ModulatorParams<float> on = params(true), off = params(false);
  for (float th = -3.0f; th < 3.0f; th += 0.37f) {
    const Complex<float> v = polar(0.5f, th), i = polar(0.3f, th - 0.2f);
    const ModulatorOutput<float> a = afo::ctl::modulate(on, v, i, kVdc);
    const ModulatorOutput<float> b = afo::ctl::modulate(off, v, i, kVdc);
    ASSERT_FALSE(a.clipped);
    float loss[3];
    afo::ctl::dead_time_losses(on, kVdc, i, loss);
    const float shift_a = a.duty[0] - b.duty[0] - loss[0] / kVdc;
    for (int k = 1; k < 3; ++k) EXPECT_NEAR(a.duty[k] - b.duty[k] - loss[k] / kVdc, shift_a, 1e-6f);
    const Complex<float> lv = afo::ctl::dead_time_loss_vector(on, kVdc, i);
    EXPECT_NEAR(a.loss.re, lv.re, 1e-7f);
    EXPECT_NEAR(a.loss.im, lv.im, 1e-7f);
    EXPECT_NEAR(a.v_applied.re, v.re, 2e-6f);
    EXPECT_NEAR(a.v_applied.im, v.im, 2e-6f);
    EXPECT_NEAR(b.loss.re, 0.0f, 0.0f);
  }
}

}  // namespace
