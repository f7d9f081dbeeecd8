#ifndef AFODRIVE_FIRMWARE_PROTECTION_OVERSPEED_H
#define AFODRIVE_FIRMWARE_PROTECTION_OVERSPEED_H
//   5  overspeed   |omega_r|, the speed the control uses (sensorless: the estimate; otherwise
//                  the encoder's), above protection.overspeed (docs/reliability.md, section 1).
#include "firmware/protection/trip.h"
#include "numeric/scalar.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveParams;

namespace protection {

// Returns true if it tripped.
template <typename T>
inline bool overspeed_check(const DriveParams<T>& p, DriveState<T>& s) {
  if (!(num::abs(s.omega_r) > p.overspeed)) return false;
  trip(s, kFaultOverspeed);
  return true;
}

}  // namespace protection
}  // namespace fw
}  // namespace afo

#endif
