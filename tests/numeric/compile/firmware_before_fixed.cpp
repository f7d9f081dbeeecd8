// Compile-only: the firmware headers first and numeric/fixed.h after them, then the fixed-point
// drive instantiated. The scalar operations dispatch through num::ScalarOps, which is found where a
// template is instantiated, so the include order does not matter (with overloads it did: the
// firmware's qualified calls bound to the float overloads visible at its definition).
#include "firmware/isr.h"
#include "numeric/fixed.h"
#include "firmware/scalar_groups.h"

typedef afo::num::Fixed<24> Q24;

void afo_firmware_before_fixed(const afo::fw::DriveParams<Q24>& p, afo::fw::DriveState<Q24>& s, const afo::hal::AdcFrame& adc,
                               afo::hal::PwmCommand& pwm) {
  afo::fw::drive_step(p, s, adc, 0u, afo::fw::DriveCommand(), pwm);
}
