#ifndef AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFY_PARAMS_H
#define AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFY_PARAMS_H
// The identification run's schedule (docs/commissioning.md, docs/equations.md section 13),
// computed once at init from the configuration the drive has before it knows its motor: the
// nameplate's current and the board. Floats: the run's accumulators are float in every build
// (a sum of thousands of samples needs more range than a Q-format control signal has).
#include <stdint.h>

#include "firmware/drive_config.h"
#include "firmware/per_unit.h"

namespace afo {
namespace fw {
namespace identify {

// DC test (docs/equations.md 13.1): DC current levels, as fractions of the rated peak current,
// along two axes: the phase-a axis (all three phases carry current: i_a = I, i_b = i_c = -I/2)
// at the three upper levels, then the beta axis (phase a carries none: i_b = -i_c =
// (sqrt(3)/2) I) from the top down to 5 %. The upper levels of both axes (where the error is
// flat) separate Rs from the inverter's voltage error; the beta axis's six give the
// characteristic. The order keeps each step of the rotor flux small against the level it ends
// at: up along one axis, across at the top, down along the other.
enum { kDcAxes = 2, kDcLevels = 6, kDcPoints = 9, kDcFitLevels = 3 };
inline int16_t dc_point_axis(int16_t point) { return point < kDcFitLevels ? 0 : 1; }
inline float dc_level_fraction(int16_t level) {  // level 0..kDcLevels-1, increasing
  const float f[kDcLevels] = {0.05f, 0.1f, 0.15f, 0.25f, 0.35f, 0.5f};
  return f[level];
}
// The level of each point: 0.4, 0.7, 1.0 (phase a), then 1.0, 0.7, 0.4, 0.2, 0.1, 0.05 (beta).
inline int16_t dc_point_level(int16_t point) {
  return point < kDcFitLevels ? static_cast<int16_t>(kDcLevels - kDcFitLevels + point)
                              : static_cast<int16_t>(kDcPoints - 1 - point);
}
// A level is one of the fit's when it is among the upper kDcFitLevels.
inline bool dc_fit_level(int16_t level) { return level >= kDcLevels - kDcFitLevels; }
// The rated peak current of the configuration: half the current limit (the limit is about
// twice the rated current in every motor file of the zoo; the nameplate rule of
// identify/nameplate.h sets it so).
const float kRatedOfMaxCurrent = 0.5f;
// A level is measured in windows of this length. After a current step the stator voltage
// carries the rotor-flux transient, (Lm/Lr) d lam_r/dt ~ exp(-t / T_r), whose time constant the
// nameplate does not give: the level's value is the Aitken extrapolation of the means of three
// equal groups of its windows (exact for an exponential), and the level ends once that
// extrapolation and the last window agree within kSettleTolerance (docs/equations.md 13.1).
const float kDcWindowTime = 0.05f;      // [s]
const float kSettleTolerance = 1e-3f;
enum { kDcMinWindows = 6, kDcMaxWindows = 36 };

struct IdentifyParams {
  float rated_current;        // [pu] peak
  int32_t window_steps;       // ISR periods per window
  float step_time;            // [s] one ISR period
  float vdc_nominal;          // [V]
  float board_dead_time;      // [s] the board's dead time if known (0 = unknown)
};

inline IdentifyParams make_identify_params(const DriveConfig& c, const PerUnitBase& b) {
  IdentifyParams p;
  p.rated_current = kRatedOfMaxCurrent * c.motor.max_current / b.current;
  p.step_time = 1.0f / c.board.pwm_frequency;
  p.window_steps = static_cast<int32_t>(kDcWindowTime / p.step_time + 0.5f);
  if (p.window_steps < 1) p.window_steps = 1;
  p.vdc_nominal = c.board.vdc_nominal;
  p.board_dead_time = c.board.dead_time;
  return p;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
