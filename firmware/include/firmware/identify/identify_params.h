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

// DC test (docs/equations.md 13.1): current levels as fractions of the rated peak current, the
// same levels along two axes: the phase-a axis (all three phases carry current: i_a = I,
// i_b = i_c = -I/2) and the beta axis (phase a carries none: i_b = -i_c = (sqrt(3)/2) I).
enum { kDcLevels = 6, kDcAxes = 2, kDcPoints = kDcLevels * kDcAxes };
// 5 % to 100 % of the rated current; the upper three separate Rs from the inverter's voltage
// error (the error is flat there), all six give the characteristic.
inline float dc_level_fraction(int16_t level) {
  const float f[kDcLevels] = {0.05f, 0.1f, 0.2f, 0.4f, 0.7f, 1.0f};
  return f[level];
}
enum { kDcFitFirstLevel = 3 };
// The rated peak current of the configuration: half the current limit (the limit is about
// twice the rated current in every motor file of the zoo; the nameplate rule of
// identify/nameplate.h sets it so).
const float kRatedOfMaxCurrent = 0.5f;
// A level is measured as the mean over windows of this length; it has settled when two
// consecutive window means differ by less than kSettleTolerance of the mean (the stator voltage
// then carries only the tail of the rotor-flux transient, exp(-t / T_r), which the Aitken
// extrapolation of the last three windows removes; docs/equations.md 13.1).
const float kDcWindowTime = 0.05f;      // [s]
const float kSettleTolerance = 5e-4f;
enum { kDcMinWindows = 4, kDcMaxWindows = 30 };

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
