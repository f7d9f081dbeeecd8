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

template <typename T>
inline T dead_time_loss(const ModulatorParams<T>& p, T vdc, T current) {
  const T f = num::clamp(num::div(current, p.current_band), T(-1.0f), T(1.0f));
  return (vdc * p.dead_time_fraction + p.device_drop) * f;
}

// The per-phase losses for the phase currents of the current vector i.
template <typename T>
inline void dead_time_losses(const ModulatorParams<T>& p, T vdc, const num::Complex<T>& i, T loss[3]) {
  T i3[3];
  inverse_clarke(i, i3[0], i3[1], i3[2]);
  for (int k = 0; k < 3; ++k) loss[k] = dead_time_loss(p, vdc, i3[k]);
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
  T v[3];
  inverse_clarke(v_ref, v[0], v[1], v[2]);
  T loss[3] = {T(0.0f), T(0.0f), T(0.0f)};
  if (p.compensate) dead_time_losses(p, vdc, i_expected, loss);
  for (int k = 0; k < 3; ++k) v[k] = v[k] + loss[k];
  const T v_max = num::max_of(v[0], num::max_of(v[1], v[2]));
  const T v_min = num::min_of(v[0], num::min_of(v[1], v[2]));
  const T offset = T(0.5f) * (v_max + v_min);
  const T inv_vdc = num::div(T(1.0f), num::max_of(vdc, T(0.05f)));
  ModulatorOutput<T> out;
  out.clipped = false;
  T leg[3];
  for (int k = 0; k < 3; ++k) {
    const T d = T(0.5f) + (v[k] - offset) * inv_vdc;
    out.duty[k] = num::clamp(d, T(0.0f), T(1.0f));
    if (!(out.duty[k] == d)) out.clipped = true;
    // Average leg voltage relative to the DC midpoint, minus the loss the hardware will cause.
    leg[k] = (out.duty[k] - T(0.5f)) * vdc - loss[k];
  }
  out.v_applied = clarke(leg[0], leg[1], leg[2]);
  out.loss = clarke(loss[0], loss[1], loss[2]);
  return out;
}

}  // namespace ctl
}  // namespace afo

#endif
