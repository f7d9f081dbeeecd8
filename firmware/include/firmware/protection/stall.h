#ifndef AFODRIVE_FIRMWARE_PROTECTION_STALL_H
#define AFODRIVE_FIRMWARE_PROTECTION_STALL_H
//  11  stall   the speed loop at its torque limit, the speed far from the reference
//              (protection.stall_speed_error) and not moving towards it (filtered acceleration
//              below stall_min_accel), for stall_time (docs/reliability.md, section 1). An
//              accelerating drive is not stalled. This also catches an estimator that has lost
//              the rotor while its own signals stay consistent (a demagnetised machine driven away
//              by an overhauling load looks like an R-L load to the observer).
// Runs once per speed-loop step, after the speed PI.
#include "firmware/protection/trip.h"
#include "numeric/scalar.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveParams;

namespace protection {

// t_lo, t_hi: the torque limits the speed PI ran with. Returns true if it tripped.
template <typename T>
inline bool stall_check(const DriveParams<T>& p, DriveState<T>& s, T t_lo, T t_hi) {
  const T zero = T(0.0f);
  const T accel = s.omega_r - s.stall_last_speed;  // per speed-loop step [pu]
  s.stall_last_speed = s.omega_r;
  s.stall_accel = s.stall_accel + p.stall_filter * (accel - s.stall_accel);
  const T error = s.speed.speed_ref_limited - s.omega_r;
  const bool at_limit = !(s.torque_ref < t_hi * T(0.98f)) || !(s.torque_ref > t_lo * T(0.98f));
  const bool towards = (error > zero && s.stall_accel > p.stall_min_accel) ||
                       (error < zero && s.stall_accel < -p.stall_min_accel);
  s.stall_count = at_limit && num::abs(error) > p.stall_speed_error && !towards ? s.stall_count + 1 : 0;
  if (!(s.stall_count > p.stall_steps)) return false;
  trip(s, kFaultStall);
  return true;
}

}  // namespace protection
}  // namespace fw
}  // namespace afo

#endif
