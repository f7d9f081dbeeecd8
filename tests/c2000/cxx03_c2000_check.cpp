// Compile-only (tests/c2000/CMakeLists.txt): the C2000 HAL satisfies the HAL concept of
// hal/hal_types.h for the firmware's ISR template, and the target configuration builds the
// drive's parameters, all as C++03 against the declaration-only driverlib header.
#include "firmware/drive_params.h"
#include "firmware/isr.h"
#include "hal_c2000/c2000_hal.h"
#include "hal_c2000/c2000_drive_config.h"
#include "numeric/compile_assert.h"

namespace {

AFO_COMPILE_ASSERT(static_cast<int>(afo::c2000::kDlogBufferChannels) <= static_cast<int>(afo::hal::kDlogChannels), dlog_ring_fits_record);
AFO_COMPILE_ASSERT(afo::c2000::kDlogBufferLength <= 0x7FFF, dlog_ring_indexable_by_int16);

// The members of the concept, with the exact signatures of hal/hal_types.h.
typedef afo::c2000::C2000Hal Hal;
afo::hal::AdcFrame (Hal::*const kReadAdc)() = &Hal::read_adc;
uint32_t (Hal::*const kReadEncoder)() = &Hal::read_encoder;
void (Hal::*const kWritePwm)(const afo::hal::PwmCommand&) = &Hal::write_pwm;
void (Hal::*const kDlog)(const afo::hal::DlogRecord&) = &Hal::dlog;
uint16_t (Hal::*const kPeriod)() const = &Hal::pwm_period_counts;
uint32_t (Hal::*const kTimerTicks)() = &Hal::timer_ticks;

}  // namespace

template void afo::fw::Drive<float>::on_pwm_interrupt<afo::c2000::C2000Hal>(afo::c2000::C2000Hal&,
                                                                            const afo::fw::DriveCommand&);

afo::fw::DriveParams<float> afo_c2000_check_params(int16_t mode);
afo::fw::DriveParams<float> afo_c2000_check_params(int16_t mode) {
  (void)kReadAdc;
  (void)kReadEncoder;
  (void)kWritePwm;
  (void)kDlog;
  (void)kPeriod;
  (void)kTimerTicks;
  return afo::fw::make_drive_params<float>(afo::c2000::c2000_drive_config(mode));
}
