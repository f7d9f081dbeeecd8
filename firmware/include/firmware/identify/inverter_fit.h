#ifndef AFODRIVE_FIRMWARE_IDENTIFY_INVERTER_FIT_H
#define AFODRIVE_FIRMWARE_IDENTIFY_INVERTER_FIT_H
// Stator resistance and the inverter's voltage error from the DC test's level means
// (docs/equations.md 13.1). SI, float; run once, after the last level.
#include <math.h>

#include "firmware/identify/identify_state.h"

namespace afo {
namespace fw {
namespace identify {

// Geometry of the inverter error in the commanded voltage along each test axis, for a per-leg
// error u(i) = A sign(i) (all phase currents beyond the ripple):
//   phase-a axis: v = (2/3) (u(I) - u(-I/2)/2 - u(-I/2)/2) = (4/3) A
//   beta axis:    v = (1/sqrt(3)) (u(sqrt(3)/2 I) - u(-sqrt(3)/2 I)) = (2/sqrt(3)) A
const float kAxisErrorGain[kDcAxes] = {1.33333333f, 1.15470054f};
// The phase current of the beta-axis test: i_b = -i_c = (sqrt(3)/2) I.
const float kBetaPhaseCurrent = 0.866025404f;

// The settled value of a level from its n window means v[0..n-1] (oldest first): the last 3m
// windows (m = n / 3) in three groups with means g1, g2, g3; for v = V + c exp(-t / T_r) the
// group means are geometric, and Aitken's extrapolation V = g3 + d2 q / (1 - q), d1 = g2 - g1,
// d2 = g3 - g2, q = d2 / d1, is exact. Used only when the steps shrink monotonically
// (0 < q < 0.95, a transient above the noise); otherwise the last group's mean.
inline float settled_value(const float* v, int16_t n) {
  const int16_t m = static_cast<int16_t>(n / 3);
  if (m < 1) return n > 0 ? v[n - 1] : 0.0f;
  float g[3] = {0.0f, 0.0f, 0.0f};
  for (int16_t j = 0; j < 3; ++j) {
    for (int16_t k = 0; k < m; ++k) g[j] += v[n - 3 * m + j * m + k];
    g[j] /= static_cast<float>(m);
  }
  const float d1 = g[1] - g[0], d2 = g[2] - g[1];
  if (!(d1 * d2 > 0.0f) || !(fabsf(d2) < 0.95f * fabsf(d1))) return g[2];
  const float q = d2 / d1;
  return g[2] + d2 * q / (1.0f - q);
}

// A level's window mean `value` [any unit] has been measured: stores it in id.window_v and
// returns true when the level has ended, with its value in `level_value`: settled (Aitken's
// extrapolation and the last window agree within kSettleTolerance) after at least min_windows,
// or at max_windows, which marks the run not settled (docs/equations.md 13.1). Shared by the DC
// test and the no-load test (13.3).
inline bool level_window_done(IdentifyState& id, float value, int16_t min_windows, int16_t max_windows,
                              float& level_value) {
  id.window_v[id.windows] = value;
  ++id.windows;
  if (id.windows < min_windows) return false;
  level_value = settled_value(id.window_v, id.windows);
  const bool settled = fabsf(level_value - value) < kSettleTolerance * fabsf(level_value);
  if (!settled && id.windows < max_windows) return false;
  if (!settled) id.not_settled = true;
  return true;
}

// Least squares over the upper levels of both axes of V = Rs I + g_axis A (unknowns Rs, A);
// then the characteristic u(i) at every beta-axis level, u = (V - Rs I) / g_beta at
// i = (sqrt(3)/2) I. Returns false if the fit is singular or Rs is not positive.
inline bool fit_resistance_and_inverter(IdentifyResult& r) {
  float s_ii = 0.0f, s_ig = 0.0f, s_gg = 0.0f, s_iv = 0.0f, s_gv = 0.0f;
  for (int16_t j = 0; j < kDcPoints; ++j) {
    if (!dc_fit_level(dc_point_level(j))) continue;
    const float g = kAxisErrorGain[dc_point_axis(j)];
    const float i = r.point_current[j], v = r.point_voltage[j];
    s_ii += i * i;
    s_ig += i * g;
    s_gg += g * g;
    s_iv += i * v;
    s_gv += g * v;
  }
  const float det = s_ii * s_gg - s_ig * s_ig;
  if (!(det > 1e-12f * s_ii * s_gg)) return false;
  r.rs = (s_iv * s_gg - s_gv * s_ig) / det;
  r.inverter_amplitude = (s_ii * s_gv - s_ig * s_iv) / det;
  for (int16_t j = 0; j < kDcPoints; ++j) {
    if (dc_point_axis(j) != 1) continue;
    const int16_t k = dc_point_level(j);
    const float i = r.point_current[j];
    r.char_current[k] = kBetaPhaseCurrent * i;
    r.char_voltage[k] = (r.point_voltage[j] - r.rs * i) / kAxisErrorGain[1];
  }
  return r.rs > 0.0f && r.inverter_amplitude == r.inverter_amplitude;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
