#ifndef AFODRIVE_ESTIMATOR_RS_ADAPTATION_H
#define AFODRIVE_ESTIMATOR_RS_ADAPTATION_H
// Stator-resistance adaptation from Popov's hyperstability, eq. (35) with the sign corrected
// (math.md section 4), implemented as a PI:
//   eps_R = e_id ihat_ds + e_iq ihat_qs,   Rs_hat = -(K_PR eps_R + K_IR int eps_R dt).
// eps_R is normalised by |i_hat|^2 for a loop gain independent of the load.
//
// Practical rules (math.md section 7): at no load speed and Rs cannot be told apart, and at zero
// stator frequency nothing is observable, so the law integrates only while |i_q| and |omega_e|
// are above thresholds and freezes otherwise; it is several times slower than the speed
// adaptation; Rs_hat is clamped to a physical range; it is switched on and off at run time.
#include "numeric/complex.h"

namespace afo {
namespace est {

template <typename T>
struct RsAdaptationParams {
  T kp;              // [pu ohm per pu eps_R]
  T ki_step;         // K_IR h
  T rs_min;          // clamp [pu]
  T rs_max;
  T min_torque_current;   // |i_q| threshold [pu]
  T min_stator_frequency; // |omega_e| threshold [pu]
  T min_current_sq;       // |i_hat|^2 floor for the normalisation
};

template <typename T>
struct RsAdaptationState {
  T integral;   // [pu], starts at the initial belief
  T estimate;   // Rs_hat [pu]
  bool active;  // integrating this step
  bool at_limit;
  RsAdaptationState() : integral(T(0.0f)), estimate(T(0.0f)), active(false), at_limit(false) {}
};

template <typename T>
inline void rs_adaptation_reset(RsAdaptationState<T>& s, T rs_initial) {
  s.integral = rs_initial;
  s.estimate = rs_initial;
  s.active = false;
  s.at_limit = false;
}

template <typename T>
inline void rs_adaptation_step(const RsAdaptationParams<T>& p, RsAdaptationState<T>& s,
                               const num::Complex<T>& e, const num::Complex<T>& i_hat, bool enabled,
                               T torque_current, T stator_frequency) {
  s.active = enabled && num::abs(torque_current) > p.min_torque_current &&
             num::abs(stator_frequency) > p.min_stator_frequency;
  if (!s.active) {
    s.estimate = s.integral;  // frozen: no proportional kick from an unidentifiable error
    return;
  }
  const T eps_r = num::div(num::dot(e, i_hat), num::max_of(num::norm2(i_hat), p.min_current_sq));
  s.integral = num::clamp(s.integral - p.ki_step * eps_r, p.rs_min, p.rs_max);
  s.estimate = num::clamp(s.integral - p.kp * eps_r, p.rs_min, p.rs_max);
  s.at_limit = !(s.integral > p.rs_min) || !(s.integral < p.rs_max);
}

}  // namespace est
}  // namespace afo

#endif
