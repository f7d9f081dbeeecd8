#ifndef AFODRIVE_FIRMWARE_IDENTIFY_AC_TEST_H
#define AFODRIVE_FIRMWARE_IDENTIFY_AC_TEST_H
// The AC test, one ISR period (docs/equations.md 13.2): a sinusoidal current on a DC bias along
// the beta axis (a pulsating field on a fixed axis: no torque), at two frequencies in turn. The
// current loop holds the reference; the fundamental of the commanded voltage against that of
// the measured current, corrected for the modulator's delay, is the standstill impedance.
#include <math.h>

#include "firmware/identify/current_hold.h"
#include "numeric/convert.h"

namespace afo {
namespace fw {
namespace identify {

// The sine's period in ISR periods for `omega` [rad/s] (at least 8), and the schedule of one
// frequency: `settle` whole periods, then `measure` whole periods.
inline void ac_begin(IdentifyState& id, const IdentifyParams& ip, int16_t frequency, float omega, int32_t settle,
                     int32_t measure) {
  float steps = 6.28318531f / (omega * ip.step_time);
  if (!(steps >= 8.0f)) steps = 8.0f;
  if (steps > 1.0e6f) steps = 1.0e6f;  // a NaN went to 8 above; a tiny omega is bounded here
  const int32_t per_period = static_cast<int32_t>(steps + 0.5f);
  id.ac_frequency = frequency;
  id.ac_counter = 0;
  id.ac_settle = settle * per_period;
  id.ac_total = (settle + measure) * per_period;
  id.ac_dtheta = 6.28318531f / static_cast<float>(per_period);
  for (int k = 0; k < 4; ++k) id.ac_sum[k] = 0.0f;
}

// The start of the AC test, at the bias of the DC test's last point (which has settled).
inline void ac_start(IdentifyState& id, const IdentifyParams& ip) {
  id.ac_i0 = ip.rated_current * dc_level_fraction(dc_point_level(static_cast<int16_t>(kAcAfterPoint - 1)));
  ac_begin(id, ip, kAcHigh, ip.ac_high_omega, kAcHighSettlePeriods, kAcHighMeasurePeriods);
}

// The impedance [ohm] of one frequency from the sums: phasors X = (2/N) sum x_k e^{-j theta_k}
// of the current samples (t_k) and of the commanded voltages, which the inverter applies over
// [t_{k+1}, t_{k+2}]: a zero-order hold one period late, e^{-j 1.5 omega T} sinc(omega T / 2)
// (docs/equations.md 13.2).
inline void ac_store_impedance(IdentifyState& id, const PerUnitBase& b, float omega) {
  const float* q = id.ac_sum;
  const float i_re = q[0], i_im = -q[1];
  const float x = 0.5f * id.ac_dtheta;
  const float hold = sinf(x) / x;
  const float c = cosf(3.0f * x), sn = -sinf(3.0f * x);
  const float v_re = hold * (q[2] * c + q[3] * sn), v_im = hold * (-q[3] * c + q[2] * sn);
  const float den = i_re * i_re + i_im * i_im;
  IdentifyResult& r = id.result;
  r.ac_omega[id.ac_frequency] = omega;
  r.z_re[id.ac_frequency] = den > 0.0f ? (v_re * i_re + v_im * i_im) / den * b.impedance : 0.0f;
  r.z_im[id.ac_frequency] = den > 0.0f ? (v_im * i_re - v_re * i_im) / den * b.impedance : 0.0f;
}

// The low frequency from the high one's result: T_r ~ L_M / R_R with R_R ~ Re Z_high - Rs
// (Rs from the DC test's phase-a points so far) and L_M ~ the configuration's Lm; omega T_r =
// kAcLowOmegaTr, within [kAcLowMinFrequency, omega_high / 4].
inline float ac_low_omega(const IdentifyState& id, const IdentifyParams& ip) {
  const IdentifyResult& r = id.result;
  const float di = r.point_current[2] - r.point_current[0];
  const float rs = di > 0.0f ? (r.point_voltage[2] - r.point_voltage[0]) / di : 0.0f;
  const float r_rotor = r.z_re[kAcHigh] - rs;
  const float w_min = 6.28318531f * kAcLowMinFrequency, w_max = 0.25f * ip.ac_high_omega;
  const float w = r_rotor > 0.0f && ip.lm_guess > 0.0f ? kAcLowOmegaTr * r_rotor / ip.lm_guess : w_min;
  return !(w > w_min) ? w_min : w > w_max ? w_max : w;
}

// One period of the AC test. Returns false if the protection tripped; sets `finished` after the
// low frequency.
template <typename T>
inline bool ac_test_step(const DriveParams<T>& p, DriveState<T>& s, bool& finished) {
  IdentifyState& id = s.identify;
  const IdentifyParams& ip = p.identify;
  finished = false;
  const float theta = id.ac_dtheta * static_cast<float>(id.ac_counter);
  const float c = cosf(theta), sn = sinf(theta);
  const float i_ref = id.ac_i0 * (1.0f + kAcAmplitudeOfBias * sn);
  if (!hold_current(p, s, static_cast<int16_t>(kAcAxis), T(i_ref))) return false;
  if (id.ac_counter >= id.ac_settle) {
    const float v = num::to_float(s.v_dq.re);
    if (id.ac_counter == id.ac_settle) id.ac_v0 = v;
    const float di = num::to_float(s.i_dq.re) - id.ac_i0, dv = v - id.ac_v0;
    const float n = 0.5f * static_cast<float>(id.ac_total - id.ac_settle);
    id.ac_sum[0] += di * c / n;
    id.ac_sum[1] += di * sn / n;
    id.ac_sum[2] += dv * c / n;
    id.ac_sum[3] += dv * sn / n;
  }
  if (++id.ac_counter < id.ac_total) return true;
  const float omega = id.ac_dtheta / ip.step_time;
  ac_store_impedance(id, p.base, omega);
  if (id.ac_frequency == kAcHigh) {
    ac_begin(id, ip, kAcLow, ac_low_omega(id, ip), kAcLowSettlePeriods, kAcLowMeasurePeriods);
    return true;
  }
  id.ac_done = true;
  finished = true;
  return true;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
