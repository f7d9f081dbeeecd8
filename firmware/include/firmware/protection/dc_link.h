#ifndef AFODRIVE_FIRMWARE_PROTECTION_DC_LINK_H
#define AFODRIVE_FIRMWARE_PROTECTION_DC_LINK_H
// The DC link, every ISR (docs/reliability.md, section 1):
//   3  overvoltage   measured vdc above protection.vdc_max, in any state (the capacitors and
//                    the switches are at risk whether or not the gates switch)
//   4  undervoltage  measured vdc below protection.vdc_min while the gates are on (the inverter
//                    cannot give the voltage the control asks for; with the gates off a link that
//                    is still charging, or switched off, is not a fault)
#include "firmware/protection/trip.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveParams;

namespace protection {

template <typename T>
inline void dc_link_check(const DriveParams<T>& p, DriveState<T>& s, bool gates_on) {
  if (s.vdc > p.vdc_max) trip(s, kFaultOvervoltage);
  if (gates_on && s.vdc < p.vdc_min) trip(s, kFaultUndervoltage);
}

}  // namespace protection
}  // namespace fw
}  // namespace afo

#endif
