#ifndef AFODRIVE_FIRMWARE_DRIVE_H
#define AFODRIVE_FIRMWARE_DRIVE_H
// The drive: one pure step per PWM period. Inputs are the raw ADC frame, the encoder count and
// the command; outputs are the compare values. Everything else lives in DriveState, which a test
// constructs; no clock, no globals, no statics.
//
// State machine: idle -> calibrating (ADC offsets, PWM off) -> magnetising (flux built at zero
// torque, frame frozen) -> running; any trip -> fault (PWM off, latched until cleared).
#include <stdint.h>

#include "control/current_controller.h"
#include "control/encoder_speed.h"
#include "control/flux_reference.h"
#include "control/modulator.h"
#include "control/rotor_flux_model.h"
#include "control/speed_controller.h"
#include "control/transforms.h"
#include "estimator/adaptive_flux_observer.h"
#include "numeric/convert.h"
#include "firmware/drive_command.h"
#include "firmware/drive_params.h"
#include "firmware/faults.h"
#include "firmware/identify/identify_state.h"
#include "firmware/protection.h"
#include "firmware/saturation_schedule.h"
#include "firmware/state_id.h"
#include "hal/hal_types.h"

namespace afo {
namespace fw {

// One sample of the trip snapshot (per unit, as the ISR saw it).
template <typename T>
struct SnapshotSample {
  T i_phase[3];                  // measured phase currents [pu]
  T vdc;                         // [pu]
  T omega_r;                     // speed used by the control [pu electrical], of the previous ISR
  num::Complex<T> v_pending;     // voltage applied over this period [pu, alpha-beta]
  int16_t state;                 // DriveStateId at the start of the ISR
};

enum { kSnapshotLength = 32 };   // samples kept; frozen by the trip (3.2 ms at 10 kHz)

template <typename T>
struct DriveState {
  DriveStateId id;
  FaultCode fault;
  int32_t counter;               // steps in the present state
  int32_t offset_sum[3];
  int32_t offset[3];             // calibrated zero-current codes (16-bit converters: up to 65535)
  T offset_fine[3];              // the calibration's remainder below one code [pu], in [0, 1) count
  bool calibrated;
  int16_t speed_divider;         // slow-task slot of this ISR, 0 .. speed_decimation - 1 (SlowTask)
  // control
  T theta_e;                     // field angle at this sample [rad]
  // Sensorless: e^{j theta_e} for the next sample, the present one rotated by that period's
  // angle step (control_step); the slot kSlowTaskBalance forms it from theta_e again.
  num::Complex<T> unit_next;
  T theta_slip;                  // sensored: slip angle added to the rotor angle [rad]
  T omega_r;                     // speed used by the control [pu electrical]
  T omega_r_speed_loop;          // omega_r low-passed for the speed PI [pu electrical]
  T omega_e;                     // stator frequency [pu]
  T omega_s;                     // slip [pu]
  T torque_ref;                  // [pu]
  // Sensorless: regenerating in the zero-frequency guard's band (the Rs law freezes), decided with
  // the torque reference in the speed task's slot and held between its slots.
  bool rs_band;
  T flux_ref;                    // [pu]
  num::Complex<T> i_ref;         // [pu, dq]
  // i_ref through the current loop's designed response (a first-order lag of 1 / alpha_c +
  // 1.5 h, docs/equations.md 8.1): the current a healthy machine carries now, which the
  // open-phase rule compares the measurement with (protection/open_phase.h).
  num::Complex<T> i_ref_delivered; // [pu, dq]
  num::Complex<T> i_dq;          // [pu]
  num::Complex<T> v_dq;          // [pu]
  num::Complex<T> i_ab;          // [pu]
  num::Complex<T> v_pending;     // voltage the inverter applies over the coming period [pu, alpha-beta]
  num::Complex<T> loss_pending;  // the dead-time loss the modulator assumed in v_pending [pu, alpha-beta]
  T vdc;                         // [pu]
  T v_mag_sq;                    // |v_dq|^2 of the last command [pu^2]
  // Cache (derived data): the torque-current limit sqrt(I_max^2 - i_d^2) for i_d* = iq_current_max_id.
  T iq_current_max;
  T iq_current_max_id;
  bool iq_current_max_valid;
  // The references' limits, held between their slow-task slots (kSlowTaskLimits).
  T id_ref_flux;                 // i_d* of the flux reference, within the current limit [pu]
  T iq_motoring;                 // |i_q| the voltage allows, motoring and generating [pu]
  T iq_generating;
  T speed_ref;                   // [pu]
  bool clipped;
  ctl::CurrentControllerState<T> current;
  ctl::SpeedControllerState<T> speed;
  ctl::RotorFluxModelState<T> flux_model;
  ctl::FluxReferenceState<T> flux_ref_state;
  ctl::ZeroFrequencyState<T> zero_frequency;
  ctl::VoltageLimitState<T> voltage_limit;
  ctl::EncoderSpeedState<T> encoder;
  ctl::CurrentBalanceState<T> current_balance;  // sensor gain mismatch, kept like the offsets
  est::ObserverState<typename EstimatorScalar<T>::type> observer;  // the estimator group's scalar
  T duty[3];
  // stall detection
  T stall_last_speed;
  T stall_accel;  // filtered speed change per speed-loop step [pu]
  int32_t stall_count;
  // measured phase currents of this sample [pu]
  T i_phase[3];
  // open-phase and current-sensor plausibility (docs/reliability.md)
  int32_t open_phase_count[3];   // informative samples with the phase current near zero
  int32_t current_sum_count;     // leaky count of samples with |i_a + i_b + i_c| too large
  int32_t code_unchanged[3];     // consecutive samples with the same raw code
  int32_t last_code[3];
  int16_t fault_channel;         // phase of an open-phase or stuck-channel trip, else -1
  int32_t rs_clamp_count;        // consecutive ISRs with Rs adaptation enabled and its integral at the clamp
  // ISR timing, measured by the ISR glue (firmware/isr.h) with the HAL's tick counter [ticks]
  uint32_t isr_ticks;            // duration of the last ISR (entry to exit)
  uint32_t isr_ticks_max;        // longest ISR since power-up
  uint32_t overrun_ticks;        // the duration that tripped kFaultIsrOverrun (latched with it), else 0
  // The last kSnapshotLength samples; written every ISR until the trip, so after a trip it holds
  // the samples up to and including the one that tripped. Oldest at snapshot_head.
  SnapshotSample<T> snapshot[kSnapshotLength];
  int32_t snapshot_head;         // next write position
  int32_t snapshot_count;        // valid samples (<= kSnapshotLength)
  identify::IdentifyState identify;  // the identification run and its result record (firmware/identify/)
  // Last: its copy of the observer's model is large, and the fields the ISR reads every sample
  // must stay within the Cortex-M4's load offsets from the state's base (VLDR reaches 1020 bytes;
  // placed among them it cost about 100 instructions per ISR on a linear motor).
  SaturationState<T> saturation;  // the Lm-dependent coefficients at the flux (saturating motors)
  DriveState()
      : id(kStateIdle), fault(kFaultNone), counter(0), calibrated(false), speed_divider(0),
        theta_e(T(0.0f)), unit_next(T(1.0f), T(0.0f)), theta_slip(T(0.0f)), omega_r(T(0.0f)), omega_r_speed_loop(T(0.0f)), omega_e(T(0.0f)), omega_s(T(0.0f)),
        torque_ref(T(0.0f)), rs_band(false), flux_ref(T(0.0f)), vdc(T(0.0f)), v_mag_sq(T(0.0f)), iq_current_max(T(0.0f)),
        iq_current_max_id(T(0.0f)), iq_current_max_valid(false), id_ref_flux(T(0.0f)), iq_motoring(T(0.0f)),
        iq_generating(T(0.0f)), speed_ref(T(0.0f)), clipped(false),
        stall_last_speed(T(0.0f)), stall_accel(T(0.0f)), stall_count(0), current_sum_count(0), fault_channel(-1),
        rs_clamp_count(0), isr_ticks(0u), isr_ticks_max(0u), overrun_ticks(0u), snapshot_head(0), snapshot_count(0) {
    for (int k = 0; k < 3; ++k) {
      offset_sum[k] = 0;
      offset[k] = 0;
      offset_fine[k] = T(0.0f);
      duty[k] = T(0.5f);
      i_phase[k] = T(0.0f);
      open_phase_count[k] = 0;
      code_unchanged[k] = 0;
      last_code[k] = -1;
    }
    for (int n = 0; n < kSnapshotLength; ++n) {
      for (int k = 0; k < 3; ++k) snapshot[n].i_phase[k] = T(0.0f);
      snapshot[n].vdc = T(0.0f);
      snapshot[n].omega_r = T(0.0f);
      snapshot[n].state = 0;
    }
  }
};

// The slow tasks (SlowTask, firmware/drive_params.h): loops that do not need the PWM rate run once
// every p.speed_decimation ISRs (the slow-task period N h, docs/equations.md 8.9), each in its own
// slot of that period (DriveParams::slow_task_slot), so that the longest ISR carries one of them,
// not all. Their gains are designed for N h (make_drive_params). N = 1: all of them in every ISR.

namespace detail {

// The slot of this ISR: the counter runs through 0 .. N - 1 in every state.
template <typename T>
inline int16_t advance_slot(const DriveParams<T>& p, DriveState<T>& s) {
  const int16_t next = static_cast<int16_t>(s.speed_divider + 1);
  s.speed_divider = next >= p.speed_decimation ? static_cast<int16_t>(0) : next;
  return s.speed_divider;
}
template <typename T>
inline bool slow_task_runs(const DriveParams<T>& p, int16_t slot, SlowTask task) {
  return slot == p.slow_task_slot[task];
}

template <typename T>
inline void reset_control(const DriveParams<T>& p, DriveState<T>& s) {
  s.current = ctl::CurrentControllerState<T>();
  s.speed = ctl::SpeedControllerState<T>();
  s.flux_model = ctl::RotorFluxModelState<T>();
  s.flux_ref_state = ctl::FluxReferenceState<T>();
  s.zero_frequency = ctl::ZeroFrequencyState<T>();
  s.voltage_limit = ctl::VoltageLimitState<T>();
  est::observer_reset(p.observer, s.observer, p.rs_initial);
  saturation_reset(p, s.saturation);
  s.theta_e = T(0.0f);
  s.unit_next = num::Complex<T>(T(1.0f), T(0.0f));
  s.theta_slip = T(0.0f);
  s.omega_r = T(0.0f);
  s.omega_r_speed_loop = T(0.0f);
  s.omega_e = T(0.0f);
  s.omega_s = T(0.0f);
  s.torque_ref = T(0.0f);
  s.rs_band = false;
  s.i_ref = num::Complex<T>();
  s.i_ref_delivered = num::Complex<T>();
  s.v_dq = num::Complex<T>();
  s.v_pending = num::Complex<T>();
  s.loss_pending = num::Complex<T>();
  // The next ISR is slot 1, the limits' (with N >= 2): the references are formed before their
  // first use.
  s.speed_divider = 0;
  s.id_ref_flux = T(0.0f);
  s.iq_motoring = T(0.0f);
  s.iq_generating = T(0.0f);
  s.stall_last_speed = T(0.0f);
  s.stall_accel = T(0.0f);
  s.stall_count = 0;
  s.rs_clamp_count = 0;
}

// Field-oriented control for one period, with the estimator's design choices `laws` (the
// product's est::ProductLaws in the firmware); returns false if it tripped.
template <typename T, class Laws>
inline bool control_step(const Laws& laws, const DriveParams<T>& p, DriveState<T>& s, uint32_t encoder,
                         const DriveCommand& cmd, bool magnetising, int16_t slot) {
  const T zero = T(0.0f);
  // Speed and angle feedback. The observer runs in every closed-loop mode (its estimate is the
  // feedback only in sensorless mode), fed with the voltage applied over [k, k+1].
  // The estimator runs in its own signal group's scalar (firmware/scalar_groups.h).
  typedef typename EstimatorScalar<T>::type TE;
  num::Complex<T> v_applied = s.v_pending;
  if (p.modulator.compensate) {
    // The dead-time loss of [k, k+1] depends on the sign of each phase current during that
    // period. The modulator (ISR k-1) could only take it from the current reference, which the
    // current near a zero crossing misses by the loop's tracking error (several mA with noisy
    // ADCs, against a transition of the real loss about 2 mA wide at low voltage). The
    // observer's own current prediction for t_k follows the actual current, not the reference,
    // and is far less noisy than one ADC sample, so the estimator gets the loss of that current.
    v_applied = s.v_pending + s.loss_pending -
                ctl::dead_time_loss_vector(p.modulator, s.vdc, num::convert_complex<T>(s.observer.i_hat));
  }
  est::ObserverInputs<TE> oin;
  oin.i_meas = num::convert_complex<TE>(s.i_ab);
  oin.v_applied = num::convert_complex<TE>(v_applied);
  oin.torque_current = num::convert<TE>(s.i_dq.im);
  oin.stator_frequency = num::convert<TE>(s.omega_e);
  // Sensorless: no speed adaptation while magnetising. The stator frequency is zero then, where
  // the speed is unobservable: adapting it only integrates the model's error (an observer Rs
  // error drifted it by -2.5 rad/s over the second half of magnetising in Fig. 11) and starts the
  // speed loop on a wrong estimate, against a braked rotor. From a running start the estimate
  // is observable again within a slip period. (Adapting over the second half, as before, sent 3 of
  // 6 noise seeds of Fig. 11 to its mirror solution, the same terminal behaviour with Rs a few per
  // cent low and the rotor turning; none with this rule.)
  oin.adapt_speed = !magnetising || p.mode != kModeSensorless;
  // Regenerating near zero stator frequency the Rs law freezes (control/zero_frequency_guard.h;
  // s.rs_band is formed in the speed task's slot, with the torque reference it depends on).
  oin.adapt_rs = cmd.rs_adaptation && !magnetising && !(p.mode == kModeSensorless && s.rs_band);
  // A saturating motor: the observer's model at the present flux (saturation_schedule.h).
  const bool saturating = p.magnetising.points > 0;
  est::observer_step_with(laws, saturating ? s.saturation.observer : p.observer, s.observer, oin);
  if (protection::estimator_check(s)) return false;
  if (protection::rs_clamp_check(p, s, oin.adapt_rs)) return false;
  if (p.mode == kModeSensorless) {
    s.omega_r = num::convert<T>(s.observer.speed.estimate);
  } else {
    ctl::encoder_speed_update(p.encoder, s.encoder, encoder);
    s.omega_r = ctl::encoder_speed_pu(p.encoder, s.encoder);
    const T theta_rotor = T(static_cast<float>(p.encoder.pole_pairs)) * s.encoder.theta;
    s.theta_e = num::wrap_pi(theta_rotor + s.theta_slip);
  }
  if (protection::overspeed_check(p, s)) return false;
  // The speed PI sees the estimate through a low-pass a quarter of the loop's period (drive_params.h):
  // its proportional gain would pass the estimate's ISR-rate noise straight into the torque.
  s.omega_r_speed_loop = s.omega_r_speed_loop + p.speed_feedback_filter * (s.omega_r - s.omega_r_speed_loop);

  // e^{j theta_e}: sensorless, the last ISR's rotation of its own unit vector by the angle step
  // (below), formed from theta_e by sin/cos once per slow-task period so that the rounding of the
  // rotations (a few 1e-8 per step) cannot accumulate; sensored, from the encoder's angle.
  const num::Complex<T> unit = p.mode == kModeSensorless && !slow_task_runs(p, slot, kSlowTaskBalance)
                                   ? s.unit_next
                                   : num::unit_vector(s.theta_e);
  s.i_dq = ctl::park(s.i_ab, unit);
  const ctl::RotorFluxModelParams<T>& flux_model = saturating ? s.saturation.flux_model : p.flux_model;
  ctl::rotor_flux_update(flux_model, s.flux_model, s.i_dq.re);
  const T lam = num::max_of(s.flux_model.lam_r, p.flux_model.min_flux);
  if (saturating && slow_task_runs(p, slot, kSlowTaskSaturation)) {
    saturation_update(p, s.saturation, lam);
    s.observer.gain_plan_valid = false;  // the gain plan belongs to the model
  }
  const T torque_per_current_flux = saturating ? s.saturation.torque_per_current_flux : p.torque_per_current_flux;

  // References. Above base speed the flux and the torque current are bounded by the voltage
  // the inverter can give (control/voltage_limit.h). The flux reference and the limits are slow
  // (the 2 ms frequency filter, the flux trim's 2.5 / T_r, the rotor flux that follows with T_r):
  // a slow task.
  const T v_max = ctl::voltage_limit(p.modulator, s.vdc);
  if (slow_task_runs(p, slot, kSlowTaskLimits)) {
    const ctl::VoltageLimits<T> vl = ctl::voltage_limits(p.voltage_limit, s.voltage_limit, s.omega_e, v_max);
    // |v| of the last command for the flux trim. The trim (<= 0) can only move while it is below
    // zero or the voltage is beyond the margin; otherwise it stays at zero for any |v| inside the
    // margin, so the root (a Q-format one costs about 200 instructions) is taken only then.
    const T v_margin = p.flux_ref.voltage_margin * v_max;
    const T v_mag = s.flux_ref_state.trim < zero || !(s.v_mag_sq < v_margin * v_margin) ? num::sqrt(s.v_mag_sq) : zero;
    s.flux_ref = ctl::flux_reference(p.flux_ref, s.flux_ref_state, s.omega_e, v_mag, v_max, vl.flux_floor);
    // Regenerating near zero stator frequency: less flux, more slip (docs/equations.md 8.10).
    if (p.mode == kModeSensorless && !magnetising)
      s.flux_ref = num::min_of(s.flux_ref, p.flux_ref.rated_flux * ctl::zero_frequency_flux(p.zero_frequency, s.zero_frequency,
                                                                                             s.torque_ref, s.omega_r));
    // The d current of the flux reference, from the saturation curve if the motor has one.
    const T id_flux = num::min_of(ctl::magnetising_current(p.magnetising, p.flux_model.lm_pu, s.flux_ref), p.max_current);
    // The torque current the current limit leaves, sqrt(I_max^2 - i_d*^2): i_d* changes only with
    // the flux reference (field weakening), so the root is cached with the i_d* it belongs to.
    if (!s.iq_current_max_valid || !(s.iq_current_max_id == id_flux)) {
      s.iq_current_max = num::sqrt(num::max_of(p.max_current * p.max_current - id_flux * id_flux, zero));
      s.iq_current_max_id = id_flux;
      s.iq_current_max_valid = true;
    }
    s.id_ref_flux = id_flux;
    ctl::voltage_limited_iq(p.voltage_limit, vl, id_flux, s.iq_current_max, s.iq_motoring, s.iq_generating);
  }
  T id_ref = s.id_ref_flux;
  const T iq_current_max = s.iq_current_max;
  const T iq_motoring = s.iq_motoring, iq_generating = s.iq_generating;
  // At the voltage limit with more than half of the voltage taken by the back-EMF (high speed,
  // field weakening, a hard acceleration near base speed) the current loop cannot follow its
  // reference at the designed response. s.v_mag_sq, s.clipped and s.omega_e are the last period's
  // (|v| below 0.999 v_max compared as its square: no root in the ISR).
  // (At low back-EMF a loop at its limit is what an open phase itself causes.) The open-phase
  // and the stall rule (protection/) do not count such periods.
  // Formed only in the slots of the rules that read it (stall and open phase).
  const bool open_phase_slot = slow_task_runs(p, slot, kSlowTaskOpenPhase);
  const bool speed_slot = slow_task_runs(p, slot, kSlowTaskSpeed);
  const bool loop_limited = (speed_slot || open_phase_slot) && (s.clipped || !(s.v_mag_sq < v_max * v_max * T(0.998001f))) &&
                            !(num::abs(s.omega_e) * lam < T(0.5f) * v_max);
  T iq_ref = zero;
  if (p.mode == kModeCurrent) {
    id_ref = T(cmd.id_ref / p.base.current);
    iq_ref = T(cmd.iq_ref / p.base.current);
  } else if (!magnetising) {
    // The speed loop at the slow-task rate (docs/equations.md 8.9): the speed PI, its torque
    // reference and the torque current i_q* = T* / (k_t lam) within the limits, held between
    // its slots (between them the flux moves by less than 1e-3 of itself, with T_r).
    iq_ref = s.i_ref.im;
    if (speed_slot) {
      // Positive i_q motors at positive stator frequency.
      const bool forward = !(s.omega_e < zero);
      const T iq_hi = forward ? iq_motoring : iq_generating;
      const T iq_lo = -(forward ? iq_generating : iq_motoring);
      s.speed_ref = T(cmd.speed_ref / p.base.mech_speed);
      const T k_t = torque_per_current_flux * lam;
      const T t_lo = num::max_of(-p.torque_limit, k_t * iq_lo);
      const T t_hi = num::min_of(p.torque_limit, k_t * iq_hi);
      s.torque_ref = ctl::speed_control(p.speed, s.speed, s.speed_ref, s.omega_r_speed_loop, t_lo, t_hi);
      if (protection::stall_check(p, s, num::min_of(p.torque_limit, k_t * iq_current_max), loop_limited)) return false;
      iq_ref = num::clamp(num::div(s.torque_ref, k_t), iq_lo, iq_hi);
      s.rs_band = ctl::zero_frequency_band(p.zero_frequency, s.torque_ref, s.omega_r);
    }
  }
  s.i_ref = num::Complex<T>(id_ref, iq_ref);

  // The open-phase rule counts 3 ms of samples: a slow task, its counts and filter for N h.
  if (open_phase_slot && protection::open_phase_check(p, s, unit, loop_limited)) return false;

  // Indirect field orientation: slip from the torque current and the model flux; in the speed
  // modes formed with its torque current, in the speed task's slot, and held with it.
  if (magnetising) s.omega_s = zero;
  else if (p.mode == kModeCurrent || speed_slot) s.omega_s = ctl::slip_frequency(flux_model, iq_ref, lam);
  s.omega_e = s.omega_r + s.omega_s;
  if (magnetising) s.omega_e = zero;

  bool saturated = false;
  s.v_dq = ctl::current_control(p.current, s.current, s.i_ref, s.i_dq, s.omega_e, lam, v_max, saturated);
  s.v_mag_sq = num::norm2(s.v_dq);

  // The voltage computed now is applied over [k+1, k+2]: rotate it to that interval's middle.
  // |advance| stays below 0.1 rad on the paper's motor at 10 kHz (overspeed limit plus slip);
  // the clamp keeps it inside unit_vector_small's range for any motor and PWM frequency.
  const T advance = num::clamp(T(1.5f) * s.omega_e * p.speed_to_angle, T(-0.2f), T(0.2f));
  // e^{j advance} = e^{j 3 d/2} with d = advance / 1.5, the angle step, from one small-angle
  // series: e^{j d/2}, its square e^{j d}, their product. (Only |omega_e| beyond the clamp, far
  // past the overspeed trip, makes d differ from the step of theta_e until the next sin/cos.)
  const num::Complex<T> half_step = num::unit_vector_small(advance * T(0.333333333f));
  const num::Complex<T> step = half_step * half_step;
  const num::Complex<T> unit_v = unit * (step * half_step);
  s.unit_next = unit * step;
  const ctl::ModulatorOutput<T> mod =
      ctl::modulate(p.modulator, ctl::inverse_park(s.v_dq, unit_v), ctl::inverse_park(s.i_ref, unit_v), s.vdc);
  for (int k = 0; k < 3; ++k) s.duty[k] = mod.duty[k];
  s.clipped = mod.clipped;
  s.v_pending = mod.v_applied;
  s.loss_pending = mod.loss;

  // Advance the field angle to the next sample.
  const T d_theta = s.omega_e * p.speed_to_angle;
  if (p.mode == kModeSensorless) s.theta_e = num::wrap_pi(s.theta_e + d_theta);
  else s.theta_slip = num::wrap_pi(s.theta_slip + s.omega_s * p.speed_to_angle);
  return true;
}

template <typename T>
inline void volts_per_hertz_step(const DriveParams<T>& p, DriveState<T>& s, const DriveCommand& cmd) {
  s.speed_ref = T(cmd.speed_ref / p.base.mech_speed);
  s.omega_e = s.speed_ref;
  const T v = p.vf_boost + p.vf_volts_per_speed * num::abs(s.speed_ref);
  s.v_dq = num::Complex<T>(T(0.0f), v);
  const num::Complex<T> unit = num::unit_vector(s.theta_e);
  s.i_dq = ctl::park(s.i_ab, unit);
  const ctl::ModulatorOutput<T> mod =
      ctl::modulate(p.modulator, ctl::inverse_park(s.v_dq, unit), s.i_ab, s.vdc);
  for (int k = 0; k < 3; ++k) s.duty[k] = mod.duty[k];
  s.v_pending = mod.v_applied;
  s.loss_pending = mod.loss;
  s.theta_e = num::wrap_pi(s.theta_e + s.omega_e * p.speed_to_angle);
}

}  // namespace detail
}  // namespace fw
}  // namespace afo

