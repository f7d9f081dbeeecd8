#pragma once
// A host closed-loop scenario: which motor, how long, which inverter and sensors, the speed
// reference and load profiles, what the firmware believes about the motor (mismatches), and what
// to log. Read from a TOML file (docs/file-formats.md); every error names file, line and key.
#include <string>
#include <utility>
#include <vector>

#include "config/motor_params.h"
#include "firmware/drive_config.h"
#include "plant_sim/plant_config.h"

namespace afo::host {

// Piecewise profile of time: steps (value holds from each point) or linear interpolation.
struct Profile {
  enum class Interpolation { step, linear } interpolation = Interpolation::step;
  std::vector<std::pair<double, double>> points;  // (t [s], value)
  double at(double t) const;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;
  double duration = 1.0;                  // [s]
  afo::plant::PlantConfig plant;          // the real hardware
  afo::fw::DriveConfig drive;             // what the firmware is told
  Profile speed_reference;                // [rad/s mech]
  Profile id_reference, iq_reference;     // [A], current mode
  double rs_adaptation_start = -1.0;      // [s], < 0: never
  double run_start = 0.0;                 // [s] run command from here
  int log_decimation = 1;                 // ISR periods per trace row
  int dlog_prescaler = 1;
};

// Reads a scenario file (and the motor file it names); throws afo::cfg::ConfigError.
Scenario load_scenario(const std::string& path);

// The firmware configuration designed from the motor and board: current-loop and speed-loop
// gains from stated bandwidths, estimator gains from the design rule (docs/control.md,
// docs/estimator.md). Scenario files override single values.
afo::fw::DriveConfig default_drive_config(const afo::cfg::MotorParams& motor, const afo::plant::PlantConfig& plant);

}  // namespace afo::host
