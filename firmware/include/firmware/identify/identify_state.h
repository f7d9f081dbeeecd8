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
  kStepDone = 2
};

enum IdentifyStatus {
  kStatusNone = 0,       // never run, or running
  kStatusValid = 1,      // the record holds a result
  kStatusAborted = 2,    // the identify command was dropped before the end
  kStatusNotSettled = 3, // a level did not settle within kDcMaxWindows (result still written)
  kStatusBadFit = 4      // the fit gave a non-positive or non-finite Rs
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
  IdentifyResult result;
  IdentifyState()
      : step(kStepNone), point(0), windows(0), counter(0), steps(0), sum_v(0.0f), sum_i(0.0f), window_i(0.0f),
        vdc_sum(0.0f), vdc_count(0), percent(0.0f), not_settled(false) {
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
  }
};

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
