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

// AC test (docs/equations.md 13.2): a sinusoidal current of kAcAmplitudeOfBias times a DC bias
// along the beta axis, at the bias of the DC test's top beta level (which has settled there, so
// the rotor flux carries no transient of its own). The bias keeps every phase current's sign
// fixed (phase a carries none on the beta axis), so that the inverter's voltage error is a
// constant and stays out of the measured impedance. Two frequencies: a high one, 4 x the rated
// frequency, whose reactance is the transient inductance's; a low one near 4 / T_r, whose
// impedance gives the rotor resistance and the standstill magnetising inductance.
const float kAcAmplitudeOfBias = 0.4f;
const float kAcHighOfRatedFrequency = 4.0f;
const float kAcLowOmegaTr = 4.0f;        // the low frequency's omega T_r, T_r estimated (13.2)
const float kAcLowMinFrequency = 1.0f;   // [Hz]
enum {
  kAcAfterPoint = 6,   // the AC test runs when the DC test has finished this many points
  kAcAxis = 1,         // beta
  kAcHighSettlePeriods = 5, kAcHighMeasurePeriods = 10,
  kAcLowSettlePeriods = 2, kAcLowMeasurePeriods = 2
};

// No-load test (docs/equations.md 13.3; rotation allowed): a current vector rotating at
// kNoLoadOfRatedFrequency x the rated frequency, held by the current loop in its own frame, drives
// the unloaded rotor to nearly synchronous speed (the slip only what friction asks); its frequency
// is ramped up over kNoLoadRampTime at the top level's current and down again at the end. At each
// level, a stator flux of kNoLoadFluxFraction x the nameplate's (the no-load stator flux at the
// rated voltage and frequency, V_peak / omega_rated), the reactive power gives the stator flux
// along the current and so one point of the magnetising curve. Windows are whole electrical
// periods (the inverter's sixth harmonic averages out); a level is settled as in the DC test.
enum { kNoLoadLevels = 6, kNoLoadMinWindows = 6, kNoLoadMaxWindows = kDcMaxWindows };
// Increasing, each level predicted from the points before it, except the last: the rated level,
// measured after the others so that its current is interpolated between measured points and
// lands on the rated flux (a saturating curve bends too much between points 10 % apart for Lm to
// be interpolated there within a per cent).
inline float no_load_flux_fraction(int16_t level) {
  const float f[kNoLoadLevels] = {0.45f, 0.7f, 0.85f, 1.1f, 1.22f, 1.0f};
  return f[level];
}
const float kNoLoadOfRatedFrequency = 0.25f;
const float kNoLoadRampTime = 2.0f;    // [s] 0 -> the test frequency, and back at the end
const float kNoLoadDwellTime = 0.5f;   // [s] at the test frequency before the first level (the slip decays)
const float kNoLoadMinCurrent = 0.05f; // of the rated current: the levels' current is within [this, 1]
// Before each ramp the ramps' current is held until the rotor flux has settled (the ramps' air-gap
// power must carry no change of the magnetic energy, 13.4): kNoLoadSettleTr x T_r as the AC test
// estimates it (L_M / R_R), within [kNoLoadSettleMin, kNoLoadSettleMax].
const float kNoLoadSettleTr = 6.0f;
const float kNoLoadSettleMin = 0.3f, kNoLoadSettleMax = 3.0f;  // [s]
// The ramps measure the inertia (docs/equations.md 13.4) where the stator frequency is within
// these fractions of the test frequency: the same frequencies while accelerating and braking,
// each band starting a quarter of the ramp after its start (the slip's transient has decayed).
const float kRampBandFrom = 0.25f, kRampBandTo = 0.75f;

struct IdentifyParams {
  float rated_current;        // [pu] peak
  int32_t window_steps;       // ISR periods per window
  float step_time;            // [s] one ISR period
  float vdc_nominal;          // [V]
  float board_dead_time;      // [s] the board's dead time if known (0 = unknown)
  float ac_high_omega;        // [rad/s electrical] the AC test's high frequency
  float lm_guess;             // [H] the configuration's magnetising inductance (the low frequency's choice)
  float no_load_omega;        // [rad/s electrical] the no-load test's frequency (before rounding to whole periods)
  float stator_flux_rated;    // [Wb peak] V_peak / omega_rated: the no-load stator flux at the nameplate voltage
  int32_t ramp_steps;         // ISR periods of the no-load test's frequency ramp
  int32_t dwell_steps;        // ISR periods at the test frequency before the first level
  float pole_pairs;
};

inline IdentifyParams make_identify_params(const DriveConfig& c, const PerUnitBase& b) {
  IdentifyParams p;
  p.rated_current = kRatedOfMaxCurrent * c.motor.max_current / b.current;
  p.step_time = 1.0f / c.board.pwm_frequency;
  p.window_steps = static_cast<int32_t>(kDcWindowTime / p.step_time + 0.5f);
  if (p.window_steps < 1) p.window_steps = 1;
  p.vdc_nominal = c.board.vdc_nominal;
  p.board_dead_time = c.board.dead_time;
  p.ac_high_omega = 6.28318531f * kAcHighOfRatedFrequency * c.motor.rated_frequency;
  p.lm_guess = c.motor.lm;
  p.no_load_omega = 6.28318531f * kNoLoadOfRatedFrequency * c.motor.rated_frequency;
  p.stator_flux_rated = c.motor.rated_frequency > 0.0f
                            ? c.motor.rated_voltage_ll_rms * 0.816496581f / (6.28318531f * c.motor.rated_frequency)
                            : 0.0f;
  p.ramp_steps = static_cast<int32_t>(kNoLoadRampTime / p.step_time + 0.5f);
  p.dwell_steps = static_cast<int32_t>(kNoLoadDwellTime / p.step_time + 0.5f);
  p.pole_pairs = static_cast<float>(c.motor.pole_pairs);
  return p;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
