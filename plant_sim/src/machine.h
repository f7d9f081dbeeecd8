#pragma once
// The induction machine in the stationary frame, docs/equations.md section 2, eqs. (1s), (2s) and
// (3), in SI, with the real machine's stator resistance Rs(t) (drift) and, when the motor file has
// them, main-flux saturation, iron loss and winding resistances that follow a temperature.
// Coefficients as in section 1. The stator voltage comes from the source (inverter or sine
// supply); the mechanics from mechanics.h.
//
// Three forms, chosen from the motor file:
//  - ideal (no [saturation], no [iron_loss]): states i_s and lam (rotor flux linkage), eqs. (1s),
//    (2s); linear at a given speed, so the exact method applies (electrical_matrix).
//  - saturated ([saturation], no [iron_loss]): the same states; the magnetising flux psi_m and
//    current i_m = i_s + i_r are algebraic, from lam = Llr i_r + psi_m and the curve
//    psi_m(i_m) (magnetising_branch.h). The stator's transient inductance is then a 2x2 matrix:
//    Lls plus the parallel of Llr and the magnetising branch's incremental inductance along psi_m
//    (static across it).
//  - iron_loss ([iron_loss], with or without a curve): R_fe across the magnetising branch makes
//    psi_m a state: the air-gap voltage e = p psi_m = R_fe (i_s + i_r - i_m(psi_m)), p i_s =
//    (v - Rs i_s - e) / Lls, p lam = -Rr i_r + j omega_r lam (plant_sim/README.md, "Model").
// The saturated and iron-loss forms are nonlinear (saturation) or stiff (R_fe / Lls of the order
// of 1e5..1e6 1/s): the exact method advances them by the exponential of their linearisation
// (linearised_step.cpp; linear() == false), not by the Taylor series of linear_segment.h.
#include <complex>

#include "config/motor_params.h"
#include "magnetising_branch.h"

namespace afo::plant {

struct RsDrift {
  double rel = 0.0;  // Rs(t) = Rs (1 + rel r(t)), r rising linearly from 0 at t0 to 1 at t1
  double t0 = 0.0;
  double t1 = 0.0;
};

// The stator's transient inductance: p i = f + L^-1 v. Scalar for the ideal (L_sigma) and the
// iron-loss (Lls) forms; a symmetric matrix for the saturated form.
struct StatorInductance {
  double l = 0.0;          // [H] the scalar, or the mean of the matrix's eigenvalues
  bool matrix = false;
  double m[2][2] = {};     // L [H] (matrix only)
  double inv[2][2] = {};   // L^-1 [1/H] (matrix only)
  // L^-1 v and L v.
  void gain(const double v[2], double out[2]) const;
  void times(const double v[2], double out[2]) const;
};

class Machine {
 public:
  enum class Form { ideal, saturated, iron_loss };

  Machine(const afo::cfg::MotorParams& motor, const RsDrift& drift);

  Form form() const { return form_; }
  bool ideal() const { return form_ == Form::ideal; }
  // The magnetising branch follows a curve psi_m(i_m) (the motor file's [saturation]).
  bool saturates() const { return branch_.saturates(); }

  // Rs(t) [ohm] at the present winding temperature. A drift with t1 <= t0 is a step, taken at the
  // integration segment's midpoint `segment_mid` (so that it never falls inside a segment).
  double rs_at(double t, double segment_mid) const;
  bool rs_drifts() const { return drift_.rel != 0.0; }
  double rr() const { return rr_; }
  // Winding temperatures [deg C]: Rs and Rr by the motor file's [thermal] coefficients
  // (MotorParams::rs_at, rr_at). Held constant between calls (the plant calls it per period).
  void set_winding_temperature(double stator, double rotor);
  bool has_thermal() const { return m_.thermal.has_value(); }

