#ifndef AFODRIVE_FIRMWARE_PROTECTION_ESTIMATOR_FAULTS_H
#define AFODRIVE_FIRMWARE_PROTECTION_ESTIMATOR_FAULTS_H
// The estimator's health, after each observer step (docs/reliability.md, section 1). The guards
// themselves are the estimator's (estimator/adaptive_flux_observer.h, observer_step: non-finite
// state, flux beyond its guard, speed at its clamp, a persistently large innovation); here they
// become fault codes 7-10. And:
//  16  Rs at its clamp  the Rs adaptation's integral at rs_min or rs_max (RsAdaptationState::
//                       at_limit, which keeps its value while the adaptation's gates freeze it)
//                       with the adaptation enabled, for more than rs_clamp_time of consecutive
//                       ISRs: the true Rs is outside the clamp, or the estimator is lost.
#include "estimator/adaptive_flux_observer.h"
#include "firmware/protection/trip.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveParams;

namespace protection {

inline FaultCode estimator_fault_code(est::EstimatorFault f) {
  switch (f) {
    case est::kEstimatorNonFinite: return kFaultEstimatorNonFinite;
    case est::kEstimatorFluxOutOfRange: return kFaultEstimatorFlux;
    case est::kEstimatorSpeedOutOfRange: return kFaultEstimatorSpeed;
    case est::kEstimatorDiverged: return kFaultEstimatorDiverged;
    default: return kFaultNone;
  }
}

// Returns true if it tripped.
template <typename T>
inline bool estimator_check(DriveState<T>& s) {
  if (s.observer.fault == est::kEstimatorOk) return false;
  trip(s, estimator_fault_code(s.observer.fault));
  return true;
}

// Returns true if it tripped. adapt_rs: the adaptation is enabled in this ISR.
template <typename T>
inline bool rs_clamp_check(const DriveParams<T>& p, DriveState<T>& s, bool adapt_rs) {
  if (adapt_rs && p.rs_clamp_steps > 0 && s.observer.rs.at_limit) {
    if (++s.rs_clamp_count > p.rs_clamp_steps) {
      trip(s, kFaultRsAtClamp);
      return true;
    }
  } else {
    s.rs_clamp_count = 0;
  }
  return false;
}

}  // namespace protection
}  // namespace fw
}  // namespace afo

#endif
