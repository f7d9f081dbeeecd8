#ifndef AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFY_STEP_H
#define AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFY_STEP_H
// The identification run's sequencer: one ISR period of the drive's kStateIdentifying
// (firmware/drive.h). Steps in order (docs/commissioning.md): the DC test (Rs and the inverter's
// voltage error, docs/equations.md 13.1), interrupted once its top beta-axis level has settled by
// the AC test at that bias (transient inductance and rotor resistance, 13.2), then the DC test's
// remaining levels; then, with rotation allowed (DriveCommand::identify_rotate) and a usable
// standstill record, the no-load test (magnetising inductance and its curve, 13.3). The result
// record is written when the last step ends; the drive then returns to idle. Protection runs as
// in the other gated states.
#include "firmware/identify/ac_test.h"
#include "firmware/identify/dc_test.h"
#include "firmware/identify/identify_state.h"
#include "firmware/identify/impedance_fit.h"
#include "firmware/identify/no_load_test.h"

namespace afo {
namespace fw {
namespace identify {

inline void identify_start(IdentifyState& id, bool rotate) {
  id.reset();
  id.rotate = rotate;
  id.step = kStepDcTest;
}

// The end of the standstill steps: their fits and status (kStatusValid or the first problem).
template <typename T>
inline int16_t identify_standstill_fit(const DriveParams<T>& p, IdentifyState& id) {
  IdentifyResult& r = id.result;
  r.vdc = id.vdc_count > 0 ? id.vdc_sum / static_cast<float>(id.vdc_count) * p.base.voltage : 0.0f;
  r.standstill_duration = static_cast<float>(id.steps) * p.identify.step_time;
  const bool fitted = fit_resistance_and_inverter(r);
  const bool ac_fitted = fitted && fit_transient_and_rotor(r);
  return !fitted ? static_cast<int16_t>(kStatusBadFit)
         : !ac_fitted ? static_cast<int16_t>(kStatusBadAcFit)
                      : static_cast<int16_t>(kStatusValid);
}

// The end of the run: the record's status and duration.
template <typename T>
inline void identify_finish(const DriveParams<T>& p, IdentifyState& id, int16_t status) {
  IdentifyResult& r = id.result;
  r.duration = static_cast<float>(id.steps) * p.identify.step_time;
  if (status == kStatusValid && r.no_load_levels > 0) status = fit_magnetising_curve(r, p.identify.stator_flux_rated);
  r.status = status == kStatusValid && id.not_settled ? static_cast<int16_t>(kStatusNotSettled) : status;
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
  if (id.step == kStepNoLoad) {
    if (!no_load_step(p, s, finished)) return false;
  } else if (id.step == kStepAcTest) {
    bool ac_finished = false;
    if (!ac_test_step(p, s, ac_finished)) return false;
    if (ac_finished) id.step = kStepDcTest;
  } else {
    if (!dc_test_step(p, s, finished)) return false;
    if (!finished && !id.ac_done && id.point == kAcAfterPoint) {
      ac_start(id, p.identify);
      id.step = kStepAcTest;
    }
    if (finished) {
      const int16_t status = identify_standstill_fit(p, id);
      if (status == kStatusValid && id.rotate) {
        no_load_start(p, id);
        id.step = kStepNoLoad;
        finished = false;
      } else {
        identify_finish(p, id, status);
        return true;
      }
    }
  }
  // Progress: the DC test's points, the AC test as one more, the no-load test's levels and ramps.
  const int16_t total = static_cast<int16_t>(kDcPoints + 1 + (id.rotate ? kNoLoadLevels + 2 : 0));
  const int16_t done = static_cast<int16_t>(
      id.point + (id.ac_done ? 1 : 0) +
      (id.step == kStepNoLoad ? (id.nl_phase >= kNoLoadLevel ? 1 : 0) + id.result.no_load_levels : 0));
  id.percent = 100.0f * static_cast<float>(done) / static_cast<float>(total);
  if (finished) identify_finish(p, id, kStatusValid);
  return true;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
