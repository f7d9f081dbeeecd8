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

template <typename T>
class Drive {
 public:
  Drive(const DriveParams<T>& params, int16_t dlog_prescaler)
      : params_(params), dlog_prescaler_(dlog_prescaler > 0 ? dlog_prescaler : 1), dlog_count_(0) {}

  template <class Hal>
  void on_pwm_interrupt(Hal& hal, const DriveCommand& command) {
    const hal::AdcFrame adc = hal.read_adc();
    // Sensorless mode never reads the encoder: it may not exist.
    const uint32_t encoder = params_.mode == kModeSensorless ? 0u : hal.read_encoder();
    hal::PwmCommand pwm;
    drive_step(params_, state_, adc, encoder, command, pwm);
    hal.write_pwm(pwm);
    if (++dlog_count_ >= dlog_prescaler_) {
      dlog_count_ = 0;
      hal.dlog(make_dlog_record(params_, state_, command));
    }
  }

  const DriveState<T>& state() const { return state_; }
  DriveState<T>& mutable_state() { return state_; }
  const DriveParams<T>& params() const { return params_; }

 private:
  DriveParams<T> params_;
  DriveState<T> state_;
  int16_t dlog_prescaler_;
  int16_t dlog_count_;
};

}  // namespace fw
}  // namespace afo

#endif
