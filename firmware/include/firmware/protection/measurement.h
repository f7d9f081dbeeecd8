#ifndef AFODRIVE_FIRMWARE_PROTECTION_MEASUREMENT_H
#define AFODRIVE_FIRMWARE_PROTECTION_MEASUREMENT_H
// Plausibility of the phase-current measurement, every ISR (docs/reliability.md, section 1):
//   2  hardware trip     the fault line, AdcFrame::fault_inputs bit 0 (the other bits are reserved)
//   6  ADC rail          a current code at 0 or at (or beyond) the converter's top code: the
//                        reading is no measurement; checked before overcurrent, which a rail code
//                        (full scale) would pass as well
//   1  overcurrent       |i_x| above protection.overcurrent
//  14  current sensor    |i_a + i_b + i_c| persistently too large (a leaky count): the phase
//                        currents of a three-wire machine sum to zero
//  13  ADC stuck         the same, with exactly one channel's code frozen during the whole count
// The rail, overcurrent and sum rules need the calibrated zero-current codes; the sum rule runs
// while the gates are on.
#include <stdint.h>

#include "firmware/protection/trip.h"
#include "hal/hal_types.h"
#include "numeric/scalar.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveParams;

namespace protection {

// code == 0 or code >= adc_max in one unsigned compare: code - 1 wraps to the largest value for 0.
// (The codes are 0 .. 65535 and adc_max >= 1.)
inline bool at_rail(int32_t code, uint16_t adc_max) {
  return static_cast<uint32_t>(code) - 1u >= static_cast<uint32_t>(adc_max) - 1u;
}

// Consecutive samples with the same raw code per channel (for the stuck-channel rule).
template <typename T>
inline void track_codes(DriveState<T>& s, const hal::AdcFrame& adc) {
  for (int k = 0; k < 3; ++k) {
    const int32_t code = static_cast<int32_t>(adc.current[k]);
    if (code == s.last_code[k]) {
      if (s.code_unchanged[k] < 1000000000) ++s.code_unchanged[k];
    } else {
      s.code_unchanged[k] = 0;
    }
    s.last_code[k] = code;
  }
}

// The current-sum rule: a channel offset, gain error or frozen code leaves a residual; a leaky
// count rides over the zero crossings of a periodic residual (gain error). If exactly one
// channel's code has not changed during the whole count, that channel is stuck.
// largest: max |i_k| of this sample.
template <typename T>
inline void current_sum_check(const DriveParams<T>& p, DriveState<T>& s, T largest) {
  const T sum = s.i_phase[0] + s.i_phase[1] + s.i_phase[2];
  const T limit = p.current_sum_max + p.current_sum_rel * largest;
  if (num::abs(sum) > limit) ++s.current_sum_count;
  else if (s.current_sum_count > 0) --s.current_sum_count;
  if (s.current_sum_count < p.current_sum_steps) return;
  int16_t frozen = -1;
  int16_t n_frozen = 0;
  for (int16_t k = 0; k < 3; ++k)
    if (s.code_unchanged[k] >= s.current_sum_count) {
      ++n_frozen;
      frozen = k;
    }
  if (n_frozen == 1) trip_channel(s, kFaultAdcStuck, frozen);
  else trip(s, kFaultCurrentSensor);
}

template <typename T>
inline void reset_current_sum(DriveState<T>& s) {
  s.current_sum_count = 0;
}

// The rules of this header in their order; s.i_phase holds this sample's phase currents.
template <typename T>
inline void measurement_check(const DriveParams<T>& p, DriveState<T>& s, const hal::AdcFrame& adc, bool gates_on) {
  if (adc.fault_inputs & 1u) trip(s, kFaultHardwareTrip);
  if (!s.calibrated) return;
  if (at_rail(static_cast<int32_t>(adc.current[0]), p.adc_max) || at_rail(static_cast<int32_t>(adc.current[1]), p.adc_max) ||
      at_rail(static_cast<int32_t>(adc.current[2]), p.adc_max))
    trip(s, kFaultAdcRail);
  // One code for every phase: the largest magnitude decides (shared with the sum rule).
  const T largest = num::max_of(num::abs(s.i_phase[0]), num::max_of(num::abs(s.i_phase[1]), num::abs(s.i_phase[2])));
  if (largest > p.overcurrent) trip(s, kFaultOvercurrent);
  if (gates_on && p.current_sum_steps > 0) current_sum_check(p, s, largest);
}

}  // namespace protection
}  // namespace fw
}  // namespace afo

#endif
