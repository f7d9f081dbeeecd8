#ifndef AFODRIVE_FIRMWARE_ISR_H
#define AFODRIVE_FIRMWARE_ISR_H
// The PWM/ADC interrupt: thin glue between a HAL and the pure drive step (ODrive/ArduPilot
// style). Read the HAL into one typed input, call drive_step, write the typed output back, log.
// Hal is a template parameter (hal/hal_types.h lists what it must provide): one implementation
// per build, chosen at compile time, and a missing member fails to compile.
#include "firmware/dlog.h"
#include "firmware/drive.h"
#include "hal/hal_types.h"

namespace afo {
namespace fw {

// Laws: the estimator's design choices, the product's unless a host study selects others
// (estimator/research/); the target image is built with the default.
template <typename T, class Laws = typename ProductLaws<T>::type>
class Drive {
 public:
  Drive(const DriveParams<T>& params, int16_t dlog_prescaler, const Laws& laws = Laws())
      : params_(params), laws_(laws), dlog_prescaler_(dlog_prescaler > 0 ? dlog_prescaler : 1), dlog_count_(0) {}

  // Deadline: the HAL's free-running tick counter is read at entry, after the step and at exit
  // (unsigned differences, so a wrap of the 32-bit counter between two reads is harmless). A step
  // longer than params.isr_budget_ticks trips kFaultIsrOverrun before its output is written, so
  // this ISR writes PWM off; an ISR whose whole duration (with the write and the DLOG record)
  // exceeds it trips at its exit and writes PWM off a second time. The duration is latched in
  // DriveState::overrun_ticks. drive_step itself reads no clock.
  template <class Hal>
  void on_pwm_interrupt(Hal& hal, const DriveCommand& command) {
    const uint32_t entry = hal.timer_ticks();
    const hal::AdcFrame adc = hal.read_adc();
    // Sensorless mode never reads the encoder: it may not exist.
    const uint32_t encoder = params_.mode == kModeSensorless ? 0u : hal.read_encoder();
    hal::PwmCommand pwm;
    drive_step_with(laws_, params_, state_, adc, encoder, command, pwm);
    check_deadline(hal.timer_ticks() - entry, pwm);
    hal.write_pwm(pwm);
    if (++dlog_count_ >= dlog_prescaler_) {
      dlog_count_ = 0;
      hal.dlog(make_dlog_record(params_, state_, command));
    }
    const uint32_t duration = hal.timer_ticks() - entry;
    state_.isr_ticks = duration;
    if (duration > state_.isr_ticks_max) state_.isr_ticks_max = duration;
    if (check_deadline(duration, pwm)) hal.write_pwm(pwm);
  }

  const DriveState<T>& state() const { return state_; }
  const DriveParams<T>& params() const { return params_; }

 private:
  // Returns true if this call tripped (pwm then holds the off command).
  bool check_deadline(uint32_t ticks, hal::PwmCommand& pwm) {
    if (params_.isr_budget_ticks == 0u || !(ticks > params_.isr_budget_ticks) || state_.id == kStateFault) return false;
    state_.overrun_ticks = ticks;
    trip_output_off(params_, state_, kFaultIsrOverrun, pwm);
    return true;
  }

  DriveParams<T> params_;
  Laws laws_;
  DriveState<T> state_;
  int16_t dlog_prescaler_;
  int16_t dlog_count_;
};

}  // namespace fw
}  // namespace afo

#endif
