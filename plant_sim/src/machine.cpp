#include "machine.h"

#include <algorithm>
#include <cmath>

#include "state.h"

namespace afo::plant {
namespace {

// (3) without its constant: lam_alpha i_beta - lam_beta i_alpha = Im(conj(lam) i).
double flux_current_cross(double lam_alpha, double lam_beta, double i_alpha, double i_beta) {
  return lam_alpha * i_beta - lam_beta * i_alpha;
}

Machine::Form form_of(const afo::cfg::MotorParams& m) {
  if (m.iron_loss && m.iron_loss->r_fe > 0.0) return Machine::Form::iron_loss;
  if (m.saturation) return Machine::Form::saturated;
  return Machine::Form::ideal;
}

// s I + (d - s) u u^T for the unit vector u: d along u, s across it.
void along_and_across(const double u[2], double d, double s, double out[2][2]) {
  out[0][0] = s + (d - s) * u[0] * u[0];
  out[1][1] = s + (d - s) * u[1] * u[1];
  out[0][1] = out[1][0] = (d - s) * u[0] * u[1];
}

}  // namespace

void StatorInductance::gain(const double v[2], double out[2]) const {
  if (!matrix) {
    out[0] = v[0] / l;
    out[1] = v[1] / l;
    return;
  }
  out[0] = inv[0][0] * v[0] + inv[0][1] * v[1];
  out[1] = inv[1][0] * v[0] + inv[1][1] * v[1];
}

void StatorInductance::times(const double v[2], double out[2]) const {
  if (!matrix) {
    out[0] = l * v[0];
    out[1] = l * v[1];
    return;
  }
  out[0] = m[0][0] * v[0] + m[0][1] * v[1];
  out[1] = m[1][0] * v[0] + m[1][1] * v[1];
}

Machine::Machine(const afo::cfg::MotorParams& motor, const RsDrift& drift)
    : m_(motor),
      drift_(drift),
      form_(form_of(motor)),
      branch_(motor),
      rs_(motor.rs),
      rr_(motor.rr),
      l_sigma_(motor.l_sigma()),
      t_r_(motor.t_r()),
      n_(motor.n()),
      pole_pairs_(motor.pole_pairs),
      r_r_(motor.lm * motor.lm / (motor.lr * t_r_ * l_sigma_)),
      a4_(motor.lm / t_r_),
      torque_constant_(1.5 * pole_pairs_ * (motor.lm / motor.lr)),
      voltage_gain_(1.0 / l_sigma_),
      inv_t_r_(1.0 / t_r_),
      lls_(motor.ls - motor.lm),
      llr_(motor.lr - motor.lm),
      r_fe_(motor.iron_loss ? motor.iron_loss->r_fe : 0.0) {}

void Machine::set_rotor_coefficients() {
  t_r_ = m_.lr / rr_;
  r_r_ = m_.lm * m_.lm / (m_.lr * t_r_ * l_sigma_);
  a4_ = m_.lm / t_r_;
  inv_t_r_ = 1.0 / t_r_;
}

void Machine::set_winding_temperature(double stator, double rotor) {
  if (!m_.thermal) return;
  rs_ = m_.rs_at(stator);
  const double rr = m_.rr_at(rotor);
  if (rr != rr_) {
    rr_ = rr;
    set_rotor_coefficients();
  }
}

double Machine::rs_at(double t, double segment_mid) const {
  if (drift_.rel == 0.0) return rs_;
  double r;
  if (drift_.t1 <= drift_.t0) r = (segment_mid >= drift_.t0) ? 1.0 : 0.0;
  else r = std::clamp((t - drift_.t0) / (drift_.t1 - drift_.t0), 0.0, 1.0);
  return rs_ * (1.0 + drift_.rel * r);
}

// --- the saturated and iron-loss forms ----------------------------------------------------------

void Machine::branch(const double* x, Branch& b) const {
  const double key[6] = {x[kIAlpha], x[kIBeta], x[kLamAlpha], x[kLamBeta],
                         form_ == Form::iron_loss ? x[kPsiMAlpha] : 0.0, form_ == Form::iron_loss ? x[kPsiMBeta] : 0.0};
  if (cached_ && std::equal(key, key + 6, cached_x_)) {
    b = cached_branch_;
    return;
  }
  solve_branch(x, b);
  std::copy(key, key + 6, cached_x_);
  cached_branch_ = b;
  cached_ = true;
}

void Machine::solve_branch(const double* x, Branch& b) const {
  if (form_ == Form::iron_loss) {  // psi_m is a state; i_m from the curve
    b.psi[0] = x[kPsiMAlpha];
    b.psi[1] = x[kPsiMBeta];
    const double psi = std::hypot(b.psi[0], b.psi[1]);
    const double scale = psi > 0.0 ? branch_.current(psi) / psi : 1.0 / branch_.lm_at_origin();
    b.im[0] = scale * b.psi[0];
    b.im[1] = scale * b.psi[1];
  } else {  // psi_m algebraic: along w = i_s + lam / Llr, i_m + psi_m / Llr = w
    const double w[2] = {x[kIAlpha] + x[kLamAlpha] / llr_, x[kIBeta] + x[kLamBeta] / llr_};
    const double wn = std::hypot(w[0], w[1]);
    double psi = 0.0, im = 0.0;
    branch_.solve_with_leakage(wn, llr_, psi, im, b.l_incremental);
    const double u[2] = {wn > 0.0 ? w[0] / wn : 1.0, wn > 0.0 ? w[1] / wn : 0.0};
    b.psi[0] = psi * u[0];
    b.psi[1] = psi * u[1];
    b.im[0] = im * u[0];
    b.im[1] = im * u[1];
    b.l_static = im > 0.0 ? psi / im : branch_.lm_at_origin();
  }
  b.ir[0] = (x[kLamAlpha] - b.psi[0]) / llr_;
  b.ir[1] = (x[kLamBeta] - b.psi[1]) / llr_;
}

// (2s) in the rotor current: p lam = -Rr i_r + j omega_r lam.
void Machine::rotor_flux_derivative(const double* x, const double ir[2], double dlam[2]) const {
  const double omega_r = pole_pairs_ * x[kOmegaM];
  dlam[0] = -rr_ * ir[0] - omega_r * x[kLamBeta];
  dlam[1] = -rr_ * ir[1] + omega_r * x[kLamAlpha];
}

// e = R_fe (i_s + i_r - i_m): the current of the core-loss resistance times R_fe.
void Machine::air_gap_voltage(const double* x, const Branch& b, double e[2]) const {
  e[0] = r_fe_ * (x[kIAlpha] + b.ir[0] - b.im[0]);
  e[1] = r_fe_ * (x[kIBeta] + b.ir[1] - b.im[1]);
}

// --- the equations ------------------------------------------------------------------------------

void Machine::free_current_derivative(const double* x, double rs, double f[2]) const {
  if (form_ == Form::ideal) {
    const double omega_r = pole_pairs_ * x[kOmegaM];
    const double a1 = -(rs / l_sigma_ + r_r_);
    const double ca = x[kLamAlpha] / t_r_ + omega_r * x[kLamBeta];  // (1/T_r - j omega_r) lam
    const double cb = x[kLamBeta] / t_r_ - omega_r * x[kLamAlpha];
    f[0] = a1 * x[kIAlpha] + n_ * ca;
    f[1] = a1 * x[kIBeta] + n_ * cb;
    return;
  }
  Branch b;
  branch(x, b);
  if (form_ == Form::iron_loss) {  // Lls p i_s = v - Rs i_s - e
    double e[2];
    air_gap_voltage(x, b, e);
    f[0] = (-rs * x[kIAlpha] - e[0]) / lls_;
    f[1] = (-rs * x[kIBeta] - e[1]) / lls_;
    return;
  }
  // Saturated: p psi_s = v - Rs i_s, psi_s = Lls i_s + psi_m, p psi_m = L_md p i_m with
  // p i_m = p i_s + (p lam - p psi_m) / Llr, so (Lls + K) p i_s = v - Rs i_s - K p lam / Llr,
  // K = (L_md^-1 + 1/Llr)^-1 (along psi_m with the incremental, across with the static Lm).
  double dlam[2];
  rotor_flux_derivative(x, b.ir, dlam);
  const StatorInductance l = stator_inductance(x);
  const double wn = std::hypot(b.psi[0], b.psi[1]);
  const double u[2] = {wn > 0.0 ? b.psi[0] / wn : 1.0, wn > 0.0 ? b.psi[1] / wn : 0.0};
  const double k_along = 1.0 / (1.0 / b.l_incremental + 1.0 / llr_), k_across = 1.0 / (1.0 / b.l_static + 1.0 / llr_);
  double k[2][2];
  along_and_across(u, k_along, k_across, k);
  const double r[2] = {-rs * x[kIAlpha] - (k[0][0] * dlam[0] + k[0][1] * dlam[1]) / llr_,
                       -rs * x[kIBeta] - (k[1][0] * dlam[0] + k[1][1] * dlam[1]) / llr_};
  l.gain(r, f);
}

StatorInductance Machine::stator_inductance(const double* x) const {
  StatorInductance l;
  if (form_ == Form::ideal) {
    l.l = l_sigma_;
    return l;
  }
  if (form_ == Form::iron_loss) {
    l.l = lls_;
    return l;
  }
  Branch b;
  branch(x, b);
  const double wn = std::hypot(b.psi[0], b.psi[1]);
  const double u[2] = {wn > 0.0 ? b.psi[0] / wn : 1.0, wn > 0.0 ? b.psi[1] / wn : 0.0};
  const double l_along = lls_ + 1.0 / (1.0 / b.l_incremental + 1.0 / llr_);
  const double l_across = lls_ + 1.0 / (1.0 / b.l_static + 1.0 / llr_);
  l.matrix = true;
  l.l = 0.5 * (l_along + l_across);
  along_and_across(u, l_along, l_across, l.m);
  along_and_across(u, 1.0 / l_along, 1.0 / l_across, l.inv);
  return l;
}

void Machine::flux_derivative(const double* x, double dlam[2]) const {
  if (form_ != Form::ideal) {
    Branch b;
    branch(x, b);
    rotor_flux_derivative(x, b.ir, dlam);
    return;
  }
  const double omega_r = pole_pairs_ * x[kOmegaM];
  dlam[0] = a4_ * x[kIAlpha] - (x[kLamAlpha] / t_r_ + omega_r * x[kLamBeta]);
  dlam[1] = a4_ * x[kIBeta] - (x[kLamBeta] / t_r_ - omega_r * x[kLamAlpha]);
}

void Machine::magnetising_derivative(const double* x, double dpsi[2]) const {
  if (form_ != Form::iron_loss) {
    dpsi[0] = dpsi[1] = 0.0;
    return;
  }
  Branch b;
  branch(x, b);
  air_gap_voltage(x, b, dpsi);
}

double Machine::torque(const double* x) const {
  if (form_ != Form::ideal) {
    Branch b;
    branch(x, b);
    return 1.5 * pole_pairs_ * (b.ir[0] * x[kLamBeta] - b.ir[1] * x[kLamAlpha]);
  }
  return torque_constant_ * flux_current_cross(x[kLamAlpha], x[kLamBeta], x[kIAlpha], x[kIBeta]);
}

double Machine::copper_loss(const double* x, double rs) const {
  double ira, irb;
  if (form_ != Form::ideal) {
    Branch b;
    branch(x, b);
    ira = b.ir[0];
    irb = b.ir[1];
  } else {
    ira = (x[kLamAlpha] - m_.lm * x[kIAlpha]) / m_.lr;
    irb = (x[kLamBeta] - m_.lm * x[kIBeta]) / m_.lr;
  }
  return 1.5 * (rs * (x[kIAlpha] * x[kIAlpha] + x[kIBeta] * x[kIBeta]) + rr_ * (ira * ira + irb * irb));
}

double Machine::iron_loss(const double* x) const {
  if (form_ != Form::iron_loss) return 0.0;
  Branch b;
  branch(x, b);
  double e[2];
  air_gap_voltage(x, b, e);
  return 1.5 * (e[0] * e[0] + e[1] * e[1]) / r_fe_;
}

double Machine::magnetic_energy(const double* x) const {
  if (form_ != Form::ideal) {
    Branch b;
    branch(x, b);
    const double is2 = x[kIAlpha] * x[kIAlpha] + x[kIBeta] * x[kIBeta];
    const double ir2 = b.ir[0] * b.ir[0] + b.ir[1] * b.ir[1];
    return 0.75 * (lls_ * is2 + llr_ * ir2) + 1.5 * branch_.energy(std::hypot(b.psi[0], b.psi[1]));
  }
  const double ira = (x[kLamAlpha] - m_.lm * x[kIAlpha]) / m_.lr, irb = (x[kLamBeta] - m_.lm * x[kIBeta]) / m_.lr;
  const double psa = m_.ls * x[kIAlpha] + m_.lm * ira, psb = m_.ls * x[kIBeta] + m_.lm * irb;
  return 0.75 * (psa * x[kIAlpha] + psb * x[kIBeta] + x[kLamAlpha] * ira + x[kLamBeta] * irb);
}

void Machine::set_consistent_magnetising_flux(double* x) const {
  if (form_ != Form::iron_loss) return;
  const double w[2] = {x[kIAlpha] + x[kLamAlpha] / llr_, x[kIBeta] + x[kLamBeta] / llr_};
  const double wn = std::hypot(w[0], w[1]);
  double psi = 0.0, im = 0.0, l_inc = 0.0;
  branch_.solve_with_leakage(wn, llr_, psi, im, l_inc);
  x[kPsiMAlpha] = wn > 0.0 ? psi * w[0] / wn : 0.0;
  x[kPsiMBeta] = wn > 0.0 ? psi * w[1] / wn : 0.0;
}

// --- the ideal form's linear model (the exact method) ---------------------------------------------

double Machine::torque(const std::complex<double> z[2]) const {
  return torque_constant_ * flux_current_cross(z[1].real(), z[1].imag(), z[0].real(), z[0].imag());
}

double Machine::torque_rate(const std::complex<double> z[2], const std::complex<double> dz[2]) const {
  return torque_constant_ * (flux_current_cross(dz[1].real(), dz[1].imag(), z[0].real(), z[0].imag()) +
                             flux_current_cross(z[1].real(), z[1].imag(), dz[0].real(), dz[0].imag()));
}

void Machine::electrical_matrix(double omega_r, double rs, std::complex<double> a[2][2]) const {
  const std::complex<double> rotor(inv_t_r_, -omega_r);  // 1/T_r - j omega_r
  a[0][0] = -(rs * voltage_gain_ + r_r_);
  a[0][1] = n_ * rotor;
  a[1][0] = a4_;
  a[1][1] = -rotor;
}

void Machine::speed_derivative_of_matrix(std::complex<double> d[2][2]) const {
  const std::complex<double> j(0.0, 1.0);
  d[0][0] = 0.0;
  d[0][1] = -j * n_;
  d[1][0] = 0.0;
  d[1][1] = j;
}

void Machine::electrical_state(const double* x, std::complex<double> z[2]) const {
  z[0] = {x[kIAlpha], x[kIBeta]};
  z[1] = {x[kLamAlpha], x[kLamBeta]};
}

void Machine::set_electrical_state(const std::complex<double> z[2], double* x) const {
  x[kIAlpha] = z[0].real();
  x[kIBeta] = z[0].imag();
  x[kLamAlpha] = z[1].real();
  x[kLamBeta] = z[1].imag();
}

}  // namespace afo::plant
