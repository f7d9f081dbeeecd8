#ifndef AFODRIVE_FIRMWARE_SCALAR_GROUPS_H
#define AFODRIVE_FIRMWARE_SCALAR_GROUPS_H
// The scalar type of each signal group of the ISR step. `Drive<T>` is instantiated with the
// control group's type T (field angle, current and speed controllers, modulator, protection); the
// estimator (observer states, adaptation laws) runs in EstimatorScalar<T>::type. The firmware
// converts at the one boundary between them (detail::control_step in drive.h: observer inputs
// in, speed estimate out) with num::convert.
//
// Float build: one type. Fixed-point build (docs/firmware.md, "Q per signal group"):
//  - control in Q24 (range +-128): it needs the range, e.g. (omega_e L_s)^2 in the voltage-ellipse
//    quadratic, the encoder's step-to-speed factor 64, counts and time constants over the step;
//  - estimator in Q26 (range +-32, resolution 1.5e-8): its signals are per unit and bounded by its
//    own guards (flux below 3 x rated, speed clamped at 1.5 x max speed, |i| below the overcurrent
//    trip, about 3 pu on the paper motor), and its per-step increments are small differences of
//    O(1) numbers, where Q24's resolution (6e-8) biased the low-speed estimate.
//    Its largest coefficient is set by the motor: the rotor time constant over 128 steps,
//    T_r / (128 h), 3.2 on the paper motor and 31.8 on motors/modelica_18p5kw.toml (T_r = 0.41 s)
//    at 10 kHz, which Q27 (+-16) could not hold for the three zoo motors above 7.5 kW. The
//    build may choose another Q for its motor (-DAFO_ESTIMATOR_Q=27 for T_r < 0.2 s at 10 kHz:
//    twice the resolution); the scenario loader's Q-format check (hal_host/fixed_point_check.h)
//    names the quantity that does not fit and the key that sets it.
#include "numeric/fixed.h"

#ifndef AFO_ESTIMATOR_Q
#define AFO_ESTIMATOR_Q 26
#endif

namespace afo {
namespace fw {

enum { kEstimatorQ = AFO_ESTIMATOR_Q };

template <typename T>
struct EstimatorScalar {
  typedef T type;
};

template <>
struct EstimatorScalar<num::Fixed<24> > {
  typedef num::Fixed<kEstimatorQ> type;
};

}  // namespace fw
}  // namespace afo

#endif
