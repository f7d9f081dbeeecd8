#ifndef AFODRIVE_CONTROL_ENCODER_SPEED_H
#define AFODRIVE_CONTROL_ENCODER_SPEED_H
// Rotor angle and speed from a quadrature encoder: a second-order tracking loop (PLL) on the
// counted angle, so speed is smooth at low speed where a count difference per period would be
// quantised to 2 pi / (CPR h) (15 rad/s for 4096 counts at 10 kHz).
//   theta_hat += w_hat + kp e,   w_hat += ki e,   e = wrap(theta - theta_hat)
// w_hat is the mechanical angle per step; kp = 2 alpha h, ki = (alpha h)^2 (critically damped at
// bandwidth alpha). Per-step units keep every number small for the fixed-point build.
#include <stdint.h>

#include "numeric/scalar.h"

namespace afo {
namespace ctl {

template <typename T>
struct EncoderSpeedParams {
  T rad_per_count;  // mechanical angle per count [rad]
  T kp;             // 2 alpha h
  T ki;             // (alpha h)^2
  T step_to_speed;  // p_p / (omega_b h): mechanical angle per step -> electrical speed [pu]
  int16_t pole_pairs;
};

template <typename T>
struct EncoderSpeedState {
  uint32_t last_count;
  bool initialised;
  T theta;      // counted angle, wrapped [rad mech]
  T theta_hat;  // tracked angle [rad mech]
  T w_hat;      // tracked angle per step [rad mech]
  EncoderSpeedState() : last_count(0), initialised(false), theta(T(0.0f)), theta_hat(T(0.0f)), w_hat(T(0.0f)) {}
};

template <typename T>
inline void encoder_speed_update(const EncoderSpeedParams<T>& p, EncoderSpeedState<T>& s, uint32_t count) {
  if (!s.initialised) {
    s.last_count = count;
    s.initialised = true;
  }
  const int32_t delta = static_cast<int32_t>(count - s.last_count);
  s.last_count = count;
  s.theta = num::wrap_pi(s.theta + T(static_cast<float>(delta)) * p.rad_per_count);
  const T e = num::wrap_pi(s.theta - s.theta_hat);
  s.theta_hat = num::wrap_pi(s.theta_hat + s.w_hat + p.kp * e);
  s.w_hat = s.w_hat + p.ki * e;
}

// Electrical speed [pu] and electrical rotor angle [rad].
template <typename T>
inline T encoder_speed_pu(const EncoderSpeedParams<T>& p, const EncoderSpeedState<T>& s) {
  return s.w_hat * p.step_to_speed;
}

}  // namespace ctl
}  // namespace afo

#endif
