#ifndef AFODRIVE_HAL_C2000_C2000_DRIVE_CONFIG_H
#define AFODRIVE_HAL_C2000_C2000_DRIVE_CONFIG_H
// DriveConfig of the C2000 build, computed on the target at init: the motor from the header that
// `afodrive-design --motor-header` generates from the motor file (hal_c2000/motor_config.h, never
// edited by hand), this board's own data (c2000_board below), and every design value from the
// product's rules (firmware/default_config.h), the same function the host tools use. A test
// (tests/hil/test_config_agreement.cpp) regenerates the motor header and compares the result with
// the host's configuration of the same motor and board.
#include "firmware/default_config.h"
#include "firmware/drive_config.h"
#include "hal_c2000/motor_config.h"

namespace afo {
namespace c2000 {

// The power stage. These values are the host's default power stage (5 A current ADC full scale,
// 800 V DC-link full scale, 537 V DC link, 1 us dead time) and MUST be replaced by the real power
// stage's: the paper motor is a 380 V machine, which a 45 V BOOSTXL-DRV8305 cannot drive
// (docs/target-c2000.md).
inline fw::BoardConfig c2000_board() {
  fw::BoardConfig b;
  b.pwm_frequency = 10000.0f;      // [Hz]
  b.pwm_period_counts = 5000;      // TBPRD at TBCLK 100 MHz, up-down, 10 kHz
  b.adc_bits = 12;
  b.current_full_scale = 5.0f;     // [A]       (board-specific)
  b.vdc_full_scale = 800.0f;       // [V]       (board-specific)
  b.vdc_nominal = 537.0f;          // [V]
  b.dead_time = 1.0e-6f;           // [s]: 100 TBCLK counts (board-specific)
  b.device_drop = 0.0f;            // [V]
  b.encoder_lines = 1024;
  b.calibration_samples = 256;
  b.timer_frequency = 200.0e6f;    // [Hz]: CPU Timer 1 at SYSCLK (c2000_hal.h, timer_ticks)
  return b;
}

inline fw::DriveConfig c2000_drive_config(int16_t mode) {
  fw::DriveConfig c = fw::default_drive_config(motor_config(), c2000_board());
  c.mode = mode;
  return c;
}

}  // namespace c2000
}  // namespace afo

#endif
