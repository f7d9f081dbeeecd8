// Compile-only check (no executable), the fixed-point twin of cxx03_instantiation.cpp: the drive
// in the build the C28x would use (control Q24, estimator Q27, firmware/scalar_groups.h), as
// C++03 with -pedantic-errors -Werror -fno-exceptions -fno-rtti.
#include "numeric/fixed.h"  // first: the firmware templates call num:: by qualified name

#include "firmware/drive.h"
#include "firmware/drive_params.h"
#include "firmware/isr.h"
#include "firmware/scalar_groups.h"
#include "hal/hal_types.h"

namespace {

struct FixedCheckHal {
  afo::hal::AdcFrame frame;
  afo::hal::PwmCommand last;
  afo::hal::AdcFrame read_adc() { return frame; }
  uint32_t read_encoder() { return 0u; }
  void write_pwm(const afo::hal::PwmCommand& c) { last = c; }
  void dlog(const afo::hal::DlogRecord&) {}
  uint16_t pwm_period_counts() const { return 5000u; }
  uint32_t timer_ticks() { return 0u; }
};

}  // namespace

template class afo::fw::Drive<afo::num::Fixed<24> >;
template afo::fw::DriveParams<afo::num::Fixed<24> > afo::fw::make_drive_params<afo::num::Fixed<24> >(
    const afo::fw::DriveConfig&);
template void afo::fw::Drive<afo::num::Fixed<24> >::on_pwm_interrupt<FixedCheckHal>(FixedCheckHal&,
                                                                                  const afo::fw::DriveCommand&);
