#pragma once
// A scenario written for one motor, moved to another by the zoo's scaling rules (docs/results.md,
// "Motor zoo"): speeds by the rated-speed ratio, torques by the rated-torque ratio, currents by
// the current-limit ratio, voltages by the DC-link ratio, DC-link capacitance and resistances by
// power and voltage (C ~ P / V^2, R ~ V^2 / P), and every time after the start shifted by the
// difference of the two motors' magnetising times. Used to run the fault scenarios
// (scenarios/fault_*.toml) on the zoo's motors.
#include <string>

#include "zoo.h"

namespace afo::zoo {

struct Transplant {
  std::string path;         // the written scenario
  double time_shift = 0.0;  // [s] added to every time after the start
  double speed_ratio = 1.0, torque_ratio = 1.0;
};

// Reads `scenario_path` (its motor is the source), writes OUT_DIR/<name>_on_<motor>.toml for
// `target`. Throws afo::cfg::ConfigError on a bad input file.
Transplant transplant_scenario(const std::string& scenario_path, const MotorRatings& target, const std::string& out_dir);

}  // namespace afo::zoo
