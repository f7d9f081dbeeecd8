#ifndef AFODRIVE_CONTROL_PI_CONTROLLER_H
#define AFODRIVE_CONTROL_PI_CONTROLLER_H
// Discrete PI controller, integrator by forward Euler, with conditional-integration anti-windup:
// the integrator only moves towards the inside of the output limits, so it never winds up while
// the output saturates and comes out of saturation without overshoot from a stale integral.
#include "numeric/scalar.h"

namespace afo {
namespace ctl {

template <typename T>
struct PiGains {
  T kp;          // proportional gain [output per input]
  T ki_step;     // integral gain times the sample period [output per input per step]
};

template <typename T>
struct PiState {
  T integral;
  PiState() : integral(T(0.0f)) {}
};

// Returns the limited output; `saturated` reports whether the limit was hit.
template <typename T>
inline T pi_step(const PiGains<T>& g, PiState<T>& s, T error, T lo, T hi, bool& saturated) {
  const T unlimited = g.kp * error + s.integral;
  const T out = num::clamp(unlimited, lo, hi);
  saturated = !(out == unlimited);
  const T increment = g.ki_step * error;
  const bool pushes_out = (unlimited > hi && increment > T(0.0f)) || (unlimited < lo && increment < T(0.0f));
  if (!pushes_out) s.integral = num::clamp(s.integral + increment, lo, hi);
  return out;
}

}  // namespace ctl
}  // namespace afo

#endif
