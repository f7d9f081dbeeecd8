#ifndef AFODRIVE_ESTIMATOR_OBSERVER_GAIN_H
#define AFODRIVE_ESTIMATOR_OBSERVER_GAIN_H
// The product's observer feedback gain: eq. (4) and (10) of the paper extended with flux-row
// gains, stabilised in the regenerating band (docs/equations.md, section 7.3):
//
//   p x_hat = A_hat x_hat + B v + [k_c; k_f] (i_hat - i),   k_c = K1 + j K2, k_f = H1 + j H2
//
// All gains are per-step (multiplied by h) and in per unit, like ObserverModel.
//
// K1, K2 and H1 are those of the paper's pole placement (observer poles = k x motor poles, after
// Kubota et al.; docs/equations.md 7.2):
//   K1 = (k-1)(a1+a5),   K2 = (k-1) w_r,   H1 = (k^2-1) a4 + (k-1)(k a1 - a5)/n.
// H2 is chosen from the closed form of G(0) (docs/equations.md section 11). With
// d = K1 + n H1 - gamma and c = gamma - K1 + 1/(sigma T_r),
//   Im(det M) = c w_e + d w_r - (K2 + n H2)/T_r,     G(0) = n |lam|^2 w_e Im(det M) / |det M|^2.
// Setting K2 + n H2 = T_r d w_r beta gives Im(det M) = c w_e + d w_r (1 - beta): with beta = 1
// G(0) >= 0 everywhere, zero only at w_e = 0 (the physically unobservable point). beta = 1 costs
// bandwidth at high speed (|det M| grows with w_r^2), and there the regenerating band
// 0 < w_e/w_r < rho (1 - beta) cannot be reached anyway, because |w_e - w_r| = |slip| is bounded
// by the torque limit. So beta is 1 up to |w_r| = m * slip_max and then falls just fast enough
// that the band stays below the largest slip:  rho (1 - beta) = 1 - m slip_max/|w_r|.
//
// The alternative designs (zero gain, the paper's pole placement, a published speed-dependent
// gain) are research options of the host tools: estimator/research/.
#include "estimator/observer_model.h"
#include "numeric/complex.h"

namespace afo {
namespace est {

template <typename T>
struct ObserverGain {
  num::Complex<T> current_row;  // k_c = K1 + j K2 (per step)
  num::Complex<T> flux_row;     // k_f = H1 + j H2 (per step, per unit)
};

// The parts of the gain that do not depend on the speed estimate. They depend on Rs_hat (a1 and
// gamma do), so the observer re-plans whenever Rs_hat moves and caches the plan otherwise.
template <typename T>
struct ObserverGainPlan {
  T k1;            // K1 h
  T h1;            // H1 h (per unit)
  T k2_per_w;      // K2 = k2_per_w * w_r,  w_r = electrical angle per step
  T d;             // d = K1 + n H1 - gamma (per step); 0 leaves H2 = -K2/n (no stabilisation)
  T c;             // c = gamma - K1 + 1/(sigma T_r) (per step); rho = -d / c
  T tr_over_h_128; // T_r / (128 h)
  T slip_margin;   // m * slip_max * h [rad per step]
  T inv_n;
};

// Plan of the stabilised gain at Rs_hat = rs_pu, pole factor k, slip margin m slip_max h.
template <typename T>
ObserverGainPlan<T> plan_observer_gain(const ObserverModel<T>& m, T rs_pu, T k, T slip_margin_step) {
  ObserverGainPlan<T> g;
  const T one = T(1.0f);
  g.inv_n = m.inv_n;
  g.tr_over_h_128 = m.tr_over_h_128;
  g.slip_margin = slip_margin_step;
  const T gamma = rs_pu * m.rs_to_gamma;
  const T a1 = -(gamma + m.r_r);
  const T km1 = k - one;
  g.k1 = km1 * (a1 + m.a5);
  g.h1 = (k * k - one) * m.a4 + km1 * (k * a1 - m.a5) * g.inv_n;
  g.k2_per_w = km1;
  const T d = g.k1 + m.n * g.h1 - gamma;
  const T c = gamma - g.k1 + m.inv_sigma_tr;
  g.d = d;
  g.c = c;
  return g;
}

// beta of the stabilised design at electrical angle per step w_r (see the header comment):
// 1 up to the slip margin m, then clamp(1 - (1 - m / |w_r|) / rho, 0, 1) with 1 / rho = c / (-d)
// (d < 0; d >= 0 has no regenerating band: beta = 1). The reference form of the weight; the gain
// uses the product d beta w_r below, which needs no division.
template <typename T>
inline T stabilisation_weight(const ObserverGainPlan<T>& g, T w_r) {
  const T w = num::abs(w_r);
  if (!(w > g.slip_margin) || !(g.d < T(0.0f))) return T(1.0f);
  const T rho_needed = T(1.0f) - num::div(g.slip_margin, w);
  return num::clamp(T(1.0f) - rho_needed * num::div(g.c, -g.d), T(0.0f), T(1.0f));
}

// d beta(w_r) w_r without a division: for d < 0 and |w_r| > m, multiplying
// beta = clamp(1 + (1 - m / |w_r|) c / d, 0, 1) by d |w_r| (< 0, which turns the clamp around) gives
//   d beta |w_r| = clamp((d + c) |w_r| - c m, d |w_r|, 0),
// the same value to rounding (docs/equations.md 7.3); the sign of w_r is applied after.
template <typename T>
inline T weighted_d_w(const ObserverGainPlan<T>& g, T w_r) {
  const T zero = T(0.0f);
  const T w = num::abs(w_r);
  const T dw = g.d * w;
  T y = dw;
  if (w > g.slip_margin && g.d < zero) y = num::clamp((g.d + g.c) * w - g.c * g.slip_margin, dw, zero);
  return w_r < zero ? -y : y;
}

// The gain at the present speed estimate; w_r = omega_r_hat h [rad electrical per step].
template <typename T>
ObserverGain<T> observer_gain(const ObserverGainPlan<T>& g, T w_r) {
  ObserverGain<T> out;
  const T k2 = g.k2_per_w * w_r;
  // T_r d beta w_r / h formed as (T_r / 128 h)(128 d beta w_r): T_r d / h alone leaves Q27's
  // range for k > 2.
  const T trdw = g.tr_over_h_128 * num::times_int(weighted_d_w(g, w_r), 128);
  const T h2 = (trdw - k2) * g.inv_n;
  out.current_row = num::Complex<T>(g.k1, k2);
  out.flux_row = num::Complex<T>(g.h1, h2);
  return out;
}

}  // namespace est
}  // namespace afo

#endif
