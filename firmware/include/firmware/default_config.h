#ifndef AFODRIVE_FIRMWARE_DEFAULT_CONFIG_H
#define AFODRIVE_FIRMWARE_DEFAULT_CONFIG_H
// The product configuration: every design value of DriveConfig computed from the motor and the
// board by the rules of docs/equations.md section 8 and docs/reliability.md. Target code: a board
// that knows its motor and power stage configures itself with this function at init, and every
// host tool (the scenario reader, afodrive-design --emit-config, the PIL recording, the C2000
// build) takes its defaults from it, so there is one definition of each rule. A scenario or a
// configuration file may then override single fields (firmware/config_fields.h lists them).
#include <stdint.h>

#include "firmware/drive_config.h"
#include "numeric/scalar.h"

namespace afo {
namespace fw {

namespace default_rules {
// Magnetising current [A peak] at rated flux: rated_flux / lm, or the saturation table's.
inline float rated_magnetising_current(const MotorConfig& m) { return magnetising_current_of(m, m.rated_flux); }
// Torque per torque-producing current at rated flux [N m per A peak]: T = 1.5 p (Lm/Lr) lam i_q.
inline float torque_constant(const MotorConfig& m) {
  return 1.5f * static_cast<float>(m.pole_pairs) * m.lm / m.lr * m.rated_flux;
}
inline float rotor_time_constant(const MotorConfig& m) { return m.lr / m.rr; }
// n = Lm / (Lr L_sigma) [1/H] (docs/equations.md section 1): the observer's speed sensitivity.
inline float observer_n(const MotorConfig& m) { return m.lm / (m.lr * (m.ls - m.lm * m.lm / m.lr)); }
// The speed-adaptation loop gain Kp n [1/s] (docs/equations.md 8.8): eps_n = eps / |lam_hat|^2
// responds to a speed error as n dw / (s + R_sigma / L_sigma) (eq. (21) with the flux divided
// out), so Kp n sets the adaptation's crossover for every motor: 870.08 1/s, the gains validated
// on the paper's motor (Kp = 300 at its n = 2.90025 1/H), held for every motor.
const float kSpeedAdaptationLoopGain = 870.075867f;
// The low-speed speed loop's bandwidth is this many times below the adaptation's crossover.
const float kLowSpeedLoopSeparation = 7.2f;
// Ki / Kp [1/s]: the PI zero of the speed adaptation, a decade below its crossover.
const float kSpeedAdaptationZero = 100.0f;
// The Rs adaptation is kept 20 x slower than the speed adaptation's PI zero (docs/equations.md
// section 11: speed and Rs separate only if Rs is much slower): 5 1/s.
const float kRsAdaptationSlowdown = 20.0f;
// Quasi-steady operation: the dynamic torque J |d omega/dt| below this fraction of the rated
// torque (0.93 %: 20 rad/s^2 on the paper motor, where the Rs gate was validated).
const float kQuasiSteadyTorqueFraction = 0.009333f;
// The slow tasks (firmware/drive.h: speed loop, stall check, flux reference and limits,
// current balance) run every N ISRs, N h per step (docs/equations.md 8.9): N is the largest that
// keeps the fastest of them, the low-speed speed loop's double pole a_low, at most 0.05 rad per
// step (N h a_low <= 0.05: the hold's delay N h / 2 costs 1.4 degrees of phase at its crossover
// 2 a_low), and at most kSlowTaskMaxDivisor. At 10 kHz on every motor (a_low = Kp n / 7.2 =
// 121 rad/s) N = 4: 2.5 kHz.
const float kSlowTaskStepAngle = 0.05f;
const int16_t kSlowTaskMaxDivisor = 8;
inline int16_t slow_task_divisor(float pwm_frequency, float fastest_slow_pole) {
  const float n = kSlowTaskStepAngle * pwm_frequency / num::max_of(fastest_slow_pole, 1.0f);
  if (!(n >= 2.0f)) return 1;
  if (!(n < static_cast<float>(kSlowTaskMaxDivisor))) return kSlowTaskMaxDivisor;
  return static_cast<int16_t>(n);
}
// The Rs adaptation's upper stator-frequency gate (docs/equations.md 8.8). The law sees Rs only
// through the Rs drop Rs |i| in a stator voltage of about omega_e |lam|; an inductance error eps
// (main-flux saturation, a magnetising inductance taken from a data sheet) puts an error of about
// eps omega_e |lam| into the same voltage, which the law reads as an Rs error of
//     dRs / Rs ~ eps omega_e |lam| / (Rs |i|).
// Holding that below kRsGateErrorFraction for an inductance error of kRsGateInductanceError at the
// rated point gives  omega_e < (fraction / eps) Rs |i_rated| / lam_rated  (5 x the frequency at
// which the Rs drop equals the back-EMF). Measured on motulator_2p2kw (saturating, the observer's
// flux 8 % below the plant's at rated speed): Rs_hat ran from nominal to its 2 x clamp at 315 rad/s,
// where the formula gives dRs/Rs = 0.9. Above the gate Rs matters little to the speed estimate
// (d omega_hat / d Rs_hat = Rr / (Lm^2 omega_e), docs/equations.md section 11): frozen there.
const float kRsGateInductanceError = 0.1f;
const float kRsGateErrorFraction = 0.5f;
inline float rated_current(const MotorConfig& m) {
  const float i_d = rated_magnetising_current(m);
  const float i_q = m.rated_torque / torque_constant(m);
  return num::sqrt(i_d * i_d + i_q * i_q);
}
inline float rs_max_stator_frequency(const MotorConfig& m) {
  return kRsGateErrorFraction / kRsGateInductanceError * m.rs * rated_current(m) / m.rated_flux;
}
inline float quasi_steady_accel(const MotorConfig& m) {
  return kQuasiSteadyTorqueFraction * m.rated_torque / m.inertia;
}
// Overcurrent trip [A peak]: 1.4 x the current limit. The current ADC must read it (the
// scenario reader rejects a smaller full scale).
inline float overcurrent_trip(float max_current) { return 1.4f * max_current; }
// The DC link's maximum [V]: the overvoltage trip level, 1.4 x nominal (a regenerating drive
// without a chopper rises to it). The DC-link ADC must read it.
inline float dc_link_max(float vdc_nominal) { return 1.4f * vdc_nominal; }
}  // namespace default_rules

inline DriveConfig default_drive_config(const MotorConfig& motor, const BoardConfig& board) {
  DriveConfig c = DriveConfig();  // value-initialised: a field no rule sets is 0, never garbage
  c.mode = kModeSensorless;
  c.motor = motor;
  c.board = board;
  const MotorConfig& m = motor;
  const float t_r = default_rules::rotor_time_constant(m);

  // Control design targets (docs/equations.md section 8).
  ControlDesign& ctl = c.control;
  ctl.current_bandwidth = 6.28318531f * 250.0f;  // 250 Hz
  ctl.speed_bandwidth = 20.0f;
  ctl.torque_limit = 2.0f * m.rated_torque;
  ctl.max_accel = 0.0f;
  ctl.magnetise_time = num::max_of(0.1f, 8.0f * t_r);
  ctl.voltage_margin = 0.95f;
  // Width of the smooth dead-time characteristic: 5 mA for the paper motor (scaled with the
  // current rating). Measured on paper_fig12/13 (realistic): 2-15 mA give 0.22-0.28 rad/s worst
  // segment error at 3 rad/s, 25 mA 0.33, 50 mA 0.40, 100 mA 0.79 (when the value was chosen).
  ctl.deadtime_current_band = 0.005f * m.max_current / 2.5f;
  ctl.deadtime_compensation = board.dead_time > 0.0f || board.device_drop > 0.0f;
  ctl.encoder_bandwidth = 300.0f;
  // Field weakening is designed at the torque limit (docs/equations.md 8.3): the feed-forward
  // flux leaves the voltage for the largest torque the speed loop may ask at every speed, and the
  // slow trim loop only corrects parameter error. Designed at the rated torque, a demand above it
  // at high speed ran out of voltage before the trim could follow: on krause_2p2kw the end of the
  // ramp to 1.5 x rated speed at rated power let the trim raise the flux, the next torque demand
  // saturated the voltage, the current loop lost the torque current and the speed fell 58 rad/s
  // (the zoo, docs/results.md). Designed at half the rated torque, the trim had to take 6..17 % of
  // the flux off at 1.5 x rated speed and rated power.
  ctl.fw_design_torque = ctl.torque_limit;
  // Current-sensor gain mismatch learnt from i_a + i_b + i_c = 0 (control/current_balance.h):
  // 0.5 s, slow against the current loop and the estimator, a few electrical periods at 1 Hz.
  ctl.current_balance_time = 0.5f;
  // A faster speed loop near zero speed keeps the sensorless equilibrium stable under an observer
  // Rs error (docs/equations.md 8.2), blended to the design bandwidth between 20 and 40 rad/s
  // mechanical. Its bandwidth is tied to the speed adaptation's crossover Kp n (which the gains
  // below hold for every motor): 1/7.2 of it, 121 rad/s, inside the window (about 100..180 rad/s)
  // where tools/analysis/fig11_equilibria.py finds the paper motor's +20 % Rs equilibrium stable.
  // (5 / T_r, the rule before, gave 20..57 rad/s on the motors with a long rotor time constant:
  // the Fig. 14 hold ran away on motors/fitzgerald_7p5kw.toml.)
  ctl.speed_bandwidth_low_speed = default_rules::kSpeedAdaptationLoopGain / default_rules::kLowSpeedLoopSeparation;
  ctl.low_speed_limit = 20.0f;
  ctl.low_speed_blend = 20.0f;
  ctl.speed_decimation = default_rules::slow_task_divisor(
      board.pwm_frequency, num::max_of(ctl.speed_bandwidth_low_speed, ctl.speed_bandwidth));
  // Regenerating at the speed where the slip cancels the rotor frequency, the stator frequency
  // would be zero and the speed unobservable; the flux is lowered to hold it at 0.3 of the slip
  // (docs/equations.md 8.10). At rated torque on the paper motor: 5.8 rad/s electrical, about
  // three times the half-width of the band the closed-loop maps lose over 30 s without it
  // (docs/sweep.md), for a flux dip to 0.88 of rated.
  ctl.zero_frequency_margin = 0.3f;

  // Estimator (docs/equations.md sections 4-7): the stabilised gain (7.3) with the low-speed
  // speed-loop bandwidth above holds Fig. 11's zero-speed equilibrium under a 20 % Rs error.
  EstimatorDesign& est = c.estimator;
  est.pole_factor = 1.0f;
  est.slip_margin = 1.2f;
  // Speed adaptation (docs/equations.md 8.8): the loop gain Kp n and the PI zero Ki / Kp held.
  const float n = default_rules::observer_n(m);
  est.speed_kp = default_rules::kSpeedAdaptationLoopGain / n;
  est.speed_ki = est.speed_kp * default_rules::kSpeedAdaptationZero;
  est.rs_kp = 0.0f;
  est.rs_ki = default_rules::kSpeedAdaptationZero / default_rules::kRsAdaptationSlowdown;  // [1/s]
  est.rs_min_rel = 0.5f;
  est.rs_max_rel = 2.0f;
  est.rs_enable_torque_current = 0.1f * m.rated_torque / default_rules::torque_constant(m);
  est.rs_enable_stator_frequency = 1.0f;
  est.rs_max_stator_frequency = default_rules::rs_max_stator_frequency(m);
  est.rs_initial_rel = 1.0f;
  est.rs_max_accel = default_rules::quasi_steady_accel(m);
  est.min_flux_rel = 0.2f;
  est.max_flux_rel = 3.0f;
  est.divergence_ratio = 0.5f;
  est.divergence_time = 0.2f;

  // Protection (docs/reliability.md).
  ProtectionConfig& pr = c.protection;
  pr.overcurrent = default_rules::overcurrent_trip(m.max_current);
  pr.vdc_max = num::min_of(0.95f * board.vdc_full_scale, default_rules::dc_link_max(board.vdc_nominal));
  pr.vdc_min = 0.5f * board.vdc_nominal;
  pr.overspeed = 1.2f * m.max_speed;
  pr.stall_speed_error = 0.05f * m.max_speed;
  pr.stall_min_accel = default_rules::quasi_steady_accel(m);
  pr.stall_time = 0.5f;
  // Open phase: 0.25 x the rated magnetising current on a phase's reference, 3 ms.
  pr.open_phase_current = 0.25f * default_rules::rated_magnetising_current(m);
  pr.open_phase_time = 3e-3f;
  // Current-sum plausibility: 5 % of the current limit (+ 5 % of the largest phase current), 1 ms.
  pr.current_sum_max = 0.05f * m.max_current;
  pr.current_sum_time = 1e-3f;
  // ISR deadline: the PWM period.
  pr.isr_budget = 1.0f / board.pwm_frequency;
  // Rs adaptation at its clamp for 0.5 s.
  pr.rs_clamp_time = 0.5f;
  return c;
}

}  // namespace fw
}  // namespace afo

#endif
