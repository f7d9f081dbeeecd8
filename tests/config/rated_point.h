#pragma once
// Steady state of a motor file's machine on a sinusoidal supply at rated voltage and frequency
// (test helper for the zoo's consistency check): the T circuit per phase of the equivalent star
// with rms phasors, the constant lm, the core-loss resistance across the magnetising branch when
// the file has one, and the file's friction and windage taken off the air-gap torque.
#include <cmath>
#include <complex>

#include "config/motor_params.h"

namespace afo::test {

struct OperatingPoint {
  double slip = 0.0;
  double speed = 0.0;           // [rad/s mech]
  double current_rms = 0.0;     // [A] stator (line current of the equivalent star)
  double airgap_torque = 0.0;   // [N m]
  double shaft_torque = 0.0;    // [N m] air-gap torque less friction and windage
  double power_factor = 0.0;    // [-]
  double efficiency = 0.0;      // [-] shaft power / electrical input
  double rotor_flux = 0.0;      // [Wb peak]
  double magnetising_current = 0.0;  // [A peak] through lm
};

inline OperatingPoint steady_state(const cfg::MotorParams& m, double slip) {
  using C = std::complex<double>;
  const double w = 2.0 * 3.14159265358979323846 * m.rated_frequency;
  const double v = m.rated_voltage_ll_rms / std::sqrt(3.0);
  const C z_s(m.rs, w * (m.ls - m.lm));
  C z_m(0.0, w * m.lm);
  if (m.iron_loss) z_m = 1.0 / (1.0 / z_m + 1.0 / m.iron_loss->r_fe);
  const C z_r(m.rr / slip, w * (m.lr - m.lm));
  const C z_p = 1.0 / (1.0 / z_m + 1.0 / z_r);
  const C i_s = v / (z_s + z_p);
  const C e = i_s * z_p;  // air-gap voltage
  const C i_r = e / z_r;
  OperatingPoint p;
  p.slip = slip;
  const double w_sync = w / m.pole_pairs;
  p.speed = (1.0 - slip) * w_sync;
  p.current_rms = std::abs(i_s);
  p.airgap_torque = 3.0 * std::norm(i_r) * m.rr / slip / w_sync;
  p.shaft_torque = p.airgap_torque - m.friction_torque(p.speed);
  const double p_in = 3.0 * (v * std::conj(i_s)).real();
  p.power_factor = p_in / (3.0 * v * p.current_rms);
  p.efficiency = p.shaft_torque * p.speed / p_in;
  // Rotor flux linkage psi_r = Lm i_m + Llr i_r (i_r into the rotor) = E / (j w) - Llr I_r.
  p.rotor_flux = std::sqrt(2.0) * std::abs(e / C(0.0, w) - (m.lr - m.lm) * i_r);
  p.magnetising_current = std::sqrt(2.0) * std::abs(e) / (w * m.lm);
  return p;
}

// The motoring slip below pull-out at which the shaft torque is `torque`; a negative value if
// the machine cannot deliver it.
inline double slip_for_shaft_torque(const cfg::MotorParams& m, double torque) {
  // Pull-out: torque rises with slip up to it; walk up geometrically until it falls.
  double s_hi = 1e-5, t_prev = steady_state(m, s_hi).shaft_torque;
  for (double s = 2e-5; s < 1.0; s *= 1.05) {
    const double t = steady_state(m, s).shaft_torque;
    if (t < t_prev) break;
    s_hi = s;
    t_prev = t;
  }
  if (t_prev < torque) return -1.0;
  double lo = 1e-9, hi = s_hi;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (steady_state(m, mid).shaft_torque < torque ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace afo::test
