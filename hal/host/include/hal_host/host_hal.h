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
  // The tick counter of the ISR deadline (firmware/isr.h). Simulated (default): the ISR of period
  // k reads k x (ticks per period) at its first read, and the period start plus the ISR's
  // duration (the nominal isr_time, or one injected by overrun_next_isr) at every later read:
  // deterministic, independent of the host. Wall: the host's steady clock (information only; the
  // firmware's deadline check then depends on the host's speed).
  uint32_t timer_ticks();

  // --- simulation side ---
  // frequency [Hz] of the counter (the firmware's board.timer_frequency), period [s] of the PWM,
  // isr_time [s] the simulated duration of every ISR, wall: the host's clock instead.
  void set_clock(double frequency, double period, double isr_time, bool wall);
  // The next ISR takes `seconds` on the simulated clock (a [[fault]] isr_overrun).
  void overrun_next_isr(double seconds) { injected_isr_time_ = seconds; }
  // From now on the phase's current code is limited to [lo, hi] (a [[fault]] current_saturation:
  // the sensor saturates).
  void saturate_current_channel(int phase, uint16_t lo, uint16_t hi) {
    clip_lo_[phase] = lo;
    clip_hi_[phase] = hi;
  }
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
  // clock
  double clock_frequency_ = 0.0;
  double ticks_per_period_ = 0.0;
  double isr_time_ = 0.0;
  bool wall_clock_ = false;
  uint64_t period_index_ = 0;
  int reads_this_period_ = 0;
  double injected_isr_time_ = -1.0;  // < 0: none armed
  std::array<uint16_t, 3> clip_lo_{{0, 0, 0}};
  std::array<uint16_t, 3> clip_hi_{{0xFFFF, 0xFFFF, 0xFFFF}};
};

}  // namespace afo::host
