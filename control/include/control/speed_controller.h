#ifndef AFODRIVE_CONTROL_SPEED_CONTROLLER_H
#define AFODRIVE_CONTROL_SPEED_CONTROLLER_H
// Speed PI producing the torque reference. Design (docs/equations.md): for the mechanics
// J d omega_m/dt = T_e - T_L, a PI  T* = kp e + ki int e  gives the characteristic polynomial
// J s^2 + kp s + ki; a double pole at -alpha_s gives kp = 2 alpha_s J, ki = alpha_s^2 J.
// Signals in per unit (torque of T_b = 1.5 p_p psi_b I_b, speed of omega_b electrical).
#include "control/pi_controller.h"

namespace afo {
namespace ctl {

template <typename T>
struct SpeedControllerParams {
  PiGains<T> pi;      // per unit, ki_step includes the speed-loop period
  T max_accel_step;   // reference slew limit per speed-loop step [pu speed], 0 = none
};

template <typename T>
struct SpeedControllerState {
  PiState<T> pi;
  T speed_ref_limited;
  SpeedControllerState() : speed_ref_limited(T(0.0f)) {}
};

// torque_lo <= 0 <= torque_hi: the torque available in each direction now.
template <typename T>
inline T speed_control(const SpeedControllerParams<T>& p, SpeedControllerState<T>& s, T speed_ref,
                       T speed, T torque_lo, T torque_hi) {
  if (p.max_accel_step > T(0.0f)) {
    const T delta = num::clamp(speed_ref - s.speed_ref_limited, -p.max_accel_step, p.max_accel_step);
    s.speed_ref_limited = s.speed_ref_limited + delta;
  } else {
    s.speed_ref_limited = speed_ref;
  }
  bool saturated = false;
  return pi_step(p.pi, s.pi, s.speed_ref_limited - speed, torque_lo, torque_hi, saturated);
}

}  // namespace ctl
}  // namespace afo

#endif
