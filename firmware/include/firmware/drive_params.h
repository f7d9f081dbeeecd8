#ifndef AFODRIVE_FIRMWARE_DRIVE_PARAMS_H
#define AFODRIVE_FIRMWARE_DRIVE_PARAMS_H
// Per-unit coefficients of every block, computed once at init from DriveConfig (float math, no
// ISR cost), then converted to the scalar type T of the build.
#include <math.h>

#include "control/current_balance.h"
#include "control/current_controller.h"
#include "control/encoder_speed.h"
#include "control/flux_reference.h"
#include "control/magnetising_curve.h"
#include "control/zero_frequency_guard.h"
#include "control/modulator.h"
#include "control/rotor_flux_model.h"
#include "control/speed_controller.h"
#include "control/voltage_limit.h"
#include "estimator/adaptive_flux_observer.h"
#include "firmware/drive_config.h"
#include "firmware/identify/identify_params.h"
#include "firmware/per_unit.h"
#include "firmware/scalar_groups.h"

namespace afo {
namespace fw {

// The slow tasks (firmware/drive.h, docs/equations.md 8.9), each run once per slow-task period in
// its own slot.
enum SlowTask {
  kSlowTaskSpeed = 0,      // speed PI and stall check
  kSlowTaskLimits = 1,     // flux reference with field weakening, voltage and current limits of i_q
  kSlowTaskBalance = 2,    // current-sensor gain mismatch
  kSlowTaskOpenPhase = 3,  // the open-phase rule (protection/open_phase.h)
  kSlowTaskSaturation = 4, // the Lm-dependent coefficients at the present flux (firmware/saturation_schedule.h)
  kSlowTaskCount = 5
};
// The slot of each task in a period of four ISRs; with N below four, slot mod N. (The observer's Rs
// law stays at the full rate: subsampled, with its gain for the period, its estimate's noise doubled
// at N = 4, and the low-speed speed estimate with it.) The saturation schedule shares the current
// balance's slot, the lightest (it runs only on a motor with a saturation table).
const int16_t kSlowTaskSlot[kSlowTaskCount] = {0, 1, 2, 3, 2};

// The coefficients that depend on the magnetising inductance, at knot k of the saturation table
// with the static inductance Lm_k = lam_k / i_k there (docs/equations.md 8.11); the drive
// interpolates them in the flux between knots (firmware/saturation_schedule.h).
template <typename T>
struct SaturationKnot {
  T flux_model_decay;          // 1 - exp(-h / T_r,k), T_r,k = (Lm_k + L_lr) / R_r
  T slip_gain;                 // (Lm_k / T_r,k) I_b / (psi_b omega_b)
  T torque_per_current_flux;   // Lm_k / (Lm_k + L_lr)
  est::ObserverModel<typename EstimatorScalar<T>::type> observer;
};

template <typename T>
struct DriveParams {
  ControlMode mode;
  PerUnitBase base;
  // measurement scaling
  T current_per_count;         // [pu per count]
  T current_per_count_fine;    // current_per_count / calibration_samples (offset remainder)
  T vdc_per_count;             // [pu per count]
  uint16_t adc_max;
  uint16_t pwm_period_counts;
  int16_t calibration_samples;
  int32_t magnetise_steps;
  int16_t speed_decimation;    // slow-task period in ISRs, N (firmware/drive.h, SlowTask)
  int16_t slow_task_slot[kSlowTaskCount];  // kSlowTaskSlot mod N
  // blocks
  ctl::CurrentControllerParams<T> current;
  ctl::SpeedControllerParams<T> speed;
  ctl::RotorFluxModelParams<T> flux_model;
  ctl::FluxReferenceParams<T> flux_ref;
  ctl::ZeroFrequencyParams<T> zero_frequency;
  ctl::VoltageLimitParams<T> voltage_limit;
  ctl::ModulatorParams<T> modulator;
  ctl::CurrentBalanceParams<T> current_balance;
  ctl::EncoderSpeedParams<T> encoder;
  identify::IdentifyParams identify;  // the identification run (firmware/identify/)
  // The estimator group's scalar (firmware/scalar_groups.h).
  est::ObserverParams<typename EstimatorScalar<T>::type> observer;
  typename EstimatorScalar<T>::type rs_nominal;   // [pu]
  typename EstimatorScalar<T>::type rs_initial;   // observer's initial belief [pu]
  T torque_per_current_flux;   // Lm/Lr: T' = (Lm/Lr) lam' i_q'
  T torque_limit;              // [pu]
  T max_current;               // [pu]
  T speed_to_angle;            // omega_b h: electrical angle per step at 1 pu
  T vf_volts_per_speed;        // V/f slope [pu voltage per pu speed]
  T vf_boost;                  // [pu]
  // protection
  float speed_ref_max;         // [rad/s mech] the command's speed reference is clamped to it (motor max_speed)
  float current_ref_max;       // [A] and its current references (motor max_current)
  T overcurrent;               // [pu]
  T vdc_max, vdc_min;          // [pu]
  T overspeed;                 // [pu electrical]
  T stall_speed_error;         // [pu]
  T stall_min_accel;           // [pu per speed-loop step]
  T stall_filter;              // h_speed / tau
  T speed_feedback_filter;     // 1 - exp(-h / tau_f) per ISR, the speed PI's feedback low-pass
  int32_t stall_steps;         // speed-loop steps
  T open_phase_current;        // [pu]
  T open_phase_filter;         // N h / (1 / alpha_c + 1.5 h): the current loop's response per slow-task period
  int32_t open_phase_steps;    // informative samples (one per slow-task period), 0 = off
  T current_sum_max;           // [pu]
  T current_sum_rel;           // fraction of the largest phase current added to the threshold
  int32_t current_sum_steps;   // ISR periods, 0 = off
  uint32_t isr_budget_ticks;   // ISR duration limit in HAL timer ticks (isr.h), 0 = off
  int32_t rs_clamp_steps;      // ISR periods with Rs adaptation at its clamp that trip, 0 = off
  // Main-flux saturation: the curve (points 0 = linear, lm) and the coefficients at its knots.
  // Last, like DriveState::saturation: the knots are large, and the fields every ISR reads must
  // stay within the Cortex-M4's load offsets from the parameters' base (VLDR reaches 1020 bytes).
  ctl::MagnetisingCurveParams<T> magnetising;
  SaturationKnot<T> saturation_knot[ctl::kMagnetisingCurvePoints];
};

// Flux-trim integral gain times the rotor time constant (see make_drive_params).
const float kFluxTrimGainTr = 2.5f;
// The speed PI's feedback low-pass has its corner this many times above the loop's bandwidth.
const float kSpeedFeedbackFilterRatio = 8.0f;
// The zero-frequency guard acts above 10 % of rated torque (the Rs adaptation's torque gate).
const float kZeroFrequencyMinTorque = 0.1f;

namespace detail {
// Steady-state stator voltage magnitude in the field frame at rated flux lam, torque te and
// electrical speed omega_e, SI (docs/equations.md section 2 with lam_qr = 0).
inline float steady_voltage(const MotorConfig& m, float lam, float te, float omega_e) {
  const float l_sigma = m.ls - m.lm * m.lm / m.lr;
  const float i_d = lam / m.lm;
  const float i_q = te / (1.5f * static_cast<float>(m.pole_pairs) * (m.lm / m.lr) * lam);
  const float v_d = m.rs * i_d - omega_e * l_sigma * i_q;
  const float v_q = m.rs * i_q + omega_e * (l_sigma * i_d + (m.lm / m.lr) * lam);
  return sqrtf(v_d * v_d + v_q * v_q);
}
}  // namespace detail

// The estimator's motor model in the estimator group's scalar.
template <typename TE>
inline est::ObserverModel<TE> convert_observer_model(const est::ObserverModel<float>& om) {
  est::ObserverModel<TE> o;
  o.step = TE(om.step);
  o.rs_to_gamma = TE(om.rs_to_gamma);
  o.rs_nominal = TE(om.rs_nominal);
  o.r_r = TE(om.r_r);
  o.a2 = TE(om.a2);
  o.n = TE(om.n);
  o.a4 = TE(om.a4);
  o.a5 = TE(om.a5);
  o.b = TE(om.b);
  o.tr_over_h = TE(om.tr_over_h);  // saturates in fixed point; the ISR uses tr_over_h_128
  o.tr_over_h_128 = TE(om.tr_over_h_128);
  o.inv_sigma_tr = TE(om.inv_sigma_tr);
  o.inv_n = TE(om.inv_n);
  o.speed_to_step = TE(om.speed_to_step);
  return o;
}

// The estimator's model of motor m with the inductances lm, ls, lr [H].
inline est::ObserverModel<float> observer_model_of(const MotorConfig& m, const PerUnitBase& b, float h, float lm,
                                                   float ls, float lr) {
  est::MotorModelParams<float> mm;
  mm.rs = m.rs;
  mm.rr = m.rr;
  mm.ls = ls;
  mm.lr = lr;
  mm.lm = lm;
  mm.current_base = b.current;
  mm.flux_base = b.flux;
  mm.voltage_base = b.voltage;
  mm.speed_base = b.speed;
  return est::make_observer_model(mm, h);
}

// Speed PI for a double pole at -a [rad/s] (docs/equations.md 8.2): kp = 2 a J, ki = a^2 J, in
// per unit (torque T_b per mechanical speed omega_b / p_p), ki per speed-loop step h_speed.
template <typename T>
inline ctl::PiGains<T> speed_pi_gains(float a, const MotorConfig& m, const PerUnitBase& b, float h_speed) {
  ctl::PiGains<T> g;
  g.kp = T(2.0f * a * m.inertia * b.mech_speed / b.torque);
  g.ki_step = T(a * a * m.inertia * b.mech_speed / b.torque * h_speed);
  return g;
}

template <typename T>
DriveParams<T> make_drive_params(const DriveConfig& c) {
  typedef typename EstimatorScalar<T>::type TE;
  DriveParams<T> p;
  const PerUnitBase b = make_per_unit_base(c);
  const MotorConfig& m = c.motor;
  const float h = 1.0f / c.board.pwm_frequency;
  const float pp = static_cast<float>(m.pole_pairs);
  const float l_sigma = m.ls - m.lm * m.lm / m.lr;
  const float t_r = m.lr / m.rr;
  const float r_sigma = m.rs + m.rr * (m.lm / m.lr) * (m.lm / m.lr);
  p.mode = static_cast<ControlMode>(c.mode);
  p.base = b;

  const float half_range = static_cast<float>(1L << (c.board.adc_bits - 1));
  p.current_per_count = T(1.0f / half_range);
  p.current_per_count_fine =
      T(1.0f / half_range / static_cast<float>(c.board.calibration_samples > 0 ? c.board.calibration_samples : 1));
  p.adc_max = static_cast<uint16_t>((1L << c.board.adc_bits) - 1);
  p.vdc_per_count = T(c.board.vdc_full_scale / static_cast<float>(p.adc_max) / b.voltage);
  p.pwm_period_counts = c.board.pwm_period_counts;
  p.calibration_samples = c.board.calibration_samples;
  p.magnetise_steps = static_cast<int32_t>(c.control.magnetise_time / h);
  p.speed_decimation = c.control.speed_decimation > 0 ? c.control.speed_decimation : 1;
  // The slow tasks (speed loop, stall check, flux reference and limits, current balance, open-phase
  // rule) run once per slow-task period N h (docs/equations.md 8.9): their gains per step are for it.
  const float h_slow = h * static_cast<float>(p.speed_decimation);
  for (int16_t k = 0; k < kSlowTaskCount; ++k)
    p.slow_task_slot[k] = static_cast<int16_t>(kSlowTaskSlot[k] % p.speed_decimation);

  // Current loop: IMC design kp = a L_sigma, ki = a R_sigma (docs/equations.md). The loop has a
  // delay of 1.5 h (one period of computation, half a period of PWM averaging), which turns the
  // ideal response a/(s + a) into about e^{-1.5 h s} a/(s + a): a time constant of 1/a + 1.5 h.
  // Designing with a = alpha_c / (1 - 1.5 h alpha_c) keeps the stated bandwidth alpha_c.
  const float z_to_pu = 1.0f / b.impedance;
  const float delay = 1.5f * h;
  const float a_c = c.control.current_bandwidth / (1.0f - delay * c.control.current_bandwidth);
  p.current.pi.kp = T(a_c * l_sigma * z_to_pu);
  p.current.pi.ki_step = T(a_c * r_sigma * z_to_pu * h);
  p.current.x_sigma = T(b.speed * l_sigma * z_to_pu);
  p.current.lm_over_lr = T(m.lm / m.lr);

  // Speed loop: double pole at -alpha_s for J s^2 + kp s + ki (docs/equations.md), in per unit:
  // torque T_b per mechanical speed omega_b/p_p.
  const float h_speed = h_slow;
  p.speed.pi = speed_pi_gains<T>(c.control.speed_bandwidth, m, b, h_speed);
  const float a_low = c.control.speed_bandwidth_low_speed;
  p.speed.scheduled = a_low > 0.0f && c.control.low_speed_blend > 0.0f;
  p.speed.pi_low_speed = p.speed.scheduled ? speed_pi_gains<T>(a_low, m, b, h_speed) : p.speed.pi;
  p.speed.low_speed_limit = T(c.control.low_speed_limit / b.mech_speed);
  p.speed.low_speed_blend = T(num::max_of(c.control.low_speed_blend, 1.0e-3f) / b.mech_speed);
  // Speed feedback low-pass: tau_f = 1 / (4 alpha), alpha the larger of the two speed-loop
  // bandwidths (sensorless only; the encoder speed has its own tracking loop).
  {
    const float a_fast = num::max_of(c.control.speed_bandwidth, c.control.speed_bandwidth_low_speed);
    const bool sensorless = c.mode == kModeSensorless;
    p.speed_feedback_filter = T(sensorless ? 1.0f - expf(-h * kSpeedFeedbackFilterRatio * a_fast) : 1.0f);
  }
  p.speed.max_accel_step = T(c.control.max_accel * h_speed / b.mech_speed);

  p.flux_model.decay = T(1.0f - expf(-h / t_r));
  p.flux_model.lm_pu = T(m.lm * b.current / b.flux);
  p.flux_model.slip_gain = T(m.lm / t_r * b.current / (b.flux * b.speed));
  p.flux_model.min_flux = T(0.05f * m.rated_flux / b.flux);
  // Main-flux saturation (docs/equations.md 8.11): the curve in per unit, and at each knot the
  // coefficients of the static inductance there.
  p.magnetising = ctl::MagnetisingCurveParams<T>();
  p.magnetising.points = usable_saturation_points(m);
  {
    float lam_prev = 0.0f, i_prev = 0.0f;
    for (int16_t k = 0; k < p.magnetising.points; ++k) {
      const float lam = m.saturation_flux[k] / b.flux;
      const float i_m = m.saturation_current[k] / b.current;
      p.magnetising.flux[k] = T(lam);
      p.magnetising.current[k] = T(i_m);
      p.magnetising.slope[k] = T((i_m - i_prev) / (lam - lam_prev));
      p.magnetising.inv_span[k] = T(1.0f / (lam - lam_prev));
      if (k == 0) p.magnetising.lm_first = T(lam / i_m);
      lam_prev = lam;
      i_prev = i_m;
      const float lm_k = m.saturation_flux[k] / m.saturation_current[k];
      const float t_rk = (lm_k + (m.lr - m.lm)) / m.rr;
      SaturationKnot<T>& knot = p.saturation_knot[k];
      knot.flux_model_decay = T(1.0f - expf(-h / t_rk));
      knot.slip_gain = T(lm_k / t_rk * b.current / (b.flux * b.speed));
      knot.torque_per_current_flux = T(lm_k / (lm_k + (m.lr - m.lm)));
      knot.observer = convert_observer_model<TE>(observer_model_of(m, b, h, lm_k, lm_k + (m.ls - m.lm), lm_k + (m.lr - m.lm)));
    }
  }

  // Field weakening starts where the steady voltage at rated flux and the design torque reaches
  // the usable circle at the nominal DC link (bisection on omega_e, init only).
  const float v_usable = c.board.vdc_nominal * 0.577350269f * c.control.voltage_margin;
  float w_lo = 0.0f, w_hi = 20.0f * b.speed;
  if (detail::steady_voltage(m, m.rated_flux, c.control.fw_design_torque, 0.0f) >= v_usable) w_hi = 0.0f;
  for (int16_t it = 0; it < 60 && w_hi > 0.0f; ++it) {
    const float w_mid = 0.5f * (w_lo + w_hi);
    if (detail::steady_voltage(m, m.rated_flux, c.control.fw_design_torque, w_mid) < v_usable) w_lo = w_mid;
    else w_hi = w_mid;
  }
  p.flux_ref.rated_flux = T(m.rated_flux / b.flux);
  p.flux_ref.min_flux = T(0.2f * m.rated_flux / b.flux);
  p.flux_ref.voltage_margin = T(0.98f);
  // The voltage loop's flux trim acts through the rotor flux, which follows its reference with
  // the rotor time constant: its integral gain is 2.5 / T_r [flux pu per voltage pu per s]
  // (docs/equations.md 8.3; 61 1/s on the paper motor, T_r = 41 ms, 20.5 on
  // motors/generic_2p2kw.toml, 6.9 on motors/chapman_75kw.toml). 20 1/s for every motor, with the
  // field weakening designed at half the rated torque, let generic_2p2kw cycle 140..151 rad/s at
  // rated load and speed; 0.82 / T_r stopped that but left the 18.5 and 75 kW motors 14..20 rad/s
  // short at 1.5 x rated speed.
  p.flux_ref.trim_gain_step = T(kFluxTrimGainTr / t_r * h_slow);
  p.flux_ref.omega_fw = T(w_lo / b.speed);
  // Zero-frequency guard (docs/equations.md 8.10): omega_s0 = (Lm/T_r) i_q / lam_rated with
  // i_q = T / ((Lm/Lr) lam_rated), per unit.
  {
    const float lam_pu = m.rated_flux / b.flux;
    const float k = c.control.zero_frequency_margin;
    p.zero_frequency.slip_per_torque = T(m.lm / t_r * b.current / (b.flux * b.speed) / (m.lm / m.lr * lam_pu * lam_pu));
    p.zero_frequency.margin = T(k);
    p.zero_frequency.hand_over = T(1.0f + 1.5f * k);
    p.zero_frequency.release = T(1.0f + k);
    p.zero_frequency.band_start = T(1.0f - k);
    p.zero_frequency.filter = T(1.0f - expf(-h_slow / t_r));  // a slow task (kSlowTaskLimits)
    p.zero_frequency.min_slip = p.zero_frequency.slip_per_torque * T(kZeroFrequencyMinTorque * m.rated_torque / b.torque);
  }

  const float l_to_pu = b.current / b.flux;
  p.voltage_limit.ls = T(m.ls * l_to_pu);
  p.voltage_limit.l_sigma = T(l_sigma * l_to_pu);
  p.voltage_limit.lm_over_ls = T(m.lm / m.ls);
  p.voltage_limit.rs = T(m.rs * z_to_pu);
  p.voltage_limit.min_speed = T(0.05f);
  p.voltage_limit.filter = T(h_slow / 2.0e-3f);  // 2 ms

  p.modulator.dead_time_fraction = T(c.board.dead_time * c.board.pwm_frequency);
  p.modulator.device_drop = T(c.board.device_drop / b.voltage);
  p.modulator.current_band = T(c.control.deadtime_current_band / b.current);
  p.modulator.max_modulation = T(c.control.voltage_margin);
  p.modulator.compensate = c.control.deadtime_compensation;
  p.current_balance.enabled = c.control.current_balance_time > 0.0f;
  {
    const float tau = p.current_balance.enabled ? c.control.current_balance_time : 1.0f;
    const float scale = static_cast<float>(ctl::kCurrentBalanceScale);
    p.current_balance.step = T(scale * 2.0f * h_slow / tau);
    p.current_balance.offset_step = T(scale * h_slow / tau);
    const float i_min = 0.05f * c.motor.max_current / b.current;  // 5 % of the current limit
    p.current_balance.min_current_sq = T(i_min * i_min);
    p.current_balance.limit = T(scale * 0.05f);
    p.current_balance.significant = T(scale * 3e-4f);  // 0.03 % mismatch; the estimate's noise is ~1e-4
  }

  const float a_e = c.control.encoder_bandwidth;
  p.encoder.rad_per_count = T(6.28318531f / (4.0f * static_cast<float>(c.board.encoder_lines)));
  p.encoder.kp = T(2.0f * a_e * h);
  p.encoder.ki = T(a_e * h * a_e * h);
  p.encoder.step_to_speed = T(pp / (b.speed * h));
  p.encoder.pole_pairs = m.pole_pairs;

  // Estimator.
  const est::ObserverModel<float> om = observer_model_of(m, b, h, m.lm, m.ls, m.lr);
  p.observer.model = convert_observer_model<TE>(om);
  // The knots a linear motor does not use hold its constant coefficients (never read).
  for (int16_t k = p.magnetising.points; k < ctl::kMagnetisingCurvePoints; ++k) {
    p.saturation_knot[k].flux_model_decay = p.flux_model.decay;
    p.saturation_knot[k].slip_gain = p.flux_model.slip_gain;
    p.saturation_knot[k].torque_per_current_flux = T(m.lm / m.lr);
    p.saturation_knot[k].observer = p.observer.model;
  }
  const EstimatorDesign& e = c.estimator;
  p.observer.pole_factor = TE(e.pole_factor);
  const float slip_max = m.rr * c.control.torque_limit / (1.5f * pp * m.rated_flux * m.rated_flux);
  p.observer.slip_margin_step = TE(e.slip_margin * slip_max * h);
  // eps_n' = eps_n psi_b / I_b and omega' = omega / omega_b (docs/equations.md).
  const float speed_gain_scale = b.current / (b.flux * b.speed);
  p.observer.speed.kp = TE(e.speed_kp * speed_gain_scale);
  p.observer.speed.ki_step = TE(e.speed_ki * speed_gain_scale * h);
  p.observer.speed.min_flux_sq = TE((e.min_flux_rel * m.rated_flux / b.flux) * (e.min_flux_rel * m.rated_flux / b.flux));
  p.observer.speed.max_speed = TE(1.5f * m.max_speed * pp / b.speed);
  p.rs_nominal = TE(om.rs_nominal);
  p.rs_initial = TE(om.rs_nominal * e.rs_initial_rel);
  p.observer.rs.min_sin_angle = TE(0.1f);
  // Quasi-steady gate: speed estimate changing by less than e.rs_max_accel [rad/s^2 mech].
  p.observer.rs.max_speed_change = TE(e.rs_max_accel * pp / b.speed * h);
  p.observer.rs.change_filter = TE(h / 0.02f);
  // The decoupled law's error signal is already an Rs error in per unit: its gains are
  // dimensionless and a rate.
  p.observer.rs.kp = TE(e.rs_kp);
  p.observer.rs.ki_step = TE(e.rs_ki * h);
  p.observer.rs.rs_min = TE(om.rs_nominal * e.rs_min_rel);
  p.observer.rs.rs_max = TE(om.rs_nominal * e.rs_max_rel);
  p.observer.rs.min_torque_current = TE(e.rs_enable_torque_current / b.current);
  p.observer.rs.min_stator_frequency = TE(e.rs_enable_stator_frequency / b.speed);
  p.observer.rs.max_stator_frequency = TE(e.rs_max_stator_frequency / b.speed);
  const float max_flux = e.max_flux_rel * m.rated_flux / b.flux;
  p.observer.max_flux_sq = TE(max_flux * max_flux);
  p.observer.innovation_filter = TE(h / 0.02f);
  p.observer.divergence_ratio_sq = TE(e.divergence_ratio * e.divergence_ratio);
  p.observer.min_current_sq = TE((0.1f * m.rated_flux / m.lm / b.current) * (0.1f * m.rated_flux / m.lm / b.current));
  p.observer.divergence_steps = static_cast<int32_t>(e.divergence_time / h);

  p.torque_per_current_flux = T(m.lm / m.lr);
  p.torque_limit = T(c.control.torque_limit / b.torque);
  p.max_current = T(m.max_current / b.current);
  p.speed_to_angle = T(b.speed * h);
  const float v_rated = m.rated_voltage_ll_rms * 0.816496581f;  // peak phase
  p.vf_volts_per_speed = T(v_rated / b.voltage);
  p.vf_boost = T(m.rs * m.rated_flux / m.lm / b.voltage);

  p.speed_ref_max = m.max_speed;
  p.current_ref_max = m.max_current;
  p.overcurrent = T(c.protection.overcurrent / b.current);
  p.vdc_max = T(c.protection.vdc_max / b.voltage);
  p.vdc_min = T(c.protection.vdc_min / b.voltage);
  p.overspeed = T(c.protection.overspeed * pp / b.speed);
  p.stall_speed_error = T(c.protection.stall_speed_error * pp / b.speed);
  p.stall_min_accel = T(c.protection.stall_min_accel * pp / b.speed * h_speed);
  p.stall_filter = T(h_speed / 0.05f);
  p.stall_steps = static_cast<int32_t>(c.protection.stall_time / h_speed);
  p.open_phase_current = T(c.protection.open_phase_current / b.current);
  // A slow task (firmware/drive.h): samples once per slow-task period.
  p.open_phase_steps = static_cast<int32_t>(c.protection.open_phase_time / h_slow + 0.5f);
  // The current loop's closed-loop time constant 1 / alpha_c + 1.5 h (docs/equations.md 8.1).
  p.open_phase_filter = T(h_slow / (1.0f / c.control.current_bandwidth + delay));
  // At least 4 counts: three channels' quantisation alone can leave 1.5 counts in the sum.
  const float sum_max = c.protection.current_sum_max / b.current;
  p.current_sum_max = T(sum_max > 4.0f / half_range ? sum_max : 4.0f / half_range);
  p.current_sum_rel = T(0.05f);
  p.current_sum_steps = static_cast<int32_t>(c.protection.current_sum_time / h + 0.5f);
  // ISR budget in ticks of the HAL's counter; no counter (frequency 0) or no budget: off.
  const float budget_ticks = c.protection.isr_budget * c.board.timer_frequency;
  p.isr_budget_ticks = !(budget_ticks >= 1.0f) ? 0u
                       : budget_ticks > 4.0e9f ? static_cast<uint32_t>(4000000000UL)
                                              : static_cast<uint32_t>(budget_ticks + 0.5f);
  p.rs_clamp_steps = static_cast<int32_t>(c.protection.rs_clamp_time / h + 0.5f);
  p.identify = identify::make_identify_params(c, b);
  return p;
}

}  // namespace fw
}  // namespace afo

#endif
