#ifndef AFODRIVE_ESTIMATOR_RESEARCH_OBSERVER_GAIN_DESIGNS_H
#define AFODRIVE_ESTIMATOR_RESEARCH_OBSERVER_GAIN_DESIGNS_H
// Every observer-gain design the studies compare (docs/equations.md section 7), for the host
// tools (afodrive-design, afodrive-sweep, afodrive-replay, tests). The product uses only the
// stabilised design (estimator/observer_gain.h), which this header calls for kGainStabilised, so
// the studies and the product cannot disagree about it. Written to the target rules (float and
// fixed point) so that the studies can run the same arithmetic as the firmware.
//
//  - zero: K = 0 (open-loop model), the reference of the paper's section 4.
//  - pole_placement (the paper's, after Kubota et al.): observer poles = k x motor poles in the
//    stationary frame, needing both rows:  K1 = (k-1)(a1+a5), K2 = (k-1) w_r,
//    H1 = (k^2-1) a4 + (k-1)(k a1 - a5)/n,  H2 = -(k-1) w_r / n.
//  - stabilised (the product): estimator/observer_gain.h.
//  - published: the speed-dependent gain k_o = b / (1/T_r - j w_r), b = (0.5 + 0.2 |w_r T_r|)/T_r,
//    of the reduced-order observer of Hinkkanen, Harnefors and Luomi (IEEE TPEL 2010) as coded in
//    the open-source motulator project, realised in this full-order observer in the way of
//    Tiitinen, Hinkkanen and Harnefors (SLED 2023): a fast current-error mode at -alpha_i and the
//    flux-error mode of the reduced-order observer at -b. The two poles of the stationary-frame
//    error dynamics are placed at -alpha_i and -b (alpha_i = k (gamma + r_r), k = pole factor):
//      K1 = 1/T_r - a1 - alpha_i - b,   K2 = -w_r,
//      H1 = (alpha_i (1 - Re k_o) + b - 1/T_r)/n - a4,   H2 = (w_r - alpha_i Im k_o)/n.
//    Then Im(det M) = (alpha_i + b) w_e, so G(0) >= 0 everywhere, zero only at w_e = 0. It omits
//    the published designs' conjugate (flux-direction) gain, which K = K1 I + K2 J cannot express
//    (docs/equations.md, section 7.4).
#include "estimator/observer_gain.h"
#include "numeric/complex.h"

namespace afo {
namespace est {
namespace research {

enum ObserverGainDesign {
  kGainZero = 0,
  kGainPolePlacement = 1,
  kGainStabilised = 2,
  kGainPublished = 3
};

template <typename T>
struct GainPlan {
  ObserverGainDesign design;
  ObserverGainPlan<T> stabilised;  // kGainStabilised: the product's plan
  T k1;          // K1 h
  T h1;          // H1 h (per unit)
  T k2_per_w;    // K2 = k2_per_w * w_r,  w_r = electrical angle per step
  T h2_per_w;    // pole placement: H2 = h2_per_w * w_r
  T inv_n;
  // published: k1, h1 above hold the speed-independent parts; b and k_o depend on w_r.
  T alpha_i;     // alpha_i h: the current-error pole
  T a_tr;        // h / T_r
};

template <typename T>
GainPlan<T> plan_gain(const ObserverModel<T>& m, T rs_pu, ObserverGainDesign design, T k, T slip_margin_step) {
  GainPlan<T> g;
  const T zero = T(0.0f);
  const T one = T(1.0f);
  g.design = design;
  g.stabilised = plan_observer_gain(m, rs_pu, k, slip_margin_step);
  g.inv_n = m.inv_n;
  g.a_tr = -m.a5;
  g.alpha_i = zero;
  const T gamma = rs_pu * m.rs_to_gamma;
  const T a1 = -(gamma + m.r_r);
  switch (design) {
    case kGainZero:
      g.k1 = zero;
      g.h1 = zero;
      g.k2_per_w = zero;
      g.h2_per_w = zero;
      break;
    case kGainPublished:
      g.alpha_i = -k * a1;
      g.k1 = g.a_tr - a1 - g.alpha_i;                      // K1 + b
      g.h1 = (g.alpha_i - g.a_tr) * g.inv_n - m.a4;        // H1 - (b - alpha_i Re k_o)/n
      g.k2_per_w = -one;
      g.h2_per_w = g.inv_n;                                // H2 = (w_r - alpha_i Im k_o)/n
      break;
    default: {  // pole placement (and the part of the stabilised design it shares)
      const T km1 = k - one;
      g.k1 = km1 * (a1 + m.a5);
      g.h1 = (k * k - one) * m.a4 + km1 * (k * a1 - m.a5) * g.inv_n;
      g.k2_per_w = km1;
      g.h2_per_w = -km1 * g.inv_n;
      break;
    }
  }
  return g;
}

// The published design's b (per step) and k_o = b / (h/T_r - j w_r) at w_r [rad per step].
// With u = w_r T_r / h: b = (h/T_r)(0.5 + 0.2 |u|) and k_o = (0.5 + 0.2 |u|)(1 + j u)/(1 + u^2).
// u reaches about 40 at the speed clamp, beyond the estimator group's range (Q27: +-16), so it
// is never formed: for |w_r| <= h/T_r (|u| <= 1) u = w_r / (h/T_r); above, v = 1/u = (h/T_r) / w_r
// and 0.2 |u| = 0.2 / |v|, which stays below 8 up to the speed clamp.
template <typename T>
inline void published_gain_terms(const GainPlan<T>& g, T w_r, T& b, num::Complex<T>& ko) {
  const T one = T(1.0f);
  if (!(num::abs(w_r) > g.a_tr)) {
    const T u = num::div(w_r, g.a_tr);
    const T ratio = T(0.5f) + T(0.2f) * num::abs(u);  // b T_r / h
    b = g.a_tr * ratio;
    const T inv_den = num::div(one, one + u * u);
    ko = num::Complex<T>(ratio * inv_den, ratio * u * inv_den);
  } else {
    const T v = num::div(g.a_tr, w_r);
    const T ratio = T(0.5f) + num::div(T(0.2f), num::abs(v));
    b = g.a_tr * ratio;
    const T inv_den = num::div(one, one + v * v);
    ko = num::Complex<T>(ratio * v * v * inv_den, ratio * v * inv_den);
  }
}

// The gain of the planned design at w_r = omega_r_hat h [rad electrical per step].
template <typename T>
ObserverGain<T> gain(const GainPlan<T>& g, T w_r) {
  if (g.design == kGainStabilised) return observer_gain(g.stabilised, w_r);
  ObserverGain<T> out;
  const T k2 = g.k2_per_w * w_r;
  const T h2 = g.h2_per_w * w_r;
  if (g.design == kGainPublished) {
    T b;
    num::Complex<T> ko;
    published_gain_terms(g, w_r, b, ko);
    out.current_row = num::Complex<T>(g.k1 - b, k2);
    out.flux_row = num::Complex<T>(g.h1 + (b - g.alpha_i * ko.re) * g.inv_n, h2 - g.alpha_i * ko.im * g.inv_n);
    return out;
  }
  out.current_row = num::Complex<T>(g.k1, k2);
  out.flux_row = num::Complex<T>(g.h1, h2);
  return out;
}

}  // namespace research
}  // namespace est
}  // namespace afo

#endif
