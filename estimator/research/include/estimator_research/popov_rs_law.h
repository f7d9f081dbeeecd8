#ifndef AFODRIVE_ESTIMATOR_RESEARCH_POPOV_RS_LAW_H
#define AFODRIVE_ESTIMATOR_RESEARCH_POPOV_RS_LAW_H
// The paper's stator-resistance adaptation from Popov's hyperstability, eq. (35) with the sign
// corrected (docs/equations.md section 5), as a PI on the normalised signal
//   eps_R = (e . i_hat) / |i_hat|^2,   Rs_hat = -(K_PR eps_R + K_IR int eps_R dt),   e = i - i_hat.
// A research option of the host tools: its derivation assumes the flux estimate is right, and with
// a speed error the current error has a component along i_hat too, which in generating operation
// can drive Rs_hat away from the truth (measured: Rs_hat runs to its clamp at zero speed, 20 %
// load, after the estimator has lost its equilibrium). The product uses the decoupled law of
// estimator/rs_adaptation.h, with the same gates and clamp.
#include "estimator/rs_adaptation.h"
#include "numeric/complex.h"

namespace afo {
namespace est {
namespace research {

template <typename T>
struct PopovRsParams {
  T kp;              // K_PR [pu ohm per pu eps_R]
  T ki_step;         // K_IR h
  T min_current_sq;  // |i_hat|^2 floor of the normalisation [pu^2]
};

// One step of eq. (35) with the gates, clamp and PI of `p` (its gains replaced by popov's).
template <typename T>
inline void popov_rs_step(const RsAdaptationParams<T>& p, const PopovRsParams<T>& popov, RsAdaptationState<T>& s,
                          const num::Complex<T>& e, const num::Complex<T>& i_hat, bool enabled, T torque_current,
                          T stator_frequency, T speed_change) {
  RsAdaptationParams<T> q = p;
  q.kp = popov.kp;
  q.ki_step = popov.ki_step;
  T rs_error = T(0.0f);
  if (rs_adaptation_gate(q, s, enabled, torque_current, stator_frequency, speed_change))
    rs_error = -num::div(num::dot(e, i_hat), num::max_of(num::norm2(i_hat), popov.min_current_sq));
  rs_adaptation_apply(q, s, rs_error);
}

}  // namespace research
}  // namespace est
}  // namespace afo

#endif
