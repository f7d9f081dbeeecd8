#pragma once
// The host closed loop: the unchanged firmware (afo::fw::Drive<T>) running in its ISR against
// the simulated power stage through HostHal. The plant owns time. T is the firmware's scalar:
// float (HilSimulation) or the Q24 fixed-point type (FixedHilSimulation), from the same source.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "firmware/isr.h"
#include "numeric/fixed.h"
#include "hal_host/host_drive.h"
#include "hal_host/host_hal.h"
#include "hal_host/scenario.h"
#include "hal_host/trace.h"
#include "plant_sim/plant.h"

namespace afo::host {

struct RunSummary {
  double simulated = 0.0;           // [s]
  int fault = 0;                    // first latched fault code, 0 = none
  double fault_time = -1.0;         // [s]
  double final_tracking_rms = 0.0;  // rms(omega_m - omega_ref) over the last 0.5 s [rad/s]
  double final_tracking_max = 0.0;
  double max_estimate_error = 0.0;  // max |omega_hat_obs - omega_m| while running [rad/s]
  double injection_time = -1.0;     // first [[fault]] applied [s], -1 = none
  double peak_phase_current = 0.0;  // [A]
  double peak_current_after_trip = 0.0;  // [A] from one period after the trip on
  bool pwm_on_after_trip = false;   // gates enabled in any period after the trip
  bool non_finite = false;          // a non-finite plant truth or DLOG channel
  double rms_phase_current = 0.0;   // over the last 0.5 s [A]
  double wall_seconds = 0.0;
  double max_isr_time = 0.0;        // [s] longest ISR by the HAL's clock (simulated unless [timing] clock = "wall")
  uint64_t periods = 0;
  uint64_t solver_steps = 0;
};

template <typename T>
class BasicHilSimulation {
 public:
  explicit BasicHilSimulation(const Scenario& scenario);
  ~BasicHilSimulation();

  // Runs the whole scenario. If `trace` is given, one row per log_decimation periods with
  // trace_columns(). `on_row` (optional) sees every logged row too.
  RunSummary run(TraceWriter* trace, const std::function<void(const std::vector<double>&)>& on_row = {});

  // Advances one control period (for tests that drive the loop themselves).
  void step();
  afo::fw::DriveCommand command_at(double t) const;
  std::vector<double> trace_row() const;

  const Scenario& scenario() const { return scenario_; }
  afo::plant::Plant& plant() { return *plant_; }
  HostDrive<T>& drive() { return *drive_; }
  HostHal& hal() { return *hal_; }

 private:
  Scenario scenario_;
  std::unique_ptr<afo::plant::Plant> plant_;
  std::unique_ptr<HostHal> hal_;
  std::unique_ptr<HostDrive<T>> drive_;
  afo::fw::DriveCommand last_command_;
  float prev_v_alpha_ = 0.0f, prev_v_beta_ = 0.0f;
  std::array<double, 3> logged_duty_{};
  size_t next_fault_ = 0;
  double first_injection_ = -1.0;

 public:
  // Time [s] at which the first [[fault]] was applied, -1 if none yet.
  double injection_time() const { return first_injection_; }
};

using FixedScalar = afo::num::Fixed<24>;  // IQmath's GLOBAL_Q = 24 (numeric/fixed.h)
using HilSimulation = BasicHilSimulation<float>;
using FixedHilSimulation = BasicHilSimulation<FixedScalar>;
extern template class BasicHilSimulation<float>;
extern template class BasicHilSimulation<FixedScalar>;

// Runs a scenario and returns its trace in memory (trace_columns(), every log_decimation periods),
// with the float or the fixed-point firmware.
Trace run_scenario_trace(const Scenario& scenario, RunSummary* summary = nullptr, bool fixed_point = false);

}  // namespace afo::host
