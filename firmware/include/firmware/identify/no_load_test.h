#ifndef AFODRIVE_FIRMWARE_IDENTIFY_NO_LOAD_TEST_H
#define AFODRIVE_FIRMWARE_IDENTIFY_NO_LOAD_TEST_H
// The no-load test, one ISR period (docs/equations.md 13.3; only with rotation allowed): a
// current vector turning at a fraction of the rated frequency, held by the current loop in its
// own frame, pulls the unloaded rotor to nearly synchronous speed. The rotor is magnetised at the
// ramps' current (the top level's), the frequency ramps up, dwells, the levels are measured one after the other (each level's current
// predicted from the points before it so that its stator flux lands near its fraction of the
// nameplate's; the rated level last), the ramps' current settles again, and the frequency ramps
// down, which brakes the rotor back to standstill. The two ramps give the inertia (13.4). At each level the reactive power gives the stator flux along the current.
#include <math.h>

#include "firmware/identify/current_hold.h"
#include "firmware/identify/inverter_fit.h"
#include "firmware/identify/magnetising_fit.h"
#include "firmware/identify/ramp_inertia.h"
#include "numeric/convert.h"
#include "numeric/scalar.h"

namespace afo {
namespace fw {
namespace identify {

// The stator flux the standstill record predicts for a current: psi_s = (L_M + L_sgm) i, the
// incremental inductance at the AC test's bias (or the configuration's Lm without one).
inline float no_load_inductance_guess(const IdentifyResult& r, const IdentifyParams& ip) {
  const float ls = r.l_referred + r.l_sigma;
  return ls > 0.0f ? ls : ip.lm_guess;
}

// The current [A] of level `level` (> 0) for its target flux, from the points measured before
// it (increasing: only the last level, the rated one, comes back down): the first point's static
// inductance for the second level, the line through the two points for the third, then the
// quadratic through the three nearest (extrapolating while the levels go up: a saturating curve
// bends, and the line undershoots it); within [kNoLoadMinCurrent, 1] of the rated current.
inline float no_load_next_current(const IdentifyResult& r, const IdentifyParams& ip, float rated_a, int16_t level) {
  const float target = no_load_flux_fraction(level) * ip.stator_flux_rated;
  const int16_t n = r.no_load_levels;
  const float i_k = r.sat_current[n - 1], psi_k = r.sat_stator_flux[n - 1];
  float i = psi_k > 0.0f ? target * i_k / psi_k : 0.0f;
  bool increasing = true;
  for (int16_t j = 1; j < n; ++j)
    increasing = increasing && r.sat_current[j] > r.sat_current[j - 1] && r.sat_stator_flux[j] > r.sat_stator_flux[j - 1];
  if (n >= 2 && increasing) {
    int16_t m = 2;
    const int16_t j0 = n >= 3 ? curve_nearest(r, n, target, m) : 0;
    i = curve_current_at(r, j0, m, target);
  }
  const float i_min = kNoLoadMinCurrent * rated_a;
  return !(i > i_min) ? i_min : i > rated_a ? rated_a : i;
}

// The start, after the standstill steps (whose record predicts the first level's current).
template <typename T>
inline void no_load_start(const DriveParams<T>& p, IdentifyState& id) {
  const IdentifyParams& ip = p.identify;
  const PerUnitBase& b = p.base;
  float steps = 6.28318531f / (ip.no_load_omega * ip.step_time);
  if (!(steps >= 8.0f)) steps = 8.0f;
  if (steps > 1.0e5f) steps = 1.0e5f;
  const int32_t per_period = static_cast<int32_t>(steps + 0.5f);
  const float period_time = static_cast<float>(per_period) * ip.step_time;
  int32_t periods = static_cast<int32_t>(kDcWindowTime / period_time + 0.5f);
  if (periods < 1) periods = 1;
  id.nl_window_steps = periods * per_period;
  id.nl_omega_test = 6.28318531f / period_time / b.speed;
  id.nl_omega = 0.0f;
  id.nl_theta = 1.57079633f;  // the DC test's last axis (beta): its rotor flux makes no torque with the current
  id.nl_phase = kNoLoadMagnetise;
  const IdentifyResult& r = id.result;
  float settle = r.r_referred > 0.0f ? kNoLoadSettleTr * r.l_referred / r.r_referred : kNoLoadSettleMax;
  settle = !(settle > kNoLoadSettleMin) ? kNoLoadSettleMin : settle > kNoLoadSettleMax ? kNoLoadSettleMax : settle;
  id.nl_settle_steps = static_cast<int32_t>(settle / ip.step_time + 0.5f);
  id.nl_level = 0;
  id.nl_counter = 0;
  const float l_guess = no_load_inductance_guess(id.result, ip);
  const float rated_a = ip.rated_current * b.current;
  float top = 0.0f;  // the ramps run at the highest level's current (the most torque)
  for (int16_t k = 0; k < kNoLoadLevels; ++k) top = no_load_flux_fraction(k) > top ? no_load_flux_fraction(k) : top;
  float i_top = top * ip.stator_flux_rated / l_guess;
  if (!(i_top < rated_a)) i_top = rated_a;
  id.nl_ramp_current = i_top / b.current;
  float i_first = no_load_flux_fraction(0) * ip.stator_flux_rated / l_guess;
  if (!(i_first < rated_a)) i_first = rated_a;
  id.nl_current = i_first / b.current;
  id.windows = 0;
  for (int k = 0; k < 4; ++k) id.nl_sum[k] = 0.0f;
  id.result.no_load_omega = id.nl_omega_test * b.speed;
  id.result.no_load_levels = 0;
  id.result.leakage = equal_leakage(id.result);
}

// A level's window has ended: its stator flux along the current, from the mean reactive power
// Im(v i*) of the voltage as applied (the modulator's delay: e^{-j 1.5 omega T} sinc(omega T / 2),
// as in 13.2), psi_s = Im(v i*) / (omega |i|). Returns true when the level has settled (or reached
// kNoLoadMaxWindows) and is stored.
inline bool no_load_window(IdentifyState& id, const PerUnitBase& b, float step_time) {
  const float n = static_cast<float>(id.nl_counter);
  const float i_d = id.nl_sum[0] / n, i_q = id.nl_sum[1] / n;
  const float s_re = id.nl_sum[2] / n, s_im = id.nl_sum[3] / n;
  for (int k = 0; k < 4; ++k) id.nl_sum[k] = 0.0f;
  id.nl_counter = 0;
  const float omega = id.nl_omega_test * b.speed;  // [rad/s]
  const float x = 0.5f * omega * step_time;
  const float hold = sinf(x) / x;
  const float q = hold * (s_im * cosf(3.0f * x) - s_re * sinf(3.0f * x));  // Im(e^{-j3x} S) [pu]
  const float i_mag = sqrtf(i_d * i_d + i_q * i_q) * b.current;
  const float psi = i_mag > 0.0f ? q * b.voltage * b.current / (omega * i_mag) : 0.0f;
  id.window_i = i_mag;
  float psi_settled = 0.0f;
  if (!level_window_done(id, psi, kNoLoadMinWindows, kNoLoadMaxWindows, psi_settled)) return false;
  IdentifyResult& r = id.result;
  const int16_t k = r.no_load_levels;  // the points in the order measured (sorted at the end)
  r.sat_current[k] = id.window_i;
  r.sat_stator_flux[k] = psi_settled;
  r.sat_flux[k] = psi_settled - r.leakage * id.window_i;
  r.no_load_levels = static_cast<int16_t>(k + 1);
  id.windows = 0;
  return true;
}

// One period of the no-load test. Returns false if the protection tripped; sets `finished`
// after the ramp down.
template <typename T>
inline bool no_load_step(const DriveParams<T>& p, DriveState<T>& s, bool& finished) {
  IdentifyState& id = s.identify;
  const IdentifyParams& ip = p.identify;
  const PerUnitBase& b = p.base;
  finished = false;
  const float ramp = static_cast<float>(id.nl_counter) / static_cast<float>(ip.ramp_steps > 0 ? ip.ramp_steps : 1);
  float i_ref = id.nl_phase == kNoLoadLevel ? id.nl_current : id.nl_ramp_current;
  id.nl_omega = id.nl_phase == kNoLoadMagnetise  ? 0.0f
                : id.nl_phase == kNoLoadRampUp   ? id.nl_omega_test * ramp
                : id.nl_phase == kNoLoadRampDown ? id.nl_omega_test * (1.0f - ramp)
                                                 : id.nl_omega_test;
  // The dead-time compensation with the identified error amplitude (13.1), as one device drop:
  // the ramps' air-gap power is then not the difference of two large inverter-loss terms (13.4).
  ctl::ModulatorParams<T> mp = p.modulator;
  mp.compensate = true;
  mp.dead_time_fraction = T(0.0f);
  mp.device_drop = T(id.result.inverter_amplitude > 0.0f ? id.result.inverter_amplitude / b.voltage : 0.0f);
  const num::Complex<T> unit = num::unit_vector(T(id.nl_theta));
  if (!hold_current_in(p, s, unit, T(id.nl_omega), T(i_ref), mp)) return false;
  const float i_d = num::to_float(s.i_dq.re), i_q = num::to_float(s.i_dq.im);
  const float v_d = num::to_float(s.v_dq.re), v_q = num::to_float(s.v_dq.im);
  if (id.nl_phase == kNoLoadRampUp || id.nl_phase == kNoLoadRampDown)
    ramp_accumulate(id, static_cast<int16_t>(id.nl_phase == kNoLoadRampUp ? 0 : 1), id.nl_omega,
                    0.5f * id.nl_omega * b.speed * ip.step_time, id.result.rs / b.impedance, i_d, i_q, v_d, v_q);
  id.nl_theta = num::wrap_pi(id.nl_theta + id.nl_omega * b.speed * ip.step_time);
  ++id.nl_counter;
  if (id.nl_phase != kNoLoadLevel) {  // a timed phase
    const int32_t end = id.nl_phase == kNoLoadRampUp || id.nl_phase == kNoLoadRampDown ? ip.ramp_steps
                        : id.nl_phase == kNoLoadDwell                                 ? ip.dwell_steps
                                                                                      : id.nl_settle_steps;
    if (id.nl_counter < end) return true;
    id.nl_counter = 0;
    if (id.nl_phase == kNoLoadRampDown) {
      finished = true;
      fit_ramp_inertia(id, b, static_cast<float>(ip.ramp_steps) * ip.step_time, ip.pole_pairs);
    } else {
      id.nl_phase = static_cast<int16_t>(id.nl_phase + 1);
    }
    return true;
  }
  // A level: the window's sums of the current and of v i* (commanded voltage, measured current).
  id.nl_sum[0] += i_d;
  id.nl_sum[1] += i_q;
  id.nl_sum[2] += v_d * i_d + v_q * i_q;
  id.nl_sum[3] += v_q * i_d - v_d * i_q;
  if (id.nl_counter < id.nl_window_steps) return true;
  if (!no_load_window(id, b, ip.step_time)) return true;
  const float rated_a = ip.rated_current * b.current;
  const int16_t last = static_cast<int16_t>(kNoLoadLevels - 1);
  if (id.nl_level >= last) {
    id.nl_phase = kNoLoadSettle;
    id.nl_counter = 0;
    return true;
  }
  // At the rated current no level can go higher: the rated level is next, unless this point is
  // below the rated flux too (the rated level would repeat it: the run ends, and the fit reports
  // kStatusFluxNotReached).
  const IdentifyResult& r = id.result;
  const bool at_limit = !(r.sat_current[r.no_load_levels - 1] < 0.995f * rated_a);
  if (at_limit && r.sat_stator_flux[r.no_load_levels - 1] < no_load_flux_fraction(last) * ip.stator_flux_rated) {
    id.nl_phase = kNoLoadSettle;
    id.nl_counter = 0;
    return true;
  }
  const int16_t next = at_limit ? last : static_cast<int16_t>(id.nl_level + 1);
  id.nl_level = next;
  id.nl_current = no_load_next_current(id.result, ip, rated_a, next) / b.current;
  return true;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
