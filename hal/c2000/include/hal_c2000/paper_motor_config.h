#ifndef AFODRIVE_HAL_C2000_PAPER_MOTOR_CONFIG_H
#define AFODRIVE_HAL_C2000_PAPER_MOTOR_CONFIG_H
// DriveConfig of the C2000 build: the paper's motor (motors/paper_250w.toml, Zaky 2009 Table I,
// converted to SI with its base 577.6 ohm / 50 Hz) with the design values of the host's
// default_drive_config (hal/host/src/scenario.cpp), written by hand.
// afodrive-design --emit-config writes a TOML file today, not this header; nothing generates
// it. Keep it in step with scenario.cpp when either changes.
//
// The four structs of the motor and the design are C++03 aggregates initialised in field order:
// a field added to MotorConfig, BoardConfig, ControlDesign or EstimatorDesign makes the host
// check (tests/c2000, -Wextra -Werror: missing initializer) fail until it is added here.
// ProtectionConfig is value-initialised (all zero) and then set by name, so a new protection
// field is 0 here until it is added (for the time-based trips of docs/reliability.md, 0 = off).
//
// Board values are those of the host's default board (5 A current ADC full scale, 800 V DC-link
// full scale, 537 V DC link) and MUST be replaced by the real power stage's: the paper motor is
// a 380 V machine, which a 45 V BOOSTXL-DRV8305 cannot drive (docs/target-c2000.md).
#include "firmware/drive_config.h"

namespace afo {
namespace c2000 {

inline fw::DriveConfig paper_motor_drive_config(int16_t mode) {
  const fw::MotorConfig motor = {
      38.00608f, 28.0136f, 1.1535112f, 1.1535112f, 0.99392440f,  // rs, rr, ls, lr, lm [ohm, H]
      2,             // pole_pairs
      0.0007f,       // inertia [kg m^2]
      1.5f,          // rated_torque [N m]
      50.0f,         // rated_frequency [Hz]
      380.0f,        // rated_voltage_ll_rms [V]
      0.85f,         // rated_flux [Wb]
      2.5f,          // max_current [A peak]
      300.0f};       // max_speed [rad/s mech]
  const fw::BoardConfig board = {
      10000.0f,      // pwm_frequency [Hz]
      5000,          // pwm_period_counts: TBPRD at TBCLK 100 MHz, up-down, 10 kHz
      12,            // adc_bits
      5.0f,          // current_full_scale [A]       (board-specific)
      800.0f,        // vdc_full_scale [V]           (board-specific)
      537.0f,        // vdc_nominal [V]
      1.0e-6f,       // dead_time [s]: 100 TBCLK counts (board-specific)
      0.0f,          // device_drop [V]
      1024,          // encoder_lines
      256,           // calibration_samples
      200.0e6f};     // timer_frequency [Hz]: CPU Timer 1 at SYSCLK (c2000_hal.h, timer_ticks)
  const fw::ControlDesign control = {
      1570.7963f,    // current_bandwidth [rad/s] = 2 pi 250 Hz
      20.0f,         // speed_bandwidth [rad/s]
      1,             // speed_decimation
      3.0f,          // torque_limit [N m] = 2 x rated
      0.0f,          // max_accel
      0.32941464f,   // magnetise_time [s] = max(0.1, 8 T_r)
      0.95f,         // voltage_margin
      0.005f,        // deadtime_current_band [A]
      true,          // deadtime_compensation
      300.0f,        // encoder_bandwidth [rad/s]
      0.75f,         // fw_design_torque [N m] = 0.5 x rated
      0.5f,          // current_balance_time [s]
      120.0f,        // speed_bandwidth_low_speed [rad/s]
      20.0f,         // low_speed_limit [rad/s mech]
      20.0f};        // low_speed_blend [rad/s mech]
  const fw::EstimatorDesign estimator = {
      2,             // gain_design: stabilised
      1.0f,          // pole_factor
      1.2f,          // slip_margin
      3,             // order
      300.0f,        // speed_kp
      30000.0f,      // speed_ki
      1,             // rs_law: decoupled
      0.0f,          // rs_kp
      5.0f,          // rs_ki [1/s]
      0.5f, 2.0f,    // rs_min_rel, rs_max_rel
      0.068268373f,  // rs_enable_torque_current [A]
      1.0f,          // rs_enable_stator_frequency [rad/s]
      1.0f,          // rs_initial_rel
      20.0f,         // rs_max_accel [rad/s^2]
      0.2f,          // min_flux_rel
      3.0f,          // max_flux_rel
      0.5f,          // divergence_ratio
      0.2f};         // divergence_time [s]

  fw::DriveConfig c = fw::DriveConfig();
  c.mode = mode;
  c.motor = motor;
  c.board = board;
  c.control = control;
  c.estimator = estimator;
  c.protection.overcurrent = 3.5f;      // 1.4 x max_current [A]
  c.protection.vdc_max = 751.8f;        // min(0.95 x vdc_full_scale, 1.4 x vdc_nominal) [V]
  c.protection.vdc_min = 268.5f;        // 0.5 x vdc_nominal [V]
  c.protection.overspeed = 360.0f;      // 1.2 x max_speed [rad/s]
  c.protection.stall_speed_error = 15.0f;
  c.protection.stall_min_accel = 20.0f;
  c.protection.stall_time = 0.5f;
  c.protection.open_phase_current = 0.34207833f;  // 0.4 x rated_flux / lm [A]
  c.protection.open_phase_time = 3.0e-3f;
  c.protection.current_sum_max = 0.125f;          // 0.05 x max_current [A]
  c.protection.current_sum_time = 1.0e-3f;
  c.protection.isr_budget = 1.0e-4f;              // the PWM period [s]
  c.protection.rs_clamp_time = 0.5f;              // [s]
  return c;
}

}  // namespace c2000
}  // namespace afo

#endif
