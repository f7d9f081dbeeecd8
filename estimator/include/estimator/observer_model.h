#ifndef AFODRIVE_ESTIMATOR_OBSERVER_MODEL_H
#define AFODRIVE_ESTIMATOR_OBSERVER_MODEL_H
// Coefficients of the induction machine model used by the adaptive flux observer, eq. (1) and
// Appendix B of the paper with the corrections of docs/equations.md, in the stationary frame:
//
//   p i   = a1 i + (a2 - j n omega_r) lam + b v            (a1 = -(gamma + r_r), gamma = Rs/L_sigma)
//   p lam = a4 i + (a5 + j omega_r) lam                     (a2 = n/T_r, a4 = Lm/T_r, a5 = -1/T_r)
//
// Every rate is stored multiplied by the step h ("per-step" coefficients), and signals are in
// per unit of a base (current I_b, flux psi_b, voltage V_b), so that all numbers are O(1) and the
// same code runs in Q-format fixed point. With h = 1 s and unit bases the coefficients are the
// continuous-time SI values, which is how the host design tools use this header.
//
// Scaling: i = I_b i', lam = psi_b lam', v = V_b v'. Then n' = n psi_b / I_b, a4' = a4 I_b/psi_b,
// b' = b V_b / I_b and a flux-row gain h' = h I_b / psi_b; a1, a5 and current-row gains keep
// their values. Stator resistance in per unit of Z_b = V_b / I_b, so gamma h = rs' * rs_to_gamma.

namespace afo {
namespace est {

// Motor parameters for the estimator, SI (ohm, H), and the per-unit bases.
template <typename T>
struct MotorModelParams {
  T rs;           // [ohm] nominal stator resistance (the observer's initial belief)
  T rr;           // [ohm]
  T ls;           // [H]
  T lr;           // [H]
  T lm;           // [H]
  T current_base; // I_b [A]
  T flux_base;    // psi_b [Wb]
  T voltage_base; // V_b [V]
  T speed_base;   // omega_b [rad/s electrical]
};

template <typename T>
struct ObserverModel {
  T step;          // h [s]
  T rs_to_gamma;   // gamma h per unit of stator resistance: gamma h = rs_pu * rs_to_gamma
  T rs_nominal;    // [pu of Z_b]
  T r_r;           // rotor part of -a1, times h: Lm^2 Rr / (Lr^2 L_sigma) h
  T a2;            // n' h / T_r
  T n;             // n' (dimensionless in per unit)
  T inv_n;         // 1/n', computed once (the gain plan needs it every step)
  T a4;            // a4' h
  T a5;            // -h / T_r
  T b;             // b' h
  T tr_over_h;     // T_r / h (about 400 at 10 kHz: above the Q24 range, so the ISR uses...)
  T tr_over_h_128; // ... T_r / (128 h), with the factor 128 applied to the other operand (inside the
                   // estimator group's Q27 range for T_r up to 0.2 s at 10 kHz)
  T inv_sigma_tr;  // h / (sigma T_r)
  T speed_to_step; // omega_b h: electrical angle per step at 1 pu speed [rad]
};

template <typename T>
ObserverModel<T> make_observer_model(const MotorModelParams<T>& p, T h) {
  const T l_sigma = p.ls - p.lm * p.lm / p.lr;
  const T t_r = p.lr / p.rr;
  const T n_si = p.lm / (p.lr * l_sigma);
  const T z_base = p.voltage_base / p.current_base;
  ObserverModel<T> m;
  m.step = h;
  m.rs_to_gamma = z_base / l_sigma * h;
  m.rs_nominal = p.rs / z_base;
  m.r_r = p.lm * p.lm * p.rr / (p.lr * p.lr * l_sigma) * h;
  m.n = n_si * p.flux_base / p.current_base;
  m.inv_n = T(1.0f) / m.n;
  m.a2 = m.n / t_r * h;
  m.a4 = p.lm / t_r * p.current_base / p.flux_base * h;
  m.a5 = -h / t_r;
  m.b = h / l_sigma * p.voltage_base / p.current_base;
  m.tr_over_h = t_r / h;
  m.tr_over_h_128 = t_r / (h * T(128.0f));
  m.inv_sigma_tr = h / (l_sigma / p.ls * t_r);
  m.speed_to_step = p.speed_base * h;
  return m;
}

// The model between two models a and b of the same machine at different magnetising inductances
// (main-flux saturation, docs/equations.md 8.11): every coefficient that depends on the
// inductances moved the fraction f (in [0, 1]) of the way from a to b; the step, the nominal Rs
// and the speed scale are those of a.
template <typename T>
inline void interpolate_model(const ObserverModel<T>& a, const ObserverModel<T>& b, T f, ObserverModel<T>& out) {
  out.step = a.step;
  out.rs_nominal = a.rs_nominal;
  out.speed_to_step = a.speed_to_step;
  out.rs_to_gamma = a.rs_to_gamma + f * (b.rs_to_gamma - a.rs_to_gamma);
  out.r_r = a.r_r + f * (b.r_r - a.r_r);
  out.a2 = a.a2 + f * (b.a2 - a.a2);
  out.n = a.n + f * (b.n - a.n);
  out.inv_n = a.inv_n + f * (b.inv_n - a.inv_n);
  out.a4 = a.a4 + f * (b.a4 - a.a4);
  out.a5 = a.a5 + f * (b.a5 - a.a5);
  out.b = a.b + f * (b.b - a.b);
  out.tr_over_h = a.tr_over_h + f * (b.tr_over_h - a.tr_over_h);
  out.tr_over_h_128 = a.tr_over_h_128 + f * (b.tr_over_h_128 - a.tr_over_h_128);
  out.inv_sigma_tr = a.inv_sigma_tr + f * (b.inv_sigma_tr - a.inv_sigma_tr);
}

}  // namespace est
}  // namespace afo

#endif
