#ifndef AFODRIVE_FIRMWARE_IDENTIFY_CURRENT_HOLD_H
#define AFODRIVE_FIRMWARE_IDENTIFY_CURRENT_HOLD_H
// One ISR period of a standstill test: a current reference along a fixed axis, held by the
// current loop in a frame frozen on that axis, with the dead-time compensation off (the loop's
// commanded voltage then carries the whole inverter error, which the DC test measures and the
// AC test's bias keeps constant). A current vector on a fixed axis makes no torque. Shared by
// the DC test (docs/equations.md 13.1) and the AC test (13.2); the no-load test (13.3) holds its
// current in a rotating frame, with the compensation of the identified inverter error on.
#include "control/current_controller.h"
#include "control/modulator.h"
#include "control/transforms.h"
#include "firmware/protection/open_phase.h"
#include "numeric/complex.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveState;
template <typename T>
struct DriveParams;

namespace identify {

// The test axes: phase a (0 rad) and beta (pi/2 rad).
inline float dc_axis_angle(int16_t axis) { return axis == 0 ? 0.0f : 1.57079633f; }

// Holds i_ref = i_axis (pu, along the frame's real axis) in the frame e^{j theta} = `unit`, which
// turns at omega_e (pu, 0 for a fixed axis; the current loop's speed-voltage feed-forward),
// for one period; s.i_dq and s.v_dq are the measured current and the commanded voltage along (re)
// and across (im) that axis. Returns false if the protection tripped (a phase carrying test
// current but reading none: kFaultOpenPhase).
// `mp` is the modulator with the dead-time compensation the test wants (off at standstill).
template <typename T>
inline bool hold_current_in(const DriveParams<T>& p, DriveState<T>& s, const num::Complex<T>& unit, T omega_e,
                            T i_axis, const ctl::ModulatorParams<T>& mp) {
  s.i_dq = ctl::park(s.i_ab, unit);
  s.i_ref = num::Complex<T>(i_axis, T(0.0f));
  if (protection::open_phase_check(p, s, unit, false)) return false;
  const T v_max = ctl::voltage_limit(p.modulator, s.vdc);
  bool saturated = false;
  s.v_dq = ctl::current_control(p.current, s.current, s.i_ref, s.i_dq, omega_e, T(0.0f), v_max, saturated);
  const ctl::ModulatorOutput<T> mod = ctl::modulate(mp, ctl::inverse_park(s.v_dq, unit), ctl::inverse_park(s.i_ref, unit), s.vdc);
  for (int k = 0; k < 3; ++k) s.duty[k] = mod.duty[k];
  s.clipped = mod.clipped;
  s.v_pending = mod.v_applied;
  s.loss_pending = mod.loss;
  return true;
}

// The standstill tests' hold: a fixed axis (`axis`: 0 phase a, 1 beta).
template <typename T>
inline bool hold_current(const DriveParams<T>& p, DriveState<T>& s, int16_t axis, T i_axis) {
  ctl::ModulatorParams<T> mp = p.modulator;
  mp.compensate = false;
  return hold_current_in(p, s, num::unit_vector(T(dc_axis_angle(axis))), T(0.0f), i_axis, mp);
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
