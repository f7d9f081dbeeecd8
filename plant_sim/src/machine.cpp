#include "machine.h"

#include <algorithm>

#include "state.h"

namespace afo::plant {
namespace {

// (3) without its constant: lam_alpha i_beta - lam_beta i_alpha = Im(conj(lam) i).
double flux_current_cross(double lam_alpha, double lam_beta, double i_alpha, double i_beta) {
  return lam_alpha * i_beta - lam_beta * i_alpha;
}

}  // namespace

Machine::Machine(const afo::cfg::MotorParams& motor, const RsDrift& drift)
    : m_(motor),
      drift_(drift),
      l_sigma_(motor.l_sigma()),
      t_r_(motor.t_r()),
      n_(motor.n()),
      pole_pairs_(motor.pole_pairs),
      r_r_(motor.lm * motor.lm / (motor.lr * t_r_ * l_sigma_)),
      a4_(motor.lm / t_r_),
      torque_constant_(1.5 * pole_pairs_ * (motor.lm / motor.lr)),
      voltage_gain_(1.0 / l_sigma_),
      inv_t_r_(1.0 / t_r_) {}

double Machine::rs_at(double t, double segment_mid) const {
  if (drift_.rel == 0.0) return m_.rs;
  double r;
  if (drift_.t1 <= drift_.t0) r = (segment_mid >= drift_.t0) ? 1.0 : 0.0;
  else r = std::clamp((t - drift_.t0) / (drift_.t1 - drift_.t0), 0.0, 1.0);
  return m_.rs * (1.0 + drift_.rel * r);
}

void Machine::free_current_derivative(const double* x, double rs, double f[2]) const {
  const double omega_r = pole_pairs_ * x[kOmegaM];
  const double a1 = -(rs / l_sigma_ + r_r_);
  const double ca = x[kLamAlpha] / t_r_ + omega_r * x[kLamBeta];  // (1/T_r - j omega_r) lam
  const double cb = x[kLamBeta] / t_r_ - omega_r * x[kLamAlpha];
  f[0] = a1 * x[kIAlpha] + n_ * ca;
  f[1] = a1 * x[kIBeta] + n_ * cb;
}

void Machine::flux_derivative(const double* x, double dlam[2]) const {
  const double omega_r = pole_pairs_ * x[kOmegaM];
  dlam[0] = a4_ * x[kIAlpha] - (x[kLamAlpha] / t_r_ + omega_r * x[kLamBeta]);
  dlam[1] = a4_ * x[kIBeta] - (x[kLamBeta] / t_r_ - omega_r * x[kLamAlpha]);
}

double Machine::torque(const double* x) const {
  return torque_constant_ * flux_current_cross(x[kLamAlpha], x[kLamBeta], x[kIAlpha], x[kIBeta]);
}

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

double Machine::copper_loss(const double* x, double rs) const {
  const double ira = (x[kLamAlpha] - m_.lm * x[kIAlpha]) / m_.lr, irb = (x[kLamBeta] - m_.lm * x[kIBeta]) / m_.lr;
  return 1.5 * (rs * (x[kIAlpha] * x[kIAlpha] + x[kIBeta] * x[kIBeta]) + m_.rr * (ira * ira + irb * irb));
}

double Machine::magnetic_energy(const double* x) const {
  const double ira = (x[kLamAlpha] - m_.lm * x[kIAlpha]) / m_.lr, irb = (x[kLamBeta] - m_.lm * x[kIBeta]) / m_.lr;
  const double psa = m_.ls * x[kIAlpha] + m_.lm * ira, psb = m_.ls * x[kIBeta] + m_.lm * irb;
  return 0.75 * (psa * x[kIAlpha] + psb * x[kIBeta] + x[kLamAlpha] * ira + x[kLamBeta] * irb);
}

}  // namespace afo::plant
