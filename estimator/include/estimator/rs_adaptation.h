#ifndef AFODRIVE_ESTIMATOR_RS_ADAPTATION_H
#define AFODRIVE_ESTIMATOR_RS_ADAPTATION_H
// Stator-resistance adaptation (docs/equations.md section 5), implemented as a PI on an estimate
// of the Rs error:  Rs_hat = K_PR dRs_est + K_IR int dRs_est dt.
//
// Practical rules (docs/equations.md section 11): at no load speed and Rs cannot be told apart, and at zero
// stator frequency nothing is observable, so the law integrates only while |i_q| and |omega_e|
// are above thresholds and freezes otherwise; it is several times slower than the speed
// adaptation; Rs_hat is clamped to a physical range; it is switched on and off at run time.
//
// The error signal (the decoupled law): the paper's Popov-derived eq. (35) uses eps_R = e . i_hat,
// whose derivation assumes the flux estimate is right (the paper's "lam_r = lam_hat_r" before
// eq. (25)); with a speed error the current error has a component along i_hat too, and in
// generating operation that component can have the sign that drives Rs_hat away from the truth.
// The product law separates the two: the linearised steady state of the error dynamics gives the
// current error as e = g_w dw + g_R dRs, with (sync frame, F the observer matrix, w_e the stator
// frequency, D = det(F - j w_e I)):
//     g_w = j lam_hat ((f22 - j w_e) n + f12) / D,     g_R = (f22 - j w_e) i_hat gamma_R / D
// (docs/equations.md section 5). Projecting e on the direction orthogonal to g_w removes the speed
// error:
//     dRs_est = cross(g_w, e) / cross(g_w, g_R),
// an estimate of Rs - Rs_hat that the PI drives to zero. The speed and Rs loops are then triangular
// (Rs does not see the speed error to first order), and the loop gain is the same at every
// operating point. Where g_R is nearly parallel to g_w (no load) the projection is ill-conditioned
// and the law freezes. Eq. (35) itself is kept as a research option of the host tools
// (estimator/research/).
#include "numeric/complex.h"

