#ifndef AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFY_STEP_H
#define AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFY_STEP_H
// The identification run's sequencer: one ISR period of the drive's kStateIdentifying
// (firmware/drive.h). Steps in order (docs/commissioning.md): the DC test (Rs and the inverter's
// voltage error, docs/equations.md 13.1). The result record is written when the last step ends;
// the drive then returns to idle. Protection runs as in the other gated states.
#include "firmware/identify/dc_test.h"
#include "firmware/identify/identify_state.h"

namespace afo {
namespace fw {
namespace identify {

inline void identify_start(IdentifyState& id) {
  id = IdentifyState();
  id.step = kStepDcTest;
}

// The end of the run: the fit and the record.
template <typename T>
inline void identify_finish(const DriveParams<T>& p, IdentifyState& id) {
  IdentifyResult& r = id.result;
  r.vdc = id.vdc_count > 0 ? id.vdc_sum / static_cast<float>(id.vdc_count) * p.base.voltage : 0.0f;
  r.duration = static_cast<float>(id.steps) * p.identify.step_time;
  const bool fitted = fit_resistance_and_inverter(r);
  r.status = !fitted ? static_cast<int16_t>(kStatusBadFit)
             : id.not_settled ? static_cast<int16_t>(kStatusNotSettled)
                              : static_cast<int16_t>(kStatusValid);
  id.step = kStepDone;
  id.percent = 100.0f;
}

// One period; returns true with the gates on, false if the protection tripped. s.identify.step
// is kStepDone when the run has ended.
template <typename T>
inline bool identify_step(const DriveParams<T>& p, DriveState<T>& s) {
  IdentifyState& id = s.identify;
  ++id.steps;
  bool finished = false;
  if (!dc_test_step(p, s, finished)) return false;
  id.percent = 100.0f * static_cast<float>(id.point) / static_cast<float>(kDcPoints);
  if (finished) identify_finish(p, id);
  return true;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
