#ifndef AFODRIVE_FIRMWARE_IDENTIFY_DC_TEST_H
#define AFODRIVE_FIRMWARE_IDENTIFY_DC_TEST_H
// The DC test, one ISR period (docs/equations.md 13.1): a DC current at one level along one axis,
// held by the current loop in a frame frozen on that axis, with the dead-time compensation off so
// that the loop's commanded voltage carries the whole inverter error. The shaft feels no torque
// (a stationary current vector). The window means of the commanded voltage and the measured
// current, once settled, are the level's point of the voltage-current characteristic.
#include "firmware/identify/current_hold.h"
#include "firmware/identify/inverter_fit.h"
#include "numeric/convert.h"

namespace afo {
namespace fw {

namespace identify {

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
  const T i_axis = T(ip.rated_current * dc_level_fraction(dc_point_level(id.point)));
  if (!hold_current(p, s, dc_point_axis(id.point), i_axis)) return false;

  id.sum_v += num::to_float(s.v_dq.re);
  id.sum_i += num::to_float(s.i_dq.re);
  id.vdc_sum += num::to_float(s.vdc);
  ++id.vdc_count;
  if (++id.counter < ip.window_steps) return true;
  const float n = static_cast<float>(id.counter);
  const float v_window = id.sum_v / n;
  id.window_i = id.sum_i / n;
  id.sum_v = 0.0f;
  id.sum_i = 0.0f;
  id.counter = 0;
  float v_settled = 0.0f;
  if (!level_window_done(id, v_window, kDcMinWindows, kDcMaxWindows, v_settled)) return true;
  finished = dc_next_level(id, v_settled, id.window_i, p.base);
  return true;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
