#ifndef AFODRIVE_ESTIMATOR_OBSERVER_GAIN_H
#define AFODRIVE_ESTIMATOR_OBSERVER_GAIN_H
// Observer feedback gains, eq. (4) and (10) of the paper extended with flux-row gains:
//
//   p x_hat = A_hat x_hat + B v + [k_c; k_f] (i_hat - i),   k_c = K1 + j K2, k_f = H1 + j H2
//
// All gains are per-step (multiplied by h) and in per unit, like ObserverModel.
//
// Designs (docs/equations.md, section "Observer gain"):
//  - pole_placement (the paper's, after Kubota et al.): observer poles = k x motor poles in the
//    stationary frame, needing both rows:  K1 = (k-1)(a1+a5), K2 = (k-1) w_r,
//    H1 = (k^2-1) a4 + (k-1)(k a1 - a5)/n,  H2 = -(k-1) w_r / n.
//  - stabilised (the product default): the same K1, K2, H1, but H2 chosen so that the speed
//    term of Im(det M) cancels in the closed form of G(0) (math.md section 7):
//      Im(det M) = w_e (gamma - K1 + 1/(sigma T_r)) + w_r d - (K2 + n H2)/T_r,  d = K1 + n H1 - gamma
//    With K2 + n H2 = T_r d w_r_hat the estimator's DC gain becomes
//      G(0) = n |lam|^2 (gamma - K1 + 1/(sigma T_r)) w_e^2 / |det M|^2 >= 0
//    at every operating point: the regenerating band where G(0) < 0 is gone and only
//    w_e = 0 (the physically unobservable point) remains.
//  - zero: K = 0 (open-loop model), the reference of the paper's section 4.
#include "estimator/observer_model.h"
#include "numeric/complex.h"

namespace afo {
namespace est {

enum ObserverGainDesign {
  kGainZero = 0,
  kGainPolePlacement = 1,
  kGainStabilised = 2
};

template <typename T>
struct ObserverGain {
  num::Complex<T> current_row;  // k_c = K1 + j K2 (per step)
  num::Complex<T> flux_row;     // k_f = H1 + j H2 (per step, per unit)
};

// Speed-independent parts of a gain design, computed once at init (and again when Rs_hat moves
// enough to matter, since a1 depends on it).
template <typename T>
struct ObserverGainPlan {
  ObserverGainDesign design;
  T k;            // pole factor
  T k1;           // K1 h
  T h1;           // H1 h (per unit)
  T k2_per_w;     // K2 = k2_per_w * w_r,  w_r = electrical angle per step
  T h2_per_w;     // H2 = h2_per_w * w_r
};

template <typename T>
ObserverGainPlan<T> plan_observer_gain(const ObserverModel<T>& m, T rs_pu, ObserverGainDesign design,
                                       T k) {
  ObserverGainPlan<T> g;
  g.design = design;
  g.k = k;
  const T zero = T(0.0f);
  if (design == kGainZero) {
    g.k1 = zero;
    g.h1 = zero;
    g.k2_per_w = zero;
    g.h2_per_w = zero;
    return g;
  }
  const T one = T(1.0f);
  const T gamma = rs_pu * m.rs_to_gamma;
  const T a1 = -(gamma + m.r_r);
  const T km1 = k - one;
  g.k1 = km1 * (a1 + m.a5);
  g.h1 = (k * k - one) * m.a4 + num::div(km1 * (k * a1 - m.a5), m.n);
  g.k2_per_w = km1;
  if (design == kGainPolePlacement) {
    g.h2_per_w = num::div(-km1, m.n);
  } else {
    // K2 + n H2 = T_r d w_r  (per step: multiply the rate by h on both sides)
    const T d = g.k1 + m.n * g.h1 - gamma;
    g.h2_per_w = num::div(m.tr_over_h * d - km1, m.n);
  }
  return g;
}

// The gain at the present speed estimate; w_r = omega_r_hat h [rad electrical per step].
template <typename T>
ObserverGain<T> observer_gain(const ObserverGainPlan<T>& g, T w_r) {
  ObserverGain<T> out;
  out.current_row = num::Complex<T>(g.k1, g.k2_per_w * w_r);
  out.flux_row = num::Complex<T>(g.h1, g.h2_per_w * w_r);
  return out;
}

}  // namespace est
}  // namespace afo

#endif
