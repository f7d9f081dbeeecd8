#ifndef AFODRIVE_CONTROL_MODULATOR_H
#define AFODRIVE_CONTROL_MODULATOR_H
// Space-vector modulation (min-max zero-sequence injection) with dead-time and device-drop
// compensation, and the modulator's best knowledge of the voltage it will apply, which is what
// the estimator must be fed (the reference differs from it whenever the duties clip).
//
// Dead time t_d and the device drop v_0 make each leg lose, on average over a period,
//   dv = -(V_dc t_d / T + v_0) f(i)            f(i) = sign(i) for a current far from zero.
// Near a zero crossing the current ripple makes the loss shrink smoothly to zero, so a bare
// sign() over-compensates at every crossing (a voltage pulse the estimator would take for a
// speed or resistance error). The compensation therefore uses the smooth characteristic
//   f(i) = clamp(i / i_band, -1, 1)
// with i_band of the order of the peak current ripple, and the same f() is used in the
// applied-voltage estimate v_applied, so compensation and estimate stay consistent. The firmware
// gives the estimator a better one: v_applied + loss - dead_time_loss_vector(i_hat) with the
// observer's own current (firmware/drive.h, control_step): the compensation has to take the sign
// from the current reference, which near a zero crossing misses the actual current by the
// current loop's tracking error.
#include "control/transforms.h"
#include "numeric/complex.h"

