#ifndef AFODRIVE_FIRMWARE_PROTECTION_H
#define AFODRIVE_FIRMWARE_PROTECTION_H
// The drive's protection (docs/reliability.md): every rule that trips, one header per job in
// firmware/protection/, and the checks of the ISR's entry in their order. The rules inside the
// control step (estimator faults, Rs at its clamp, overspeed, stall, open phase) are called by
// drive.h where their inputs are computed; the ISR deadline is the ISR glue's (firmware/isr.h).
// Fault codes: firmware/faults.h. A trip latches (protection/trip.h); drive_step turns the PWM
// off in the same ISR.
#include "firmware/drive_command.h"
#include "firmware/protection/command.h"
#include "firmware/protection/dc_link.h"
#include "firmware/protection/estimator_faults.h"
#include "firmware/protection/measurement.h"
#include "firmware/protection/open_phase.h"
#include "firmware/protection/overspeed.h"
#include "firmware/protection/stall.h"
#include "firmware/protection/trip.h"
#include "hal/hal_types.h"

namespace afo {
namespace fw {
namespace protection {

// Every period, after the measurements are scaled (s.i_phase, s.vdc) and before anything is
// commanded: the command, the current measurement, the DC link. Returns the checked command.
template <typename T>
inline DriveCommand entry_check(const DriveParams<T>& p, DriveState<T>& s, const hal::AdcFrame& adc,
                                const DriveCommand& cmd) {
  const bool gates_on = s.id == kStateMagnetising || s.id == kStateRunning || s.id == kStateIdentifying;
  if (!gates_on) {
    reset_open_phase(s);
    reset_current_sum(s);
  }
  const DriveCommand checked = checked_command(p, s, cmd);
  measurement_check(p, s, adc, gates_on);
  dc_link_check(p, s, gates_on);
  return checked;
}

}  // namespace protection
}  // namespace fw
}  // namespace afo

#endif