#include "firmware/identify/identify_step.h"

namespace afo {
namespace fw {

// The estimator design choices of the product (est::ProductLaws in the estimator group's scalar).
template <typename T>
struct ProductLaws {
  typedef est::ProductLaws<typename EstimatorScalar<T>::type> type;
};

// One PWM period with the estimator's design choices `laws`. `pwm` receives the compare values
// for the next period.
template <typename T, class Laws>
inline void drive_step_with(const Laws& laws, const DriveParams<T>& p, DriveState<T>& s, const hal::AdcFrame& adc,
                            uint32_t encoder, const DriveCommand& command, hal::PwmCommand& pwm) {
  ++s.counter;
  const int16_t slot = detail::advance_slot(p, s);
  // Measurements in per unit.
  T i_phase[3];
  for (int k = 0; k < 3; ++k) {
    const int32_t code = static_cast<int32_t>(adc.current[k]);
    i_phase[k] = num::times_int(p.current_per_count, code - s.offset[k]) - s.offset_fine[k];
  }
  s.vdc = num::times_int(p.vdc_per_count, static_cast<int32_t>(adc.vdc));
  s.i_ab = ctl::clarke(i_phase[0], i_phase[1], i_phase[2]);
  // Current-sensor gain mismatch (control/current_balance.h): learnt while the drive runs (the
  // current vector rotates), applied to the vector the control and the estimator use; the
  // protection keeps the raw phase currents.
  if (s.id == kStateRunning && detail::slow_task_runs(p, slot, kSlowTaskBalance))
    ctl::current_balance_update(p.current_balance, s.current_balance, i_phase, s.i_ab);
  s.i_ab = ctl::current_balance_correct(p.current_balance, s.current_balance, s.i_ab);
  for (int k = 0; k < 3; ++k) s.i_phase[k] = i_phase[k];
  protection::track_codes(s, adc);
  if (s.id != kStateFault) {
    SnapshotSample<T>& snap = s.snapshot[s.snapshot_head];
    for (int k = 0; k < 3; ++k) snap.i_phase[k] = i_phase[k];
    snap.vdc = s.vdc;
    snap.omega_r = s.omega_r;
    snap.v_pending = s.v_pending;
    snap.state = static_cast<int16_t>(s.id);
    s.snapshot_head = s.snapshot_head + 1 >= kSnapshotLength ? 0 : s.snapshot_head + 1;
    if (s.snapshot_count < kSnapshotLength) ++s.snapshot_count;
  }

  // Protection, every period, before anything is commanded (firmware/protection.h): the
  // command is used only as checked there.
  const DriveCommand cmd = protection::entry_check(p, s, adc, command);

  bool enable = false;
  switch (s.id) {
    case kStateIdle:
      if (cmd.run) {
        s.id = s.calibrated ? kStateMagnetising : kStateCalibrating;
        s.counter = 0;
        for (int k = 0; k < 3; ++k) s.offset_sum[k] = 0;
        detail::reset_control(p, s);
      } else if (cmd.identify) {
        // The identification run, after the ADC offsets are known (firmware/identify/).
        s.id = s.calibrated ? kStateIdentifying : kStateCalibrating;
        s.counter = 0;
        for (int k = 0; k < 3; ++k) s.offset_sum[k] = 0;
        detail::reset_control(p, s);
        identify::identify_start(s.identify, cmd.identify_rotate);
      }
      break;
    case kStateCalibrating:
      for (int k = 0; k < 3; ++k) s.offset_sum[k] += static_cast<int32_t>(adc.current[k]);
      if (s.counter >= p.calibration_samples) {
        // The zero-current code to a fraction of a count: with about one count of noise the mean
        // of the codes resolves the offset to ~1/sqrt(N) count, and a remainder rounded away (up
        // to half a count, 1.2 mA at 5 A) is a stationary current error that the low-speed
        // estimator turns into a speed ripple at the stator frequency.
        for (int k = 0; k < 3; ++k) {
          const int32_t whole = s.offset_sum[k] / p.calibration_samples;  // codes are >= 0
          s.offset[k] = whole;
          s.offset_fine[k] = num::times_int(p.current_per_count_fine, s.offset_sum[k] - whole * p.calibration_samples);
        }
        s.calibrated = true;
        s.id = cmd.run ? kStateMagnetising : cmd.identify ? kStateIdentifying : kStateIdle;
        s.counter = 0;
        detail::reset_control(p, s);
        if (s.id == kStateIdentifying) identify::identify_start(s.identify, cmd.identify_rotate);
      }
      break;
    case kStateMagnetising:
    case kStateRunning:
      if (!cmd.run) {
        s.id = kStateIdle;
        s.counter = 0;
        break;
      }
      if (p.mode == kModeVoltsPerHertz) {
        detail::volts_per_hertz_step(p, s, cmd);
        s.id = kStateRunning;
        enable = true;
        break;
      }
      if (detail::control_step(laws, p, s, encoder, cmd, s.id == kStateMagnetising, slot)) {
        enable = true;
        if (s.id == kStateMagnetising && s.counter >= p.magnetise_steps) {
          s.id = kStateRunning;
          s.counter = 0;
        }
      }
      break;
    case kStateIdentifying:
      // Dropping the command (or a run command) aborts the run; the end of its last step
      // leaves the result record and returns to idle.
      if (!cmd.identify || cmd.run) {
        s.identify.result.status = identify::kStatusAborted;
        s.identify.step = identify::kStepDone;
        s.id = kStateIdle;
        s.counter = 0;
        break;
      }
      enable = identify::identify_step(p, s);
      if (s.identify.step == identify::kStepDone) {
        s.id = kStateIdle;
        s.counter = 0;
        enable = false;
      }
      break;
    case kStateFault:
      if (cmd.clear_fault && !cmd.run) {
        s.id = kStateIdle;
        s.fault = kFaultNone;
        s.fault_channel = -1;
        s.overrun_ticks = 0u;
        s.counter = 0;
      }
      break;
  }
  if (s.id == kStateFault) enable = false;
  pwm.enable = enable;
  const float period = static_cast<float>(p.pwm_period_counts);
  for (int k = 0; k < 3; ++k) {
    // Limited to [0, period] before the conversion, which a value outside uint16_t's range (or a
    // NaN, which goes to 0 here) would make undefined; the modulator's duties are in [0, 1].
    const float raw = num::to_float(s.duty[k]) * period + 0.5f;
    const float counts = raw > 0.0f ? num::min_of(raw, period) : 0.0f;
    pwm.compare[k] = enable ? static_cast<uint16_t>(counts) : static_cast<uint16_t>(p.pwm_period_counts / 2);
  }
  if (!enable) {
    s.v_pending = num::Complex<T>();
    s.loss_pending = num::Complex<T>();
  }
}

// One PWM period of the product.
template <typename T>
inline void drive_step(const DriveParams<T>& p, DriveState<T>& s, const hal::AdcFrame& adc, uint32_t encoder,
                       const DriveCommand& cmd, hal::PwmCommand& pwm) {
  drive_step_with(typename ProductLaws<T>::type(), p, s, adc, encoder, cmd, pwm);
}

// A trip found outside drive_step, by the ISR glue (the deadline check of firmware/isr.h): latches
// the code (unless a fault is latched already) and turns this ISR's output off, as drive_step does
// for its own trips.
template <typename T>
inline void trip_output_off(const DriveParams<T>& p, DriveState<T>& s, FaultCode code, hal::PwmCommand& pwm) {
  protection::trip(s, code);
  pwm.enable = false;
  for (int k = 0; k < 3; ++k) pwm.compare[k] = static_cast<uint16_t>(p.pwm_period_counts / 2);
  s.v_pending = num::Complex<T>();
}

}  // namespace fw
}  // namespace afo

#endif