namespace afo {
namespace ctl {

template <typename T>
struct ModulatorParams {
  T dead_time_fraction;  // t_d / T
  T device_drop;         // v_0 [pu]
  T current_band;        // i_band [pu]
  T max_modulation;      // usable fraction of the linear limit V_dc/sqrt(3) (e.g. 0.95)
  bool compensate;       // dead-time compensation on/off
};

template <typename T>
struct ModulatorOutput {
  T duty[3];                  // [0, 1], upper-switch on-fraction, centred PWM
  num::Complex<T> v_applied;  // expected average voltage over the period [pu, alpha-beta]
  num::Complex<T> loss;       // the dead-time/device-drop loss included in v_applied [pu, alpha-beta]
  bool clipped;               // a duty hit 0 or 1
};

// f(i) = clamp(i / i_band, -1, 1); outside the band the quotient would only be clamped, so it
// is formed only inside (the same result: the division is monotonic and i_band / i_band = 1),
// which saves the Q-format divide on nearly every sample.
template <typename T>
inline T dead_time_shape(const ModulatorParams<T>& p, T current) {
  if (current > p.current_band) return T(1.0f);
  if (current < -p.current_band) return T(-1.0f);
  return num::div(current, p.current_band);
}
// In float the same values as i / max(|i|, i_band) for every finite i: outside the band i / |i| is
// exactly +-1 (a NaN stays NaN; an infinite current, which the drive never forms, gives NaN instead
// of +-1). On the FPv4 a division is one instruction and each compare three (VCMP, VMRS, a
// branch): one compare instead of two, for the six shapes of every ISR.
template <>
inline float dead_time_shape<float>(const ModulatorParams<float>& p, float current) {
  return current / num::max_of(num::abs(current), p.current_band);
}

// The loss amplitude V_dc t_d / T + v_0 [pu], common to the three legs.
template <typename T>
inline T dead_time_amplitude(const ModulatorParams<T>& p, T vdc) {
  return vdc * p.dead_time_fraction + p.device_drop;
}

template <typename T>
inline T dead_time_loss(const ModulatorParams<T>& p, T vdc, T current) {
  return dead_time_amplitude(p, vdc) * dead_time_shape(p, current);
}

// The per-phase losses for the phase currents of the current vector i.
template <typename T>
inline void dead_time_losses(const ModulatorParams<T>& p, T vdc, const num::Complex<T>& i, T loss[3]) {
  T i_a, i_b, i_c;
  inverse_clarke(i, i_a, i_b, i_c);
  const T amplitude = dead_time_amplitude(p, vdc);
  loss[0] = amplitude * dead_time_shape(p, i_a);
  loss[1] = amplitude * dead_time_shape(p, i_b);
  loss[2] = amplitude * dead_time_shape(p, i_c);
}

// The loss vector (alpha-beta) for the phase currents of the current vector i: what the
// hardware subtracts from the commanded average voltage.
template <typename T>
inline num::Complex<T> dead_time_loss_vector(const ModulatorParams<T>& p, T vdc, const num::Complex<T>& i) {
  T loss[3];
  dead_time_losses(p, vdc, i, loss);
  return clarke(loss[0], loss[1], loss[2]);
}

// Radius of the voltage circle the modulator can produce without clipping [pu].
template <typename T>
inline T voltage_limit(const ModulatorParams<T>& p, T vdc) {
  return vdc * T(0.577350269f) * p.max_modulation;
}

// v_ref: voltage wanted over the coming period; i_expected: phase-current vector expected over
// it (used only for the sign and size of the dead-time loss).
template <typename T>
inline ModulatorOutput<T> modulate(const ModulatorParams<T>& p, const num::Complex<T>& v_ref,
                                   const num::Complex<T>& i_expected, T vdc) {
  T v_a, v_b, v_c;
  inverse_clarke(v_ref, v_a, v_b, v_c);
  T loss[3] = {T(0.0f), T(0.0f), T(0.0f)};
  if (p.compensate) {
    dead_time_losses(p, vdc, i_expected, loss);
    v_a = v_a + loss[0];
    v_b = v_b + loss[1];
    v_c = v_c + loss[2];
  }
  const T v_max = num::max_of(v_a, num::max_of(v_b, v_c));
  const T v_min = num::min_of(v_a, num::min_of(v_b, v_c));
  const T offset = T(0.5f) * (v_max + v_min);
  const T inv_vdc = num::div(T(1.0f), num::max_of(vdc, T(0.05f)));
  ModulatorOutput<T> out;
  const T d_a = T(0.5f) + (v_a - offset) * inv_vdc;
  const T d_b = T(0.5f) + (v_b - offset) * inv_vdc;
  const T d_c = T(0.5f) + (v_c - offset) * inv_vdc;
  out.loss = clarke(loss[0], loss[1], loss[2]);
  // The largest duty is 1/2 + spread / 2 and the smallest 1/2 - spread / 2: all three lie in
  // [0, 1] when the leg voltages span at most V_dc (to rounding), the linear range, where nothing
  // is clamped and the legs give exactly what was asked: v_ref plus the compensation, minus the
  // loss the hardware causes, i.e. v_ref (the zero sequence cancels in the Clarke transform).
  // One test instead of three clamps; a NaN takes the clamping branch.
  const T spread = (v_max - v_min) * inv_vdc;
  if (spread <= T(1.0f)) {
    out.duty[0] = d_a;
    out.duty[1] = d_b;
    out.duty[2] = d_c;
    out.clipped = false;
    out.v_applied = v_ref;
    return out;
  }
  out.duty[0] = num::clamp(d_a, T(0.0f), T(1.0f));
  out.duty[1] = num::clamp(d_b, T(0.0f), T(1.0f));
  out.duty[2] = num::clamp(d_c, T(0.0f), T(1.0f));
  out.clipped = !(out.duty[0] == d_a && out.duty[1] == d_b && out.duty[2] == d_c);
  // Average leg voltages relative to the DC midpoint, minus the loss the hardware will cause
  // (the Clarke transform is linear: the loss vector is subtracted once).
  out.v_applied = clarke((out.duty[0] - T(0.5f)) * vdc, (out.duty[1] - T(0.5f)) * vdc, (out.duty[2] - T(0.5f)) * vdc) - out.loss;
  return out;
}

}  // namespace ctl
}  // namespace afo

#endif
