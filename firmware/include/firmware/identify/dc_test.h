#ifndef AFODRIVE_FIRMWARE_IDENTIFY_DC_TEST_H
#define AFODRIVE_FIRMWARE_IDENTIFY_DC_TEST_H
// The DC test, one ISR period (docs/equations.md 13.1): a DC current at one level along one axis,
// held by the current loop in a frame frozen on that axis, with the dead-time compensation off so
// that the loop's commanded voltage carries the whole inverter error. The shaft feels no torque
// (a stationary current vector). The window means of the commanded voltage and the measured
// current, once settled, are the level's point of the voltage-current characteristic.
#include "control/current_controller.h"
#include "control/modulator.h"
#include "control/transforms.h"
#include "firmware/identify/inverter_fit.h"
#include "firmware/protection/open_phase.h"
#include "numeric/complex.h"
#include "numeric/convert.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveState;
template <typename T>
struct DriveParams;

namespace identify {

// The test axes: phase a (0 rad) and beta (pi/2 rad).
inline float dc_axis_angle(int16_t axis) { return axis == 0 ? 0.0f : 1.57079633f; }

// Stores the settled level and moves to the next; returns true after the last point.
inline bool dc_next_level(IdentifyState& id, float v_settled, float i_mean, const PerUnitBase& b) {
  id.result.point_voltage[id.point] = v_settled * b.voltage;
  id.result.point_current[id.point] = i_mean * b.current;
  id.windows = 0;
  return ++id.point >= kDcPoints;
}

// One period of the DC test. Returns false if the protection tripped (open phase); sets
// `finished` after the last level.
template <typename T>
inline bool dc_test_step(const DriveParams<T>& p, DriveState<T>& s, bool& finished) {
  IdentifyState& id = s.identify;
  const IdentifyParams& ip = p.identify;
  finished = false;
  const num::Complex<T> unit = num::unit_vector(T(dc_axis_angle(dc_point_axis(id.point))));
  s.i_dq = ctl::park(s.i_ab, unit);
  s.i_ref = num::Complex<T>(T(ip.rated_current * dc_level_fraction(dc_point_level(id.point))), T(0.0f));
  // Protection as in the running drive: the reference projected on each phase against its
  // measurement (a phase carrying a test current but reading none trips kFaultOpenPhase).
  if (protection::open_phase_check(p, s, unit, false)) return false;
  const T v_max = ctl::voltage_limit(p.modulator, s.vdc);
  bool saturated = false;
  s.v_dq = ctl::current_control(p.current, s.current, s.i_ref, s.i_dq, T(0.0f), T(0.0f), v_max, saturated);
  ctl::ModulatorParams<T> mp = p.modulator;
  mp.compensate = false;  // the loop's voltage then carries the whole inverter error
  const ctl::ModulatorOutput<T> mod = ctl::modulate(mp, ctl::inverse_park(s.v_dq, unit), ctl::inverse_park(s.i_ref, unit), s.vdc);
  for (int k = 0; k < 3; ++k) s.duty[k] = mod.duty[k];
  s.clipped = mod.clipped;
  s.v_pending = mod.v_applied;
  s.loss_pending = mod.loss;

  id.sum_v += num::to_float(s.v_dq.re);
  id.sum_i += num::to_float(s.i_dq.re);
  id.vdc_sum += num::to_float(s.vdc);
  ++id.vdc_count;
  if (++id.counter < ip.window_steps) return true;
  const float n = static_cast<float>(id.counter);
  const float v_window = id.sum_v / n;
  id.window_v[id.windows] = v_window;
  id.window_i = id.sum_i / n;
  id.sum_v = 0.0f;
  id.sum_i = 0.0f;
  id.counter = 0;
  ++id.windows;
  if (id.windows < kDcMinWindows) return true;
  const float v_settled = settled_value(id.window_v, id.windows);
  const bool settled = fabsf(v_settled - v_window) < kSettleTolerance * fabsf(v_settled);
  if (!settled && id.windows < kDcMaxWindows) return true;
  if (!settled) id.not_settled = true;
  finished = dc_next_level(id, v_settled, id.window_i, p.base);
  return true;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
