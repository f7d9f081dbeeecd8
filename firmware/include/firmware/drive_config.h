#ifndef AFODRIVE_FIRMWARE_DRIVE_CONFIG_H
#define AFODRIVE_FIRMWARE_DRIVE_CONFIG_H
// Everything the firmware is told about its motor, board and design targets, in SI units and
// float (the C28x has a 32-bit double under COFF, so nothing here is double). The design values
// come from firmware/default_config.h (computed from the motor and the board), with single fields
// overridden by a scenario or a configuration file on the host. drive_params.h turns it into
// per-unit coefficients once, at init, so the ISR never computes a design.
// Every field must also be listed in firmware/config_fields.h, the one field list that the PIL
// format, the file readers and writers and the docs test iterate (a test fails when one is missing).
#include <stdint.h>

#include "control/magnetising_curve.h"

namespace afo {
namespace fw {

enum ControlMode {
  kModeVoltsPerHertz = 0,  // build level 1: open loop, no current control
  kModeCurrent = 1,        // build level 2: current references from the command, sensored angle
  kModeSensored = 2,       // build level 3: speed loop on the encoder
  kModeSensorless = 3      // build level 4: speed loop and field angle from the estimator
};

struct MotorConfig {
  float rs, rr, ls, lr, lm;  // [ohm, H] T-equivalent circuit
  int16_t pole_pairs;
  float inertia;             // [kg m^2]
  float rated_torque;        // [N m]
  float rated_frequency;     // [Hz]
  float rated_voltage_ll_rms;// [V]
  float rated_flux;          // [Wb peak]
  float max_current;         // [A peak]
  float max_speed;           // [rad/s mech]
  // Main-flux saturation (docs/equations.md 8.11): the magnetising current saturation_current[k]
  // [A peak] at the rotor flux saturation_flux[k] [Wb peak], k < saturation_points, both
  // increasing (the motor file's curve resampled by the host, hal/host drive_config_io.cpp). 0
  // points: a linear machine with lm, the unused entries 0.
  int16_t saturation_points;
  float saturation_flux[ctl::kMagnetisingCurvePoints];
  float saturation_current[ctl::kMagnetisingCurvePoints];
};

struct BoardConfig {
  float pwm_frequency;       // [Hz] = control rate
  uint16_t pwm_period_counts;// compare value of 100 % duty
  int16_t adc_bits;
  float current_full_scale;  // [A] at the bipolar ADC's rail
  float vdc_full_scale;      // [V] at the top code
  float vdc_nominal;         // [V] used for the field-weakening design
  float dead_time;           // [s]
  float device_drop;         // [V]
  int16_t encoder_lines;
  int16_t calibration_samples; // ADC offset calibration length (PWM off)
  float timer_frequency;     // [Hz] of the HAL's free-running tick counter (timer_ticks), 0 = none
};

struct ControlDesign {
  float current_bandwidth;   // alpha_c [rad/s]
  float speed_bandwidth;     // alpha_s [rad/s]
  int16_t speed_decimation;  // speed loop every N ISRs
  float torque_limit;        // [N m]
  float max_accel;           // speed-reference slew [rad/s^2 mech], 0 = none
  float magnetise_time;      // [s] before the speed loop starts
  float voltage_margin;      // fraction of the linear voltage limit used by the current loop
  float deadtime_current_band; // [A] width of the smooth dead-time characteristic
  bool deadtime_compensation;
  float encoder_bandwidth;   // [rad/s] of the encoder speed tracking loop
  float fw_design_torque;    // [N m] torque at which the field-weakening speed is designed
  float current_balance_time;// [s] time constant of the current sensors' gain-mismatch estimate
                             // (control/current_balance.h), 0 = off
  // Speed-loop bandwidth at low speed (docs/equations.md, "Speed loop"): alpha_s becomes
  // speed_bandwidth_low_speed for |omega| <= low_speed_limit and blends linearly to
  // speed_bandwidth over the next low_speed_blend (|omega| = the larger of the reference and the
  // feedback, mechanical). 0 = speed_bandwidth everywhere.
  float speed_bandwidth_low_speed; // [rad/s]
  float low_speed_limit;     // [rad/s mech]
  float low_speed_blend;     // [rad/s mech], > 0
  // Sensorless, regenerating: the flux is lowered so that the stator frequency stays this fraction
  // of the slip away from zero (control/zero_frequency_guard.h, docs/equations.md 8.10); 0 = off.
  float zero_frequency_margin;
};

struct EstimatorDesign {
  float pole_factor;         // k of the observer gain's pole-placement part
  float slip_margin;         // m of the stabilised gain (docs/equations.md 7.3)
  float speed_kp;            // [rad/s elec per A/Wb] on eps_n = eps/|lam|^2 (docs/equations.md)
  float speed_ki;            // [rad/s^2 elec per A/Wb]
  float rs_kp;               // [dimensionless]: Rs_hat = kp dRs_est + ki int dRs_est (docs/equations.md 5)
  float rs_ki;               // [1/s], the Rs estimator's bandwidth
  float rs_min_rel, rs_max_rel;       // clamp, relative to nominal Rs
  float rs_enable_torque_current;     // [A] |i_q| gate
  float rs_enable_stator_frequency;   // [rad/s elec] |omega_e| gate
  float rs_max_stator_frequency;      // [rad/s elec] Rs adapts only while |omega_e| is below this
  float rs_initial_rel;               // observer's initial Rs relative to the motor file's
  float rs_max_accel;                 // [rad/s^2 mech] Rs adapts only while |d omega_hat/dt| is below
  float min_flux_rel;                 // adaptation starts above this fraction of rated flux
  float max_flux_rel;                 // divergence guard, multiple of rated flux
  float divergence_ratio;             // |i - i_hat| / |i| (filtered) that counts as lost
  float divergence_time;              // [s] it must persist to trip
};

struct ProtectionConfig {
  float overcurrent;         // [A peak] instantaneous, any phase
  float vdc_max, vdc_min;    // [V]
  float overspeed;           // [rad/s mech], on the speed the control uses
  float stall_speed_error;   // [rad/s mech] stall: speed error above this ...
  float stall_min_accel;     // [rad/s^2 mech] ... not approaching the reference faster than this ...
  float stall_time;          // [s] ... with the torque at its limit, for this long
  // Open phase: |i_ref,k| (the reference projected on phase k) above open_phase_current while the
  // measured |i_k| < 0.2 |i_ref,k|, for open_phase_time of such samples (docs/reliability.md).
  float open_phase_current;  // [A peak]
  float open_phase_time;     // [s], 0 = off
  // Current sensors: the three measured phase currents of a three-wire machine sum to zero.
  // |i_a + i_b + i_c| above current_sum_max + 5 % of the largest phase current, for
  // current_sum_time (leaky count), trips; a channel frozen meanwhile makes it kFaultAdcStuck.
  float current_sum_max;     // [A peak]
  float current_sum_time;    // [s], 0 = off
  // ISR deadline: the ISR's duration by the HAL's tick counter (board.timer_frequency) above
  // isr_budget trips kFaultIsrOverrun (firmware/isr.h). Default: the PWM period.
  float isr_budget;          // [s], 0 = off
  // Rs adaptation's integral at its clamp (rs_min_rel / rs_max_rel) while the adaptation is
  // enabled, continuously for rs_clamp_time, trips kFaultRsAtClamp.
  float rs_clamp_time;       // [s], 0 = off
};

// The knots of m's saturation table that the firmware uses: saturation_points (at most
// kMagnetisingCurvePoints), cut at the first knot that does not increase in both flux and current.
inline int16_t usable_saturation_points(const MotorConfig& m) {
  int16_t n = 0;
  const int16_t points = m.saturation_points < ctl::kMagnetisingCurvePoints ? m.saturation_points
                                                                          : static_cast<int16_t>(ctl::kMagnetisingCurvePoints);
  float lam_prev = 0.0f, i_prev = 0.0f;
  while (n < points && m.saturation_flux[n] > lam_prev && m.saturation_current[n] > i_prev) {
    lam_prev = m.saturation_flux[n];
    i_prev = m.saturation_current[n];
    ++n;
  }
  return n;
}

// m's magnetising current [A peak] for the rotor flux lam >= 0 [Wb peak]: the saturation table's,
// interpolated as the drive does (control/magnetising_curve.h, docs/equations.md 8.11), or lam / lm.
inline float magnetising_current_of(const MotorConfig& m, float lam) {
  const int16_t n = usable_saturation_points(m);
  if (n <= 0) return lam / m.lm;
  int16_t k = 0;
  while (k < n - 1 && lam > m.saturation_flux[k]) ++k;
  const float lam0 = k > 0 ? m.saturation_flux[k - 1] : 0.0f;
  const float i0 = k > 0 ? m.saturation_current[k - 1] : 0.0f;
  return m.saturation_current[k] + (m.saturation_current[k] - i0) / (m.saturation_flux[k] - lam0) * (lam - m.saturation_flux[k]);
}

struct DriveConfig {
  int16_t mode;              // ControlMode
  MotorConfig motor;
  BoardConfig board;
  ControlDesign control;
  EstimatorDesign estimator;
  ProtectionConfig protection;
};

}  // namespace fw
}  // namespace afo

#endif
