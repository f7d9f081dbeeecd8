#pragma once
// The readers of a scenario file's tables (docs/file-formats.md), one job each; load_scenario
// (scenario.cpp) calls them in order. Every error names file, line and key.
#include "config/toml_reader.h"
#include "hal_host/scenario.h"

namespace afo::host::scenario_detail {

// [speed_reference], [current_reference] id/iq: a step or linear profile of time.
Profile read_profile(const afo::cfg::TableView& t);
// [[load]]: one load-torque term.
afo::plant::LoadTerm read_load(const afo::cfg::TableView& t);
// The simulated power stage and machine: [inverter] (with [inverter.dc_link]), [sensors],
// [mechanics] and [[load]], [integrator], [motor_drift], [timing].
void read_plant(const afo::cfg::TableView& root, Scenario& s);
// One [[fault]] table; the plant configuration must be read already (sensor bits, DC link,
// duration); load_step and rs_drift go into it. rs_drift_given: an Rs drift is already set.
FaultEvent read_fault(const afo::cfg::TableView& t, Scenario& s, bool& rs_drift_given);
// What the firmware is told: the product configuration for the motor and power stage, the
// control mode, [mismatch], a configuration file ([scenario] drive_config), the [control],
// [estimator] and [protection] overrides, and the estimator's research options.
void read_firmware(const afo::cfg::TableView& root, const std::string& path, Scenario& s);

}  // namespace afo::host::scenario_detail
