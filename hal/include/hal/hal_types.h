#ifndef AFODRIVE_HAL_HAL_TYPES_H
#define AFODRIVE_HAL_HAL_TYPES_H
// What the firmware may ask of the hardware, as plain data. A HAL implementation (hal/host,
// hal/cortex_m, hal/c2000) is a class with exactly these members; the firmware's ISR glue is a
// template over it, so a missing or misspelt member is a compile error, never a silent no-op:
//
//   AdcFrame     read_adc();                 // the frame converted at this PWM period's carrier peak
//   uint32_t     read_encoder();             // quadrature count (4 x lines per revolution), wrapping
//   void         write_pwm(const PwmCommand&);  // compare values, loaded at the next period start
//   void         dlog(const DlogRecord&);    // data-log sink (TI DLOG style), may drop records
//   uint16_t     pwm_period_counts() const;  // compare value of 100 % duty
//   uint32_t     timer_ticks();              // free-running up-counter at board.timer_frequency,
//                                            // wrapping at 2^32 (the ISR deadline, firmware/isr.h)
#include <stdint.h>

namespace afo {
namespace hal {

enum { kPhaseCount = 3 };

// One frame of raw ADC codes, sampled at the PWM carrier peak.
struct AdcFrame {
  uint16_t current[kPhaseCount];  // phase currents a, b, c [counts, bipolar around mid-scale]
  uint16_t vdc;                   // DC-link voltage [counts]
  uint16_t fault_inputs;          // hardware fault lines (bit 0: overcurrent comparator / trip zone)
};

struct PwmCommand {
  uint16_t compare[kPhaseCount];  // upper-switch on-time in counts of the period, centred PWM
  bool enable;                    // gate drivers enabled
};

// Data-log record: named float channels in SI units (docs/trace-columns.md), filled by the
// firmware at the DLOG prescaler.
enum { kDlogChannels = 23 };
struct DlogRecord {
  float channel[kDlogChannels];
};

}  // namespace hal
}  // namespace afo

#endif
