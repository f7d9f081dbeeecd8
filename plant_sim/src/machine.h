#pragma once
// The induction machine in the stationary frame: stator current i and rotor flux lam,
// docs/equations.md section 2, eqs. (1s), (2s) and (3), in SI, with the real machine's stator
// resistance Rs(t) (drift). Coefficients as in section 1. The stator voltage comes from the
// source (inverter or sine supply); the mechanics from mechanics.h.
#include <complex>

#include "config/motor_params.h"

namespace afo::plant {

struct RsDrift {
  double rel = 0.0;  // Rs(t) = Rs (1 + rel r(t)), r rising linearly from 0 at t0 to 1 at t1
  double t0 = 0.0;
  double t1 = 0.0;
};

class Machine {
 public:
  Machine(const afo::cfg::MotorParams& motor, const RsDrift& drift);

  // Rs(t) [ohm]. A drift with t1 <= t0 is a step, taken at the integration segment's midpoint
  // `segment_mid` (so that it never falls inside a segment).
  double rs_at(double t, double segment_mid) const;
  bool rs_drifts() const { return drift_.rel != 0.0; }
  const RsDrift& drift() const { return drift_; }

  // (1s) without its voltage term: f = a1 i + n (1/T_r - j omega_r) lam [A/s], so that
  // p i = f + v / L_sigma. x is the state (state.h).
  void free_current_derivative(const double* x, double rs, double f[2]) const;
  // (2s): p lam = (Lm/T_r) i - (1/T_r - j omega_r) lam [Wb/s].
  void flux_derivative(const double* x, double dlam[2]) const;
  // (3): T_e = 3/2 p_p (Lm/Lr) (lam_alpha i_beta - lam_beta i_alpha) [N m].
  double torque(const double* x) const;
  // Stator plus rotor copper loss 3/2 (Rs |i|^2 + Rr |i_r|^2) [W].
  double copper_loss(const double* x, double rs) const;
  // Stored magnetic energy 3/4 (psi_s . i + lam . i_r) [J].
  double magnetic_energy(const double* x) const;

  // At a frozen rotor speed omega_r [rad/s electrical] the electrical part is linear in
  // z = [i; lam] (complex, stationary frame): p z = A z + [v / L_sigma; 0], eqs. (1s), (2s), with
  //   A = [[a1, n (1/T_r - j omega_r)], [Lm/T_r, -(1/T_r - j omega_r)]],  a1 = -(rs/L_sigma + r_r).
  // rs is the resistance in series with the stator voltage (the machine's Rs plus the inverter's
  // slope resistance). A linear extension of the machine (iron loss, temperature-dependent
  // resistances) extends this model; a nonlinear one (main-flux saturation) reports
  // linear() == false, and the plant integrates it with CVODE.
  static constexpr int kElectricalStates = 2;
  bool linear() const { return true; }
  void electrical_matrix(double omega_r, double rs, std::complex<double> a[2][2]) const;
  // dA / d omega_r [1/rad]: the rotor-speed terms of A.
  void speed_derivative_of_matrix(std::complex<double> d[2][2]) const;
  double voltage_gain() const { return voltage_gain_; }  // 1/L_sigma: p i = ... + v / L_sigma
  // (3) and its rate for the complex electrical state z and its derivative dz.
  double torque(const std::complex<double> z[2]) const;
  double torque_rate(const std::complex<double> z[2], const std::complex<double> dz[2]) const;
  void electrical_state(const double* x, std::complex<double> z[2]) const;
  void set_electrical_state(const std::complex<double> z[2], double* x) const;

  const afo::cfg::MotorParams& params() const { return m_; }
  double l_sigma() const { return l_sigma_; }
  double t_r() const { return t_r_; }
  double n() const { return n_; }
  double pole_pairs() const { return pole_pairs_; }
  // r_r = Lm^2 / (Lr T_r L_sigma) [1/s] (section 1), so a1 = -(Rs/L_sigma + r_r).
  double r_r() const { return r_r_; }
  double a4() const { return a4_; }  // Lm / T_r [H/s]
  double torque_constant() const { return torque_constant_; }  // 3/2 p_p Lm/Lr [N m / (Wb A)]

 private:
  afo::cfg::MotorParams m_;
  RsDrift drift_;
  double l_sigma_, t_r_, n_, pole_pairs_, r_r_, a4_, torque_constant_, voltage_gain_, inv_t_r_;
};

}  // namespace afo::plant