namespace afo {
namespace est {

template <typename T>
struct RsAdaptationParams {
  T min_sin_angle;   // freeze while |sin angle(g_w, g_R)| is below this
  T kp;              // K_PR [dimensionless: pu ohm per pu ohm of dRs_est]
  T ki_step;         // K_IR h
  T rs_min;          // clamp [pu]
  T rs_max;
  T min_torque_current;   // |i_q| threshold [pu]
  T min_stator_frequency; // |omega_e| threshold [pu]
  T max_stator_frequency; // ... and its upper bound [pu]: above it the Rs drop is too small a part of
                          // the voltage for the law to tell it from an inductance error
  T max_speed_change;     // freeze while |filtered omega_hat change per step| exceeds this [pu]:
                          // both laws assume a quasi-steady state
  T change_filter;        // h / tau of that filter
};

template <typename T>
struct RsAdaptationState {
  T integral;   // [pu], starts at the initial belief
  T estimate;   // Rs_hat [pu]
  bool active;  // integrating this step
  bool at_limit;
  T speed_change;  // low-pass of omega_hat(k) - omega_hat(k-1) [pu per step]
  RsAdaptationState() : integral(T(0.0f)), estimate(T(0.0f)), active(false), at_limit(false), speed_change(T(0.0f)) {}
};

template <typename T>
inline void rs_adaptation_reset(RsAdaptationState<T>& s, T rs_initial) {
  s.integral = rs_initial;
  s.estimate = rs_initial;
  s.active = false;
  s.at_limit = false;
}

// Directions of the current error per unit speed error (g_w = u / D) and per unit Rs error
// (g_R = v / D), from the observer matrix at the present estimates (see the header comment), in a
// scaled form that needs no reciprocal of D (adaptive_flux_observer.h, rs_error_directions):
//   dRs_est = cross(g_w, e) / cross(g_w, g_R) = cross(u, det e) / (v_scale cross(u, v)).
template <typename T>
struct RsErrorDirections {
  num::Complex<T> u;    // speed direction, scaled
  num::Complex<T> v;    // Rs direction, scaled
  num::Complex<T> det;  // D, scaled
  T v_scale;            // the scale of v relative to u and det
  RsErrorDirections() : v_scale(T(1.0f)) {}
};

// The quasi-steady gates shared by every Rs law: load (|i_q|), a stator frequency away from zero
// and below the band where the Rs drop is lost in the back-EMF (docs/equations.md 8.8),
// and a speed estimate that is not accelerating (a low-pass of its signed change per step, so
// that noise averages out). Updates the filter and s.active; returns s.active.
template <typename T>
inline bool rs_adaptation_gate(const RsAdaptationParams<T>& p, RsAdaptationState<T>& s, bool enabled,
                               T torque_current, T stator_frequency, T speed_change) {
  s.speed_change = s.speed_change + p.change_filter * (speed_change - s.speed_change);
  s.active = enabled && num::abs(torque_current) > p.min_torque_current &&
             num::abs(stator_frequency) > p.min_stator_frequency && num::abs(stator_frequency) < p.max_stator_frequency &&
             !(num::abs(s.speed_change) > p.max_speed_change);
  return s.active;
}

// The PI on rs_error (positive: Rs_hat too low), or frozen (no proportional kick from an
// unidentifiable error) when the gates are off.
template <typename T>
inline void rs_adaptation_apply(const RsAdaptationParams<T>& p, RsAdaptationState<T>& s, T rs_error) {
  if (!s.active) {
    s.estimate = s.integral;
    return;
  }
  s.integral = num::clamp(s.integral + p.ki_step * rs_error, p.rs_min, p.rs_max);
  s.estimate = num::clamp(s.integral + p.kp * rs_error, p.rs_min, p.rs_max);
  s.at_limit = !(s.integral > p.rs_min) || !(s.integral < p.rs_max);
}

// Whether the projection is well conditioned: |sin angle(g_w, g_R)| = |across| / (|u| |v|), with
// across = cross(u, v) (formed once by the caller, which divides by it), above p.min_sin_angle,
// compared as squares (no root: a Q-format one costs about 200 instructions). Scale invariant. In the estimator group's Q26 (LSB 1.5e-8) the squared sides keep
// two digits down to |u| |v| = 1e-3 (the directions are scaled to O(1) in rs_error_directions),
// enough for a threshold.
template <typename T>
inline bool rs_well_conditioned(const RsAdaptationParams<T>& p, const RsErrorDirections<T>& dir, T across) {
  return across * across > (p.min_sin_angle * p.min_sin_angle) * (num::norm2(dir.u) * num::norm2(dir.v));
}

// The decoupled estimate of Rs - Rs_hat from the current error e = i - i_hat and the directions
// `dir`; clears s.active where the projection is ill-conditioned.
template <typename T>
inline T rs_error_decoupled(const RsAdaptationParams<T>& p, RsAdaptationState<T>& s, const num::Complex<T>& e,
                            const RsErrorDirections<T>& dir) {
  const T across = num::cross(dir.u, dir.v);
  if (rs_well_conditioned(p, dir, across)) return num::div(num::cross(dir.u, dir.det * e), dir.v_scale * across);
  s.active = false;
  return T(0.0f);
}

// One step of the product's Rs adaptation. `dir` is only read while the gates are on.
template <typename T>
inline void rs_adaptation_step(const RsAdaptationParams<T>& p, RsAdaptationState<T>& s, const num::Complex<T>& e,
                               bool enabled, T torque_current, T stator_frequency, const RsErrorDirections<T>& dir,
                               T speed_change) {
  T rs_error = T(0.0f);
  if (rs_adaptation_gate(p, s, enabled, torque_current, stator_frequency, speed_change))
    rs_error = rs_error_decoupled(p, s, e, dir);
  rs_adaptation_apply(p, s, rs_error);
}

}  // namespace est
}  // namespace afo

#endif
