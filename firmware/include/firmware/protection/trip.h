#ifndef AFODRIVE_FIRMWARE_PROTECTION_TRIP_H
#define AFODRIVE_FIRMWARE_PROTECTION_TRIP_H
// The latch every protection rule ends in (docs/reliability.md, section 1): the first trip enters
// the Fault state with its code; later trips change nothing until the fault is cleared. The ISR
// step (firmware/drive.h) turns the PWM off in the ISR that trips.
//
// The rules in firmware/protection/ read and write the drive's state (firmware/drive.h); they are
// templates over it, instantiated by drive_step, where DriveState is complete.
#include <stdint.h>

#include "firmware/faults.h"
#include "firmware/state_id.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveState;

namespace protection {

template <typename T>
inline void trip(DriveState<T>& s, FaultCode code) {
  if (s.id == kStateFault) return;
  s.id = kStateFault;
  s.fault = code;
  s.counter = 0;
}

// A trip that names the phase or channel it found (kept only for the first, latched trip).
template <typename T>
inline void trip_channel(DriveState<T>& s, FaultCode code, int16_t channel) {
  if (s.id == kStateFault) return;
  s.fault_channel = channel;
  trip(s, code);
}

}  // namespace protection
}  // namespace fw
}  // namespace afo

#endif
