#ifndef AFODRIVE_FIRMWARE_PROTECTION_STALL_H
#define AFODRIVE_FIRMWARE_PROTECTION_STALL_H
//  11  stall   the speed loop at its torque limit, the speed far from the reference
//              (protection.stall_speed_error) and not moving towards it (filtered acceleration
//              below stall_min_accel), for stall_time (docs/reliability.md, section 1). An
//              accelerating drive is not stalled. This also catches an estimator that has lost
//              the rotor while its own signals stay consistent (a demagnetised machine driven away
//              by an overhauling load looks like an R-L load to the observer).
//              The limit is the torque the current limit allows (and torque_limit), not the
//              smaller one the voltage allows above base speed: a drive held at its top speed by
//              the DC link, short of a higher reference, runs; it is not stalled
//              (scenarios/fault_speed_command_beyond_limit.toml). Nor is a drive whose current loop
//              is at the voltage limit with the back-EMF taking more than half of it
//              (`voltage_held`, drive.h): the voltage-limited torque bound is the steady-state one
//              at the flux reference, and while the flux is still above its reference it lets the
//              speed PI wind up to the current limit although the voltage holds the torque below
//              it (motors/chapman_75kw.toml in fault_speed_command_beyond_limit: held at 553 rad/s
//              by its 622 V link, the torque reference at 2 x rated, tripped 'stall'). A stalled
//              rotor turns slowly: its back-EMF is small and this exclusion does not apply.
// Runs once per speed-loop step, after the speed PI.
#include "firmware/protection/trip.h"
#include "numeric/scalar.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveParams;

namespace protection {

// torque_max: the torque the current limit allows now (> 0, either direction); voltage_held: the
// current loop at the voltage limit at high back-EMF (drive.h). Returns true if it tripped.
template <typename T>
inline bool stall_check(const DriveParams<T>& p, DriveState<T>& s, T torque_max, bool voltage_held) {
  const T zero = T(0.0f);
  const T accel = s.omega_r - s.stall_last_speed;  // per speed-loop step [pu]
  s.stall_last_speed = s.omega_r;
  s.stall_accel = s.stall_accel + p.stall_filter * (accel - s.stall_accel);
  const T error = s.speed.speed_ref_limited - s.omega_r;
  const T near_limit = torque_max * T(0.98f);
  const bool at_limit = !(s.torque_ref < near_limit) || !(s.torque_ref > -near_limit);
  const bool towards = (error > zero && s.stall_accel > p.stall_min_accel) ||
                       (error < zero && s.stall_accel < -p.stall_min_accel);
  s.stall_count = at_limit && !voltage_held && num::abs(error) > p.stall_speed_error && !towards ? s.stall_count + 1 : 0;
  if (!(s.stall_count > p.stall_steps)) return false;
  trip(s, kFaultStall);
  return true;
}

}  // namespace protection
}  // namespace fw
}  // namespace afo

#endif
