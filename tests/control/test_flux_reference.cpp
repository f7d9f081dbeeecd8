// control/flux_reference.h: rated flux up to omega_fw, lam_rated omega_fw/|omega_e| above it,
// and the voltage-feedback trim that lowers the flux when the current controller runs out of
// voltage and releases it again (docs/equations.md section 8.3).
#include <gtest/gtest.h>

#include "control/flux_reference.h"

namespace {
using afo::ctl::FluxReferenceParams;
using afo::ctl::FluxReferenceState;

FluxReferenceParams<float> params() {
  FluxReferenceParams<float> p;
  p.rated_flux = 0.6f;
  p.min_flux = 0.12f;
  p.omega_fw = 0.9f;
  p.trim_gain_step = 0.002f;
  p.voltage_margin = 0.98f;
  return p;
}

struct FwCase {
  float omega_e, expected;
};
class FieldWeakening : public testing::TestWithParam<FwCase> {};
// With voltage to spare (|v| well inside the circle) the trim stays 0 and the reference is the
// 1/omega law, symmetric in the sign of omega_e.
TEST_P(FieldWeakening, InverseSpeedLawAboveOmegaFw) {
  FluxReferenceState<float> s;
  const float lam = afo::ctl::flux_reference(params(), s, GetParam().omega_e, 0.1f, 1.0f, 0.0f);
  EXPECT_NEAR(lam, GetParam().expected, 1e-6f);
  EXPECT_FLOAT_EQ(s.trim, 0.0f);
}
INSTANTIATE_TEST_SUITE_P(Table, FieldWeakening,
                         testing::Values(FwCase{0.0f, 0.6f}, FwCase{0.9f, 0.6f}, FwCase{-0.5f, 0.6f},
                                         FwCase{1.8f, 0.3f}, FwCase{-2.7f, 0.2f}, FwCase{9.0f, 0.12f}));

// Out of voltage: the trim integrates trim_gain_step (margin v_max - |v|) per call, never below
// the floor; with voltage available again it returns to 0.
TEST(FluxReference, TrimIntegratesTheVoltageShortfallAndReleases) {
  const FluxReferenceParams<float> p = params();
  FluxReferenceState<float> s;
  const float v_mag = 1.08f, v_max = 1.0f;  // 0.1 out of voltage
  for (int k = 1; k <= 50; ++k) {
    const float lam = afo::ctl::flux_reference(p, s, 0.5f, v_mag, v_max, 0.0f);
    ASSERT_NEAR(s.trim, -0.0002f * static_cast<float>(k), 1e-6f);
    ASSERT_NEAR(lam, 0.6f + s.trim, 1e-6f);
  }
  for (int k = 0; k < 100000; ++k) afo::ctl::flux_reference(p, s, 0.5f, v_mag, v_max, 0.0f);
  EXPECT_NEAR(afo::ctl::flux_reference(p, s, 0.5f, v_mag, v_max, 0.0f), 0.12f, 1e-6f);  // min_flux
  // The floor from the voltage limits (voltage_limit.h) stops the trim higher up.
  FluxReferenceState<float> f;
  for (int k = 0; k < 100000; ++k) afo::ctl::flux_reference(p, f, 0.5f, v_mag, v_max, 0.4f);
  EXPECT_NEAR(afo::ctl::flux_reference(p, f, 0.5f, v_mag, v_max, 0.4f), 0.4f, 1e-6f);
  EXPECT_NEAR(f.trim, -0.2f, 1e-6f);
  // Release: |v| = 0.5 leaves 0.48 of margin.
  for (int k = 0; k < 100000; ++k) afo::ctl::flux_reference(p, f, 0.5f, 0.5f, v_max, 0.4f);
  EXPECT_FLOAT_EQ(f.trim, 0.0f);
  EXPECT_FLOAT_EQ(afo::ctl::flux_reference(p, f, 0.5f, 0.5f, v_max, 0.4f), 0.6f);
}

}  // namespace
