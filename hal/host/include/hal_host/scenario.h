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

// The firmware configuration for the motor and board: current-loop and speed-loop gains designed
// from stated bandwidths (docs/equations.md); the speed-adaptation gains are the product's
// chosen values, checked over the operating range with afodrive-design (docs/results.md: the
// tool's slowest-eigenvalue rule gives gains too low for low speed). Scenario files override.
afo::fw::DriveConfig default_drive_config(const afo::cfg::MotorParams& motor, const afo::plant::PlantConfig& plant);

}  // namespace afo::host