  // p i = f + L^-1 v: f [A/s] is (1s) without its voltage term, a1 i + n (1/T_r - j omega_r) lam
  // for the ideal form. x is the state (state.h).
  void free_current_derivative(const double* x, double rs, double f[2]) const;
  StatorInductance stator_inductance(const double* x) const;
  // (2s): p lam [Wb/s]; for the ideal form (Lm/T_r) i - (1/T_r - j omega_r) lam.
  void flux_derivative(const double* x, double dlam[2]) const;
  // p psi_m = e [V] (iron-loss form only).
  void magnetising_derivative(const double* x, double dpsi[2]) const;
  // (3): T_e = 3/2 p_p Im(conj(i_r) lam) [N m] = 3/2 p_p (Lm/Lr)(lam_alpha i_beta - lam_beta i_alpha)
  // for the ideal form.
  double torque(const double* x) const;
  // Stator plus rotor copper loss 3/2 (Rs |i|^2 + Rr |i_r|^2) [W].
  double copper_loss(const double* x, double rs) const;
  // Core loss 3/2 |e|^2 / R_fe [W] (0 without iron loss).
  double iron_loss(const double* x) const;
  // Stored magnetic energy [J]: 3/4 (Lls |i_s|^2 + Llr |i_r|^2) + 3/2 int_0^|psi_m| i_m dpsi.
  double magnetic_energy(const double* x) const;
  // The iron-loss form's psi_m state set to the flux the branch would carry without R_fe
  // (i_m = i_s + i_r), for a state set from outside (Plant::set_state).
  void set_consistent_magnetising_flux(double* x) const;

  // At a frozen rotor speed omega_r [rad/s electrical] the ideal form's electrical part is linear
  // in z = [i; lam] (complex, stationary frame): p z = A z + [v / L_sigma; 0], eqs. (1s), (2s), with
  //   A = [[a1, n (1/T_r - j omega_r)], [Lm/T_r, -(1/T_r - j omega_r)]],  a1 = -(rs/L_sigma + r_r).
  // rs is the resistance in series with the stator voltage (the machine's Rs plus the inverter's
  // slope resistance).
  static constexpr int kElectricalStates = 2;
  bool linear() const { return form_ == Form::ideal; }
  void electrical_matrix(double omega_r, double rs, std::complex<double> a[2][2]) const;
  // dA / d omega_r [1/rad]: the rotor-speed terms of A.
  void speed_derivative_of_matrix(std::complex<double> d[2][2]) const;
  double voltage_gain() const { return voltage_gain_; }  // 1/L_sigma: p i = ... + v / L_sigma
  // (3) and its rate for the complex electrical state z and its derivative dz (ideal form).
  double torque(const std::complex<double> z[2]) const;
  double torque_rate(const std::complex<double> z[2], const std::complex<double> dz[2]) const;
  void electrical_state(const double* x, std::complex<double> z[2]) const;
  void set_electrical_state(const std::complex<double> z[2], double* x) const;

  double l_sigma() const { return l_sigma_; }
  double llr() const { return llr_; }  // rotor leakage inductance [H]
  double pole_pairs() const { return pole_pairs_; }

 private:
  // The magnetising branch at state x (saturated and iron-loss forms): psi_m, i_m, i_r.
  struct Branch {
    double psi[2], im[2], ir[2];
    double l_static = 0.0, l_incremental = 0.0;  // [H] at |i_m| (saturated form)
  };
  void branch(const double* x, Branch& b) const;
  void solve_branch(const double* x, Branch& b) const;
  // The last state's branch: one right-hand side asks for it several times (a root solve for
  // the saturated form).
  mutable double cached_x_[6] = {};
  mutable bool cached_ = false;
  mutable Branch cached_branch_{};
  void rotor_flux_derivative(const double* x, const double ir[2], double dlam[2]) const;
  void air_gap_voltage(const double* x, const Branch& b, double e[2]) const;
  void set_rotor_coefficients();

  afo::cfg::MotorParams m_;
  RsDrift drift_;
  Form form_;
  MagnetisingBranch branch_;
  double rs_, rr_;          // [ohm] at the present winding temperature
  double l_sigma_, t_r_, n_, pole_pairs_;
  double r_r_;              // Lm^2 / (Lr T_r L_sigma) [1/s] (section 1): a1 = -(Rs/L_sigma + r_r)
  double a4_;               // Lm / T_r
  double torque_constant_;  // 3/2 p_p Lm/Lr
  double voltage_gain_;     // 1 / L_sigma
  double inv_t_r_;          // 1 / T_r
  double lls_, llr_;        // leakage inductances [H]
  double r_fe_ = 0.0;       // core-loss resistance [ohm] (iron-loss form)
};

}  // namespace afo::plant
