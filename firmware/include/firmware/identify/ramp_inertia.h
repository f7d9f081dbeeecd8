#ifndef AFODRIVE_FIRMWARE_IDENTIFY_RAMP_INERTIA_H
#define AFODRIVE_FIRMWARE_IDENTIFY_RAMP_INERTIA_H
// The inertia from the no-load test's two frequency ramps (docs/equations.md 13.4): the air-gap
// torque (3/2) p (P - Rs |i|^2) / omega while the frame accelerates and while it brakes, at the
// same current and the same stator frequencies; their difference is 2 J a_m, friction, the
// stator loss and the inverter's loss cancelling. Float; accumulated per ISR period.
#include "firmware/identify/identify_state.h"
#include "firmware/per_unit.h"

namespace afo {
namespace fw {
namespace identify {

// One period of a ramp (ramp 0 up, 1 down), pu: the measured current i and the commanded voltage
// v in the frame turning at omega (pu > 0); x = omega T / 2 [rad]. The applied voltage is v
// e^{-j 3x} (the modulator's delay, 13.2): P = Re(v i*) + 3x Im(v i*) to first order.
inline void ramp_accumulate(IdentifyState& id, int16_t ramp, float omega, float x, float rs, float i_d, float i_q,
                            float v_d, float v_q) {
  if (!(omega >= kRampBandFrom * id.nl_omega_test) || !(omega <= kRampBandTo * id.nl_omega_test)) return;
  const float p_in = v_d * i_d + v_q * i_q + 3.0f * x * (v_q * i_d - v_d * i_q);
  id.ramp_sum[ramp] += (p_in - rs * (i_d * i_d + i_q * i_q)) / omega;
  ++id.ramp_count[ramp];
}

// The ramps' mean air-gap torques [N m] and J = (T_up - T_down) / (2 a_m), a_m = omega_test /
// (p t_ramp) [rad/s^2 mechanical]. Leaves the inertia 0 if a ramp has no samples or J <= 0.
inline void fit_ramp_inertia(IdentifyState& id, const PerUnitBase& b, float ramp_time, float pole_pairs) {
  IdentifyResult& r = id.result;
  if (id.ramp_count[0] < 1 || id.ramp_count[1] < 1 || !(ramp_time > 0.0f) || !(pole_pairs > 0.0f)) return;
  for (int16_t k = 0; k < 2; ++k) r.ramp_torque[k] = id.ramp_sum[k] / static_cast<float>(id.ramp_count[k]) * b.torque;
  const float a_m = id.nl_omega_test * b.speed / (pole_pairs * ramp_time);
  const float j = (r.ramp_torque[0] - r.ramp_torque[1]) / (2.0f * a_m);
  r.inertia = j > 0.0f && j < 1.0e6f ? j : 0.0f;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
