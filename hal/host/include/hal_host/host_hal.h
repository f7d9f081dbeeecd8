#pragma once
// The host HAL: the firmware's hardware interface (hal/hal_types.h) implemented over the
// simulated power stage. Like ArduPilot's SITL it hands the firmware raw ADC codes and takes
// compare values, so the firmware's own scaling, offset calibration and modulation all run.
// Compare values written in ISR k are loaded at the next period start, as the PWM shadow
// registers of a real microcontroller do: the one-period computational delay is real here.
#include <array>
#include <cstdint>

#include "hal/hal_types.h"
#include "plant_sim/plant.h"

namespace afo::host {

class HostHal {
 public:
  HostHal(afo::plant::Plant& plant, uint16_t period_counts, double hardware_trip_current)
      : plant_(plant), period_counts_(period_counts), trip_current_(hardware_trip_current) {}

  // --- the HAL interface ---
  afo::hal::AdcFrame read_adc();
  uint32_t read_encoder() { return plant_.encoder_count(); }
  // Compare values take effect at the next period start; a disable acts at once (a trip forces
  // the outputs off through the trip zone, it does not wait for the shadow-register load).
  void write_pwm(const afo::hal::PwmCommand& c) {
    pending_ = c;
    if (!c.enable) active_.enable = false;
  }
  void dlog(const afo::hal::DlogRecord& r) { last_record_ = r; }
  uint16_t pwm_period_counts() const { return period_counts_; }

  // --- simulation side ---
  // Advances the plant one period with the compare values loaded at this period's start (written
  // by the previous ISR), then loads the values the last ISR wrote for the next period.
  void advance_plant();
  const afo::hal::DlogRecord& last_record() const { return last_record_; }
  const afo::hal::PwmCommand& active_command() const { return active_; }
  std::array<double, 3> active_duty() const;

 private:
  afo::plant::Plant& plant_;
  uint16_t period_counts_;
  double trip_current_;
  afo::hal::PwmCommand pending_{{0, 0, 0}, false};
  afo::hal::PwmCommand active_{{0, 0, 0}, false};
  afo::hal::DlogRecord last_record_{};
};

}  // namespace afo::host
