// control/rotor_flux_model.h: the IFOC current model T_r d lam/dt = Lm i_d - lam, discretised
// exactly for i_d held over the step, and the slip omega_s = (Lm/T_r) i_q / lam
// (docs/equations.md section 8.4).
#include <gtest/gtest.h>

#include <cmath>

#include "control/rotor_flux_model.h"

namespace {
using afo::ctl::RotorFluxModelParams;
using afo::ctl::RotorFluxModelState;

const double kStep = 1e-4;        // h [s]
const double kRotorTime = 0.041;  // T_r [s]

RotorFluxModelParams<float> params() {
  RotorFluxModelParams<float> p;
  p.decay = static_cast<float>(1.0 - std::exp(-kStep / kRotorTime));
  p.lm_pu = 0.7f;
  p.slip_gain = 0.05f;
  p.min_flux = 0.03f;
  return p;
}

// First-order step response: lam(t_k) = Lm i_d (1 - e^{-t_k/T_r}), exactly at the samples.
class FluxStep : public testing::TestWithParam<float> {};
TEST_P(FluxStep, FirstOrderResponse) {
  const RotorFluxModelParams<float> p = params();
  RotorFluxModelState<float> s;
  const float i_d = GetParam();
  const double target = static_cast<double>(p.lm_pu) * i_d;
  for (int k = 1; k <= 2000; ++k) {
    afo::ctl::rotor_flux_update(p, s, i_d);
    const double expected = target * (1.0 - std::exp(-k * kStep / kRotorTime));
    ASSERT_NEAR(s.lam_r, expected, 2e-6 * (1.0 + std::fabs(target))) << "step " << k;
  }
  // One time constant: 63.2 % of the final value.
  RotorFluxModelState<float> t;
  const int n = static_cast<int>(std::lround(kRotorTime / kStep));
  for (int k = 0; k < n; ++k) afo::ctl::rotor_flux_update(p, t, i_d);
  EXPECT_NEAR(t.lam_r / target, 1.0 - std::exp(-n * kStep / kRotorTime), 1e-5);
  EXPECT_NEAR(t.lam_r / target, 0.632, 0.002);
}
INSTANTIATE_TEST_SUITE_P(Table, FluxStep, testing::Values(1.0f, 0.4f, -0.8f));

// The flux decays to zero from any value with the same time constant.
TEST(RotorFluxModel, DecayWithoutCurrent) {
  const RotorFluxModelParams<float> p = params();
  RotorFluxModelState<float> s;
  s.lam_r = 0.9f;
  for (int k = 0; k < 410; ++k) afo::ctl::rotor_flux_update(p, s, 0.0f);
  EXPECT_NEAR(s.lam_r, 0.9 * std::exp(-410 * kStep / kRotorTime), 1e-5);
}

struct SlipCase {
  float i_q, lam, expected;
};
class Slip : public testing::TestWithParam<SlipCase> {};
TEST_P(Slip, SlipGainTimesTorqueCurrentOverFlux) {
  EXPECT_NEAR(afo::ctl::slip_frequency(params(), GetParam().i_q, GetParam().lam), GetParam().expected, 1e-6f);
}
// Below min_flux (0.03) the division uses the floor.
INSTANTIATE_TEST_SUITE_P(Table, Slip,
                         testing::Values(SlipCase{0.5f, 0.5f, 0.05f}, SlipCase{-0.2f, 0.8f, -0.0125f},
                                         SlipCase{0.3f, 0.01f, 0.5f}, SlipCase{0.3f, 0.0f, 0.5f},
                                         SlipCase{0.0f, 0.7f, 0.0f}));

}  // namespace
