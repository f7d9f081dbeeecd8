#ifndef AFODRIVE_ESTIMATOR_ADAPTIVE_FLUX_OBSERVER_H
#define AFODRIVE_ESTIMATOR_ADAPTIVE_FLUX_OBSERVER_H
// Adaptive full-order flux observer, eq. (4), with PI speed adaptation (eqs. (5)-(7)) and
// stator-resistance adaptation (eq. (35)), in the stationary frame.
//
// Why the stationary frame: the observer then needs no angle, so it is independent of the field
// orientation it feeds (in IFOC the angle itself comes from the estimated speed), and the
// measured currents enter without a rotation. The price is that in steady state the states are
// sinusoids at omega_e, up to 500 rad/s electrical, which the discretisation must follow.
//
// Discretisation: the model is linear for a step in which v, the correction K (i_hat - i) and
// the estimates are held, x' = A_hat x + g. Its exact solution over a step is
// x+ = x + (e^{Ah} - I) A^-1 (A x + g); this is evaluated as the truncated series
//   x+ = x + f0 + f1/2! + f2/3! + ...,   f0 = h (A x + g),  f_{m+1} = (A h) f_m,
// i.e. the Taylor expansion of the matrix exponential to order `order` (1 = forward Euler). With
// |F h| <= 0.25 at 500 rad/s the third-order truncation error is below 2e-4 per step, and it
// damps (not amplifies) a pure rotation, unlike forward Euler and the second order. Because the
// inverter holds the voltage over the period (zero-order hold), a model discretised this way has
// no sampling bias in steady state (measured in tests/estimator and tests/replay).
//
// Timing per ISR k: the state holds the prediction x_hat(k) made at k-1. step() compares it with
// the current measured at k, updates the adaptive parameters, then predicts x_hat(k+1) with the
// voltage the inverter applies over [k, k+1] (commanded at k-1) and the gain at the new estimate.
#include <stdint.h>

#include "estimator/observer_gain.h"
#include "estimator/observer_model.h"
#include "estimator/rs_adaptation.h"
#include "estimator/speed_adaptation.h"
#include "numeric/complex.h"

