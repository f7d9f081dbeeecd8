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
//  - estimator in Q27 (range +-16, resolution 7.5e-9): its signals are per unit and bounded by its
//    own guards (flux below 3 x rated, speed clamped at 1.5 x max speed, |i| below the overcurrent
//    trip, about 3 pu on the paper motor), and its per-step increments are small differences of
//    O(1) numbers, where Q24's resolution (6e-8) biased the low-speed estimate.
//    The largest estimator intermediates are checked per motor by the Q-format validation of the
//    scenario loader.
#include "numeric/fixed.h"

namespace afo {
namespace fw {

enum { kEstimatorQ = 27 };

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
