#ifndef AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFY_STATE_H
#define AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFY_STATE_H
// The identification run's state and its result record (SI units, float in every build).
#include <stdint.h>

#include "firmware/identify/identify_params.h"

namespace afo {
namespace fw {
namespace identify {

// The steps, as the data log reports them (kDlogIdentifyStep).
enum IdentifyStep {
  kStepNone = 0,
  kStepDcTest = 1,   // stator resistance and inverter voltage error (docs/equations.md 13.1)
  kStepDone = 2,
  kStepAcTest = 3,   // transient inductance and rotor resistance (docs/equations.md 13.2)
  kStepNoLoad = 4    // rotating: magnetising inductance and its saturation curve (docs/equations.md 13.3)
};
// The no-load test's phases, in order.
enum NoLoadPhase {
  kNoLoadMagnetise = 0,  // the ramps' current on a fixed axis: the rotor flux settles (no torque)
  kNoLoadRampUp = 1,
  kNoLoadDwell = 2,      // at the test frequency: the slip settles
  kNoLoadLevel = 3,
  kNoLoadSettle = 4,     // the ramps' current at the test frequency: the rotor flux settles
  kNoLoadRampDown = 5
};
enum AcFrequency { kAcHigh = 0, kAcLow = 1, kAcFrequencies = 2 };

enum IdentifyStatus {
  kStatusNone = 0,       // never run, or running
  kStatusValid = 1,      // the record holds a result
  kStatusAborted = 2,    // the identify command was dropped before the end
  kStatusNotSettled = 3, // a level did not settle within kDcMaxWindows (result still written)
  kStatusBadFit = 4,     // the fit gave a non-positive or non-finite Rs
  kStatusBadAcFit = 5,   // the AC test's impedances gave a non-positive or non-finite value
  kStatusBadNoLoad = 6,  // the no-load test's curve is not increasing, or Lm is non-positive or non-finite
  kStatusFluxNotReached = 7  // the nameplate's rated flux needs more than its rated current (check the nameplate)
};

struct IdentifyResult {
  int16_t status;                     // IdentifyStatus
  float rs;                           // [ohm]
  // The inverter's voltage error per leg, u(i) = -(average leg voltage - commanded) for a
  // phase current i > 0, beyond the current ripple: the amplitude A = V_dc t_d / T + v_0 [V].
  float inverter_amplitude;           // [V]
  float vdc;                          // [V] DC link during the test
  // The characteristic u(i) measured along the beta axis (docs/equations.md 13.1) [A], [V].
  float char_current[kDcLevels];
  float char_voltage[kDcLevels];
  // The points' means (in the order of dc_point_axis / dc_point_level): current [A] and
  // commanded voltage [V] along the test axis.
  float point_current[kDcPoints];
  float point_voltage[kDcPoints];
  // The AC test (docs/equations.md 13.2): per frequency (AcFrequency) the angular frequency
  // [rad/s electrical] and the impedance along the beta axis [ohm]; then the inverse-Gamma
  // circuit (the terminal-identifiable one) and a T circuit with equal leakages.
  float ac_omega[kAcFrequencies];
  float z_re[kAcFrequencies], z_im[kAcFrequencies];
  float l_sigma;       // [H] transient inductance sigma Ls = Ls - Lm^2 / Lr
  float r_referred;    // [ohm] R_R = Rr (Lm / Lr)^2
  float l_referred;    // [H] L_M = Lm^2 / Lr, at standstill, incremental at the bias
  float rr;            // [ohm] T circuit with Lls = Llr: Rr = R_R Ls / L_M, Ls = L_M + sigma Ls
  // The no-load test (docs/equations.md 13.3), rotation allowed; no_load_levels = 0 when it did
  // not run (identify_rotate off, or the standstill record not valid).
  int16_t no_load_levels;             // points measured
  float no_load_omega;                // [rad/s electrical] the test frequency
  float sat_current[kNoLoadLevels];   // magnetising current i_m = |i_s| [A peak], increasing
  float sat_stator_flux[kNoLoadLevels];  // stator flux along the current [Wb peak]
  float sat_flux[kNoLoadLevels];      // magnetising flux psi_m = psi_s - L_l i_m [Wb peak] (T circuit, Lls = Llr)
  float leakage;                      // [H] L_l = Lls = Llr of the T circuit (docs/equations.md 13.2)
  float rated_flux;                   // [Wb peak] psi_m at the nameplate's no-load stator flux
  float rated_current;                // [A peak] i_m there
  float lm;                           // [H] static psi_m / i_m there
  // The ramps (docs/equations.md 13.4): the air-gap torque's means at the same stator
  // frequencies while accelerating and while braking, and the inertia from their difference.
  float ramp_torque[2];               // [N m] ramp up, ramp down
  float inertia;                      // [kg m^2] 0 when not measured
  float standstill_duration;          // [s] of the standstill steps
  float duration;                     // [s] of the whole run
};

struct IdentifyState {
  int16_t step;          // IdentifyStep
  int16_t point;         // DC test point (identify_params.h: its axis and level)
  int16_t windows;       // windows measured at this level
  int32_t counter;       // ISR periods in this window
  int32_t steps;         // ISR periods since the start of the run
  float sum_v, sum_i;    // this window's sums [pu]
  float window_v[kDcMaxWindows];  // this level's window means of the voltage, oldest first [pu]
  float window_i;        // the last window's mean current [pu]
  float vdc_sum;         // [pu] over the whole DC test
  int32_t vdc_count;
  float percent;         // progress of the run [%]
  bool not_settled;
  // The AC test (ac_test.h).
  bool ac_done;
  int16_t ac_frequency;  // AcFrequency being measured
  int32_t ac_counter;    // ISR periods since this frequency began
  int32_t ac_settle;     // ISR periods before the measurement (whole periods of the sine)
  int32_t ac_total;      // settle + measurement
  float ac_dtheta;       // [rad] of the sine per ISR period
  float ac_i0;           // [pu] the bias
  float ac_v0;           // [pu] the commanded voltage at the measurement's start
  float ac_sum[4];       // sums of di cos, di sin, dv cos, dv sin [pu]
  // The no-load test (no_load_test.h). Its windows reuse window_v (the DC test has ended).
  bool rotate;           // the rotating steps are allowed (DriveCommand::identify_rotate at the start)
  int16_t nl_phase;      // NoLoadPhase
  int16_t nl_level;
  int32_t nl_counter;    // ISR periods in this phase (ramps, dwell) or window (levels)
  int32_t nl_window_steps;  // ISR periods per window: whole electrical periods
  int32_t nl_settle_steps;  // ISR periods of kNoLoadMagnetise and kNoLoadSettle (a few T_r)
  float nl_omega_test;   // [pu] the test frequency, rounded to whole periods of the ISR
  float nl_omega;        // [pu] the frame's frequency now
  float nl_theta;        // [rad] the frame's angle
  float nl_current;      // [pu] this level's current
  float nl_ramp_current; // [pu] the ramps' current
  float nl_sum[4];       // this window's sums of i_d, i_q, Re(v i*), Im(v i*) [pu]
  float ramp_sum[2];     // sums of the air-gap power over the frequency, (P - Rs |i|^2) / omega [pu], up and down
  int32_t ramp_count[2];
  IdentifyResult result;
  IdentifyState() { reset(); }
  // In place (no temporary: identify_start runs in the ISR).
  void reset() {
    step = kStepNone;
    point = 0;
    windows = 0;
    counter = 0;
    steps = 0;
    sum_v = 0.0f;
    sum_i = 0.0f;
    window_i = 0.0f;
    vdc_sum = 0.0f;
    vdc_count = 0;
    percent = 0.0f;
    not_settled = false;
    ac_done = false;
    ac_frequency = kAcHigh;
    ac_counter = 0;
    ac_settle = 0;
    ac_total = 0;
    ac_dtheta = 0.0f;
    ac_i0 = 0.0f;
    ac_v0 = 0.0f;
    for (int k = 0; k < 4; ++k) ac_sum[k] = 0.0f;
    rotate = false;
    nl_phase = kNoLoadMagnetise;
    nl_settle_steps = 0;
    nl_level = 0;
    nl_counter = 0;
    nl_window_steps = 1;
    nl_omega_test = 0.0f;
    nl_omega = 0.0f;
    nl_theta = 0.0f;
    nl_current = 0.0f;
    nl_ramp_current = 0.0f;
    for (int k = 0; k < 4; ++k) nl_sum[k] = 0.0f;
    for (int k = 0; k < 2; ++k) {
      ramp_sum[k] = 0.0f;
      ramp_count[k] = 0;
    }
    for (int k = 0; k < kDcMaxWindows; ++k) window_v[k] = 0.0f;
    result.status = kStatusNone;
    result.rs = 0.0f;
    result.inverter_amplitude = 0.0f;
    result.vdc = 0.0f;
    result.duration = 0.0f;
    for (int k = 0; k < kDcLevels; ++k) {
      result.char_current[k] = 0.0f;
      result.char_voltage[k] = 0.0f;
    }
    for (int k = 0; k < kDcPoints; ++k) {
      result.point_current[k] = 0.0f;
      result.point_voltage[k] = 0.0f;
    }
    for (int k = 0; k < kAcFrequencies; ++k) {
      result.ac_omega[k] = 0.0f;
      result.z_re[k] = 0.0f;
      result.z_im[k] = 0.0f;
    }
    result.l_sigma = 0.0f;
    result.r_referred = 0.0f;
    result.l_referred = 0.0f;
    result.rr = 0.0f;
    result.no_load_levels = 0;
    result.no_load_omega = 0.0f;
    for (int k = 0; k < kNoLoadLevels; ++k) {
      result.sat_current[k] = 0.0f;
      result.sat_stator_flux[k] = 0.0f;
      result.sat_flux[k] = 0.0f;
    }
    result.leakage = 0.0f;
    result.rated_flux = 0.0f;
    result.rated_current = 0.0f;
    result.lm = 0.0f;
    result.ramp_torque[0] = 0.0f;
    result.ramp_torque[1] = 0.0f;
    result.inertia = 0.0f;
    result.standstill_duration = 0.0f;
  }
};

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