namespace afo {
namespace est {

// Why the estimator refuses to continue. Reported to the drive's protection, which trips.
enum EstimatorFault {
  kEstimatorOk = 0,
  kEstimatorNonFinite = 1,
  kEstimatorFluxOutOfRange = 2,
  kEstimatorSpeedOutOfRange = 3,
  kEstimatorDiverged = 4       // current error persistently a large fraction of the current
};

template <typename T>
struct ObserverParams {
  ObserverModel<T> model;
  T pole_factor;          // k of the pole-placement part of the gain
  T slip_margin_step;     // m * slip_max * h, of the stabilised gain [rad per step]
  SpeedAdaptationParams<T> speed;
  RsAdaptationParams<T> rs;
  T max_flux_sq;          // divergence guard [pu^2]
  // Divergence guard on the innovation: the filtered |i - i_hat|^2 / |i|^2 above
  // divergence_ratio_sq for divergence_steps consecutive steps (while adapting) trips. A
  // converged observer tracks the current to a few percent; one that has lost the machine (its
  // speed estimate far from the rotor's) cannot.
  T innovation_filter;    // h / tau
  T divergence_ratio_sq;
  T min_current_sq;       // floor of |i|^2 in the ratio [pu^2]
  int32_t divergence_steps;
};

template <typename T>
struct ObserverInputs {
  num::Complex<T> i_meas;     // measured stator current at k [pu, alpha-beta]
  num::Complex<T> v_applied;  // average stator voltage over [k, k+1] [pu, alpha-beta]
  T torque_current;           // i_q at k, for the Rs-adaptation gate [pu]
  T stator_frequency;         // omega_e, for the Rs-adaptation gate [pu]
  bool adapt_speed;
  bool adapt_rs;
};

template <typename T>
struct ObserverState {
  num::Complex<T> i_hat;    // [pu]
  num::Complex<T> lam_hat;  // rotor flux [pu]
  num::Complex<T> error;    // last i - i_hat [pu]
  SpeedAdaptationState<T> speed;
  RsAdaptationState<T> rs;
  EstimatorFault fault;
  T innovation_ratio_sq;   // filtered |i - i_hat|^2 / |i|^2
  int32_t divergence_count;
  // Cache: the gain plan for Rs_hat = gain_plan_rs (derived data, rebuilt when Rs_hat moves).
  ObserverGainPlan<T> gain_plan;
  T gain_plan_rs;
  bool gain_plan_valid;
  ObserverState()
      : fault(kEstimatorOk), innovation_ratio_sq(T(0.0f)), divergence_count(0), gain_plan(), gain_plan_rs(T(0.0f)),
        gain_plan_valid(false) {}
};

template <typename T>
inline void observer_reset(const ObserverParams<T>& p, ObserverState<T>& s, T rs_initial_pu) {
  s = ObserverState<T>();
  rs_adaptation_reset(s.rs, rs_initial_pu);
  (void)p;
}

namespace detail {
// y = F x for the observer matrix F (per step):
//   F = [ a1 + k_c    a2 - j n w ]
//       [ a4 + k_f    a5 + j w   ]
template <typename T>
struct ObserverMatrix {
  num::Complex<T> f11, f12, f21, f22;
  ObserverGain<T> gain;
};

// F = A_hat(omega_hat, Rs_hat) + [k_c; k_f] C, per step; speed in pu electrical, rs in pu, with
// the gain k_c, k_f at that speed.
template <typename T>
inline ObserverMatrix<T> observer_matrix(const ObserverModel<T>& m, const ObserverGain<T>& gain, T w, T rs) {
  ObserverMatrix<T> f;
  f.gain = gain;
  const T a1 = -(rs * m.rs_to_gamma + m.r_r);
  f.f11 = num::Complex<T>(a1, T(0.0f)) + f.gain.current_row;
  f.f12 = num::Complex<T>(m.a2, -m.n * w);
  f.f21 = num::Complex<T>(m.a4, T(0.0f)) + f.gain.flux_row;
  f.f22 = num::Complex<T>(m.a5, w);
  return f;
}
template <typename T>
inline ObserverMatrix<T> observer_matrix(const ObserverParams<T>& p, const ObserverGainPlan<T>& plan, T speed, T rs) {
  const T w = speed * p.model.speed_to_step;  // electrical angle per step
  return observer_matrix(p.model, observer_gain(plan, w), w, rs);
}
template <typename T>
inline ObserverMatrix<T> observer_matrix(const ObserverParams<T>& p, T speed, T rs) {
  return observer_matrix(p, plan_observer_gain(p.model, rs, p.pole_factor, p.slip_margin_step), speed, rs);
}
template <typename T>
inline void apply(const ObserverMatrix<T>& f, const num::Complex<T>& x1, const num::Complex<T>& x2,
                  num::Complex<T>& y1, num::Complex<T>& y2) {
  y1 = f.f11 * x1 + f.f12 * x2;
  y2 = f.f21 * x1 + f.f22 * x2;
}
// The directions of rs_adaptation.h without the common factor 1/D: with g_w = u / D and
// g_R = v / D, the decoupled estimate cross(g_w, e) / cross(g_w, g_R) = cross(u, D e) / cross(u, v),
// so no reciprocal of D is formed. The per-step entries of F are O(1e-3..0.3); they are scaled by
// kRsDirectionScale = 16 first, so that D (a product of two of them) keeps its resolution in fixed
// point (about 1e-6 per step unscaled: below Q24's LSB once squared) while the largest product
// stays inside Q27's range (+-16). In float the scaling is exact.
// In float the scaling changes no bit (powers of two, and the estimate is scale invariant), so
// the float build leaves it out.
enum { kRsDirectionScale = 16 };
template <typename T>
struct RsDirectionScale {
  enum { value = kRsDirectionScale };
};
template <>
struct RsDirectionScale<float> {
  enum { value = 1 };
};
template <typename T>
inline num::Complex<T> scaled(const num::Complex<T>& z) {
  const int32_t scale = RsDirectionScale<T>::value;
  if (scale == 1) return z;
  return num::Complex<T>(num::times_int(z.re, scale), num::times_int(z.im, scale));
}
template <typename T>
inline RsErrorDirections<T> rs_error_directions(const ObserverParams<T>& p, const ObserverMatrix<T>& f,
                                                const ObserverState<T>& s, T omega_e) {
  const ObserverModel<T>& m = p.model;
  const num::Complex<T> jwe(T(0.0f), omega_e * m.speed_to_step);
  // times_int: 16 itself is outside Q27's range [-16, 16).
  const num::Complex<T> a = scaled(f.f11 - jwe);
  const num::Complex<T> d22 = scaled(f.f22 - jwe);
  const num::Complex<T> f12 = scaled(f.f12);
  const num::Complex<T> f21 = scaled(f.f21);
  RsErrorDirections<T> d;
  d.det = a * d22 - f12 * f21;                               // S^2 D
  d.u = num::mul_j(s.lam_hat * (d22 * m.n + f12));           // S u / (omega_b h)
  d.v = d22 * s.i_hat;                                       // S v / (h / L_sigma)
  d.v_scale = num::times_int(m.rs_to_gamma, RsDirectionScale<T>::value);                        // cross(u, D e) / cross(u, v) = cross(d.u, d.det e) / (d.v_scale cross(d.u, d.v))
  return d;
}

// The model part of F alone, A_hat(omega_hat, Rs_hat) per step (eq. (4) without the gain): its
// a1 and a4 entries are real, so the series' products with them are real times complex.
template <typename T>
struct ModelMatrix {
  T a11;                  // a1 = -(gamma + r_r)
  num::Complex<T> a12;    // a2 - j n w
  T a21;                  // a4
  num::Complex<T> a22;    // a5 + j w
};
template <typename T>
inline ModelMatrix<T> model_matrix(const ObserverModel<T>& m, T w, T rs) {
  ModelMatrix<T> a;
  a.a11 = -(rs * m.rs_to_gamma + m.r_r);
  a.a12 = num::Complex<T>(m.a2, -m.n * w);
  a.a21 = m.a4;
  a.a22 = num::Complex<T>(m.a5, w);
  return a;
}
template <typename T>
inline void apply(const ModelMatrix<T>& a, const num::Complex<T>& x1, const num::Complex<T>& x2,
                  num::Complex<T>& y1, num::Complex<T>& y2) {
  y1 = a.a11 * x1 + a.a12 * x2;
  y2 = a.a21 * x1 + a.a22 * x2;
}

template <typename T>
inline bool finite(const num::Complex<T>& z) {
  return num::is_finite(z.re) && num::is_finite(z.im);
}
}  // namespace detail

// The product's design choices, as a compile-time policy of observer_step_with: the stabilised
// gain (observer_gain.h, docs/equations.md 7.3) with its plan cached in the state, the decoupled
// Rs law (rs_adaptation.h, section 5) and the third-order series (section 6). The host tools'
// research options (other gains, the paper's eq. (35), other series orders) are other policies
// with the same members (estimator/research/); the target image contains only this one.
template <typename T>
struct ProductLaws {
  enum { kSeriesOrder = 3 };
  int16_t series_order() const { return kSeriesOrder; }
  // Observer matrix at the speed estimate and the Rs estimate before this step's Rs update. The
  // gain plan depends on Rs_hat only: re-planned when Rs_hat has moved (every step while Rs
  // adapts, never while it is frozen).
  detail::ObserverMatrix<T> matrix(const ObserverParams<T>& p, ObserverState<T>& s) const {
    if (!s.gain_plan_valid || !(s.gain_plan_rs == s.rs.estimate)) {
      s.gain_plan = plan_observer_gain(p.model, s.rs.estimate, p.pole_factor, p.slip_margin_step);
      s.gain_plan_rs = s.rs.estimate;
      s.gain_plan_valid = true;
    }
    return detail::observer_matrix(p, s.gain_plan, s.speed.estimate, s.rs.estimate);
  }
  void rs_update(const ObserverParams<T>& p, ObserverState<T>& s, const detail::ObserverMatrix<T>& f,
                 const ObserverInputs<T>& in, T speed_change) const {
    // rs_adaptation_step with the error directions formed only while the gates are on.
    T rs_error = T(0.0f);
    if (rs_adaptation_gate(p.rs, s.rs, in.adapt_rs, in.torque_current, in.stator_frequency, speed_change))
      rs_error = rs_error_decoupled(p.rs, s.rs, s.error, detail::rs_error_directions(p, f, s, in.stator_frequency));
    rs_adaptation_apply(p.rs, s.rs, rs_error);
  }
};

// One observer step with the design choices of `laws` (ProductLaws in the firmware).
template <typename T, class Laws>
inline void observer_step_with(const Laws& laws, const ObserverParams<T>& p, ObserverState<T>& s,
                               const ObserverInputs<T>& in) {
  if (s.fault != kEstimatorOk) return;
  const ObserverModel<T>& m = p.model;

  // Adaptation on the innovation at k (eqs. (5)-(7) and (35)).
  s.error = in.i_meas - s.i_hat;
  const T speed_before = s.speed.estimate;
  const bool adapting = speed_adaptation_step(p.speed, s.speed, s.error, s.lam_hat, in.adapt_speed);
  const T ratio = num::div(num::norm2(s.error), num::max_of(num::norm2(in.i_meas), p.min_current_sq));
  s.innovation_ratio_sq = s.innovation_ratio_sq + p.innovation_filter * (ratio - s.innovation_ratio_sq);
  s.divergence_count = adapting && s.innovation_ratio_sq > p.divergence_ratio_sq ? s.divergence_count + 1 : 0;
  if (s.divergence_count > p.divergence_steps) {
    s.fault = kEstimatorDiverged;
    return;
  }
  const T speed_change = s.speed.estimate - speed_before;

  // Observer matrix, eq. (4) with the gain of eq. (10) and flux rows, at the new speed estimate
  // and the Rs estimate before this step's Rs update: the Rs law needs its error directions at
  // the estimates the innovation belongs to, and the prediction below uses the same matrix, so
  // an Rs update enters the prediction one step later. Rs moves by about 1e-6 of itself per step
  // (its adaptation is several times slower than the speed's), and building the matrix once
  // saves a full gain design per ISR on target.
  // The model part alone (A_hat) at the same estimates: the series below propagates it exactly for
  // the held voltage.
  const detail::ModelMatrix<T> a = detail::model_matrix(m, s.speed.estimate * m.speed_to_step, s.rs.estimate);
  const detail::ObserverMatrix<T> f = laws.matrix(p, s);
  laws.rs_update(p, s, f, in, speed_change);
  const ObserverGain<T> gain = f.gain;

  // f0 = h (A_hat x + B v + K (i_hat - i)): the correction is held over the step like the
  // voltage. Holding only the measured current while letting i_hat rotate inside the step (the
  // correction inside the exponential) leaves a non-zero correction at the exact steady state and
  // biases the speed by an amount proportional to |K| omega_e h (measured -0.18 rad/s at
  // 30 rad/s, 50 % load with the stabilised gain); with the correction held, an exact steady
  // state has zero innovation and stays exact.
  const num::Complex<T> innovation = s.i_hat - in.i_meas;
  num::Complex<T> d1, d2;
  detail::apply(a, s.i_hat, s.lam_hat, d1, d2);
  d1 = d1 + m.b * in.v_applied + gain.current_row * innovation;
  d2 = d2 + gain.flux_row * innovation;

  num::Complex<T> i_next = s.i_hat + d1;
  num::Complex<T> lam_next = s.lam_hat + d2;
  // 1/m! for the series terms m = 2..4.
  static const float kInverseFactorial[5] = {1.0f, 1.0f, 0.5f, 0.166666667f, 0.0416666667f};
  const int16_t order = laws.series_order();
  for (int16_t term = 2; term <= order && term <= 4; ++term) {
    num::Complex<T> e1, e2;
    detail::apply(a, d1, d2, e1, e2);
    d1 = e1;
    d2 = e2;
    const T c = T(kInverseFactorial[term]);
    i_next = i_next + c * d1;
    lam_next = lam_next + c * d2;
  }

  // Guards: a diverging or corrupted estimator stops here and reports why.
  // One finiteness test on the sum: a NaN or an infinity in any term makes the sum non-finite
  // (inf - inf is NaN), and a finite sum of finite terms can only overflow when a term is already
  // near 1e38, which is a diverged estimate too.
  const T sum = i_next.re + i_next.im + lam_next.re + lam_next.im + s.speed.estimate + s.rs.estimate;
  if (!num::is_finite(sum)) {
    s.fault = kEstimatorNonFinite;
    return;
  }
  if (num::norm2(lam_next) > p.max_flux_sq) {
    s.fault = kEstimatorFluxOutOfRange;
    return;
  }
  if (!(num::abs(s.speed.estimate) < p.speed.max_speed)) {
    s.fault = kEstimatorSpeedOutOfRange;
    return;
  }
  s.i_hat = i_next;
  s.lam_hat = lam_next;
}

// One observer step of the product.
template <typename T>
inline void observer_step(const ObserverParams<T>& p, ObserverState<T>& s, const ObserverInputs<T>& in) {
  observer_step_with(ProductLaws<T>(), p, s, in);
}

}  // namespace est
}  // namespace afo

#endif
