#ifndef AFODRIVE_FIRMWARE_PROTECTION_COMMAND_H
#define AFODRIVE_FIRMWARE_PROTECTION_COMMAND_H
// The command at the ISR's entry (docs/reliability.md, section 1): what the outside world asks
// for is checked before anything uses it.
//  - A non-finite field (NaN, an infinity) is a fault: kFaultInvalidCommand, in any state. The
//    drive has no meaningful action for it, and ignoring it would hide a broken command path.
//    Its references are replaced by zero for this ISR.
//  - A finite field beyond the drive's limits is clamped: the speed reference to the motor's
//    max_speed, the current references (current mode) to its max_current. A command beyond the
//    limit is limited, not a fault (scenarios/fault_speed_command_beyond_limit.toml).
#include "firmware/drive_command.h"
#include "firmware/drive_config.h"
#include "firmware/protection/trip.h"
#include "numeric/scalar.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveParams;

namespace protection {

template <typename T>
inline DriveCommand checked_command(const DriveParams<T>& p, DriveState<T>& s, const DriveCommand& in) {
  DriveCommand c = in;
  // All three finite in one test: x * 0 is (+-)0 for a finite x and NaN for a NaN or an infinity,
  // and a sum with a NaN is NaN (no fast-math).
  if (!(c.speed_ref * 0.0f + c.id_ref * 0.0f + c.iq_ref * 0.0f == 0.0f)) {
    trip(s, kFaultInvalidCommand);
    c.speed_ref = 0.0f;
    c.id_ref = 0.0f;
    c.iq_ref = 0.0f;
  }
  c.speed_ref = num::clamp(c.speed_ref, -p.speed_ref_max, p.speed_ref_max);
  // The current references are read in current mode only (drive.h, control_step).
  if (p.mode == kModeCurrent) {
    c.id_ref = num::clamp(c.id_ref, -p.current_ref_max, p.current_ref_max);
    c.iq_ref = num::clamp(c.iq_ref, -p.current_ref_max, p.current_ref_max);
  }
  return c;
}

}  // namespace protection
}  // namespace fw
}  // namespace afo

#endif
