#ifndef AFODRIVE_CONTROL_CURRENT_CONTROLLER_H
#define AFODRIVE_CONTROL_CURRENT_CONTROLLER_H
// Synchronous-frame current controller: two PIs on i_d and i_q with cross-coupling decoupling
// and back-EMF feedforward, limited to the inverter's voltage circle with anti-windup.
//
// Design (docs/control.md): internal-model control of the stator transient circuit
// L_sigma di/dt = v - R_sigma i - (coupling), R_sigma = Rs + Rr (Lm/Lr)^2, at bandwidth alpha_c:
//   kp = alpha_c L_sigma,  ki = alpha_c R_sigma.
// The coupling terms of the machine in the field frame (math.md section 3, written for the stator
// equation) are  -omega_e L_sigma i_q  on d and  +omega_e L_sigma i_d + omega_e (Lm/Lr) lam_r  on q;
// the controller adds the same terms so that each axis sees only L_sigma s + R_sigma.
#include "control/pi_controller.h"
#include "numeric/complex.h"

namespace afo {
namespace ctl {

template <typename T>
struct CurrentControllerParams {
  PiGains<T> pi;     // per unit
  T x_sigma;         // omega_b L_sigma I_b / V_b: leakage reactance per unit of electrical speed
  T lm_over_lr;      // back-EMF per unit: omega_e' (Lm/Lr) lam'
};

template <typename T>
struct CurrentControllerState {
  PiState<T> d;
  PiState<T> q;
};

// omega_e in per unit of omega_b; v_max: radius of the available voltage circle [pu].
template <typename T>
inline num::Complex<T> current_control(const CurrentControllerParams<T>& p, CurrentControllerState<T>& s,
                                       const num::Complex<T>& i_ref, const num::Complex<T>& i_dq,
                                       T omega_e, T lam_r, T v_max, bool& saturated) {
  const T ff_d = -omega_e * p.x_sigma * i_ref.im;
  const T ff_q = omega_e * (p.x_sigma * i_ref.re + p.lm_over_lr * lam_r);
  // d has priority (it holds the flux); q gets what is left of the voltage circle.
  bool sat_d = false, sat_q = false;
  const T v_d = pi_step(p.pi, s.d, i_ref.re - i_dq.re, -v_max - ff_d, v_max - ff_d, sat_d) + ff_d;
  const T v_d_abs = num::abs(v_d);
  const T v_q_room = v_d_abs < v_max ? num::sqrt(v_max * v_max - v_d * v_d) : T(0.0f);
  const T v_q = pi_step(p.pi, s.q, i_ref.im - i_dq.im, -v_q_room - ff_q, v_q_room - ff_q, sat_q) + ff_q;
  saturated = sat_d || sat_q;
  return num::Complex<T>(v_d, v_q);
}

}  // namespace ctl
}  // namespace afo

#endif
