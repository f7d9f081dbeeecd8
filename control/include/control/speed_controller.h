#ifndef AFODRIVE_CONTROL_SPEED_CONTROLLER_H
#define AFODRIVE_CONTROL_SPEED_CONTROLLER_H
// Speed PI producing the torque reference. Design (docs/equations.md): for the mechanics
// J d omega_m/dt = T_e - T_L, a PI  T* = kp e + ki int e  gives the characteristic polynomial
// J s^2 + kp s + ki; a double pole at -alpha_s gives kp = 2 alpha_s J, ki = alpha_s^2 J.
// Signals in per unit (torque of T_b = 1.5 p_p psi_b I_b, speed of omega_b electrical).
#include "control/pi_controller.h"

namespace afo {
namespace ctl {

//
// Low-speed schedule: below low_speed_limit the gains are those of a faster double pole
// (pi_low_speed), blended linearly into `pi` over low_speed_blend. The sensorless drive needs the
// faster loop near zero speed: there an observer Rs error leaves a non-zero current error at
// equilibrium, the observer gain's speed dependence feeds it back, and with a slow speed loop the
// equilibrium becomes unstable from a few per cent of Rs error (docs/results.md, Fig. 11). At high
// speed in field weakening the fast loop asks for torque steps the voltage margin cannot give, so
// the design bandwidth is kept there. The integral is held in torque units (pi_controller.h), so
// changing the gains moves no output.
template <typename T>
struct SpeedControllerParams {
  PiGains<T> pi;            // per unit, ki_step includes the speed-loop period
  PiGains<T> pi_low_speed;  // the same at low speed
  bool scheduled;           // pi_low_speed in use
  T low_speed_limit;        // [pu mechanical speed]
  T low_speed_blend;        // [pu mechanical speed], > 0
  T max_accel_step;         // reference slew limit per speed-loop step [pu speed], 0 = none
};

// The gains at speed magnitude x [pu]: pi_low_speed up to low_speed_limit, pi beyond the blend.
template <typename T>
inline PiGains<T> speed_gains(const SpeedControllerParams<T>& p, T x) {
  if (!p.scheduled) return p.pi;
  const T w = num::div(x - p.low_speed_limit, p.low_speed_blend);
  if (!(w < T(1.0f))) return p.pi;  // exactly the design gains above the blend
  if (!(w > T(0.0f))) return p.pi_low_speed;
  PiGains<T> g;
  g.kp = p.pi_low_speed.kp + w * (p.pi.kp - p.pi_low_speed.kp);
  g.ki_step = p.pi_low_speed.ki_step + w * (p.pi.ki_step - p.pi_low_speed.ki_step);
  return g;
}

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
  const PiGains<T> g = speed_gains(p, num::max_of(num::abs(s.speed_ref_limited), num::abs(speed)));
  return pi_step(g, s.pi, s.speed_ref_limited - speed, torque_lo, torque_hi, saturated);
}

}  // namespace ctl
}  // namespace afo

#endif
