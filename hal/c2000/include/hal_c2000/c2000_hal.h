#ifndef AFODRIVE_HAL_C2000_C2000_HAL_H
#define AFODRIVE_HAL_C2000_C2000_HAL_H
// The HAL of the TI C2000 build (TMS320F28379D, C2000Ware driverlib): the members of
// hal/hal_types.h over ePWM1-3, ADC A/B, TZ1 and eQEP1, plus init/start and a small DLOG ring.
// C++03, no double, no 8-bit types, no heap: the C28x rules of docs/firmware.md.
//
// Timing (docs/target-c2000.md): up-down carrier, TBPRD = pwm_period_counts. The period
// boundary t_k of the firmware is the counter event TBCTR == TBPRD, the carrier peak: with the
// action qualifier used here (xA low on CMPA while counting up, high on CMPA while counting
// down) the upper switch is on while TBCTR < CMPA, i.e. centred on TBCTR == 0 in the middle of
// the period, and off at TBCTR == TBPRD. compare = CMPA = on-time in counts of TBPRD.
//  - ePWM1 SOCA at TBCTR == TBPRD starts the conversions: the ADC frame of period k.
//  - CMPA is shadow-loaded at TBCTR == TBPRD only, so values written by ISR k act over
//    [t_{k+1}, t_{k+2}], the one-period delay the firmware models (docs/architecture.md, 2).
#include "firmware/drive_config.h"
#include "hal/hal_types.h"

namespace afo {
namespace c2000 {

// DLOG ring (TI DLOG_4CH style): a few DlogRecord channels, one sample per dlog() call, in RAM
// for the CCS graph window. Stops writing `post_trigger` samples after the first record with a
// fault code, when freeze_on_fault is set, so the trip is in the buffer; `frozen` can also be
// set and cleared from the debugger.
enum { kDlogBufferChannels = 4, kDlogBufferLength = 256 };

struct DlogBuffer {
  float data[kDlogBufferChannels][kDlogBufferLength];
  int16_t channel[kDlogBufferChannels];  // fw::DlogChannel recorded in each row
  uint16_t write_index;                  // next sample to write
  uint16_t post_trigger;                 // samples kept after the fault
  uint16_t remaining;                    // of post_trigger, once triggered
  bool freeze_on_fault;
  bool triggered;
  bool frozen;

  DlogBuffer();
  void record(const hal::DlogRecord& r);
};

class C2000Hal {
 public:
  C2000Hal();

  // Configures ePWM1-3 (up-down, dead band, TZ1 one-shot, PWM tripped = gates off), ADC A/B
  // (SOC on ePWM1 SOCA, ADCINT1 of ADCA at the last end of conversion), INPUT X-BAR 1 and eQEP1.
  // The time bases stay stopped until start(). Returns false, leaving the PWM tripped, if the
  // board's pwm_period_counts does not match pwm_frequency at this clock tree.
  bool init(const fw::BoardConfig& board);
  // Starts the synchronised time bases (TBCLKSYNC): conversions and ADC interrupts begin.
  void start();

  // --- the HAL concept (hal/hal_types.h) ---
  hal::AdcFrame read_adc();
  uint32_t read_encoder();
  void write_pwm(const hal::PwmCommand& command);
  void dlog(const hal::DlogRecord& record);
  uint16_t pwm_period_counts() const;
  // CPU Timer 1, free-running at SYSCLK (200 MHz, board::kSysclkHz = BoardConfig::timer_frequency):
  // the down-counter's complement, so it counts up and wraps at 2^32 (21.5 s).
  uint32_t timer_ticks();

  // End of the ADC interrupt: clear ADCINT1, acknowledge PIE group 1, count the interrupt.
  void acknowledge_interrupt();
  uint32_t interrupt_count() const { return interrupt_count_; }  // wraps at 2^32 (5 days at 10 kHz)

  DlogBuffer& dlog_buffer() { return dlog_; }
  uint16_t dead_band_counts() const { return dead_band_counts_; }
  uint32_t adc_wait_timeouts() const { return adc_wait_timeouts_; }

 private:
  void init_pwm(uint32_t base, bool master);
  void init_adc();
  void init_trip_input();
  void init_eqep();
  void init_timer();
  bool fault_line_active() const;
  void pwm_off();

  uint16_t period_counts_;
  uint16_t dead_band_counts_;
  uint32_t adc_wait_timeouts_;  // read_adc found ADCB not finished (should stay 0)
  uint32_t interrupt_count_;    // ADC interrupts acknowledged since init
  DlogBuffer dlog_;
};

}  // namespace c2000
}  // namespace afo

#endif
