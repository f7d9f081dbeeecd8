#pragma once
// A host closed-loop scenario: which motor, how long, which inverter and sensors, the speed
// reference and load profiles, what the firmware believes about the motor (mismatches), and what
// to log. Read from a TOML file (docs/file-formats.md); every error names file, line and key.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/config_error.h"
#include "config/motor_params.h"
#include "estimator_research/research_laws.h"
#include "firmware/drive_config.h"
#include "plant_sim/plant_config.h"

namespace afo::host {

// Piecewise profile of time: steps (value holds from each point) or linear interpolation.
struct Profile {
  enum class Interpolation { step, linear } interpolation = Interpolation::step;
  std::vector<std::pair<double, double>> points;  // (t [s], value)
  double at(double t) const;
};

// A fault injected at a given time ([[fault]] tables, docs/file-formats.md, docs/reliability.md).
// load_step and rs_drift are carried by the plant configuration (a load step term, the Rs drift
// ramp); the others are applied by the runner at the first control period at or after `time`.
struct FaultEvent {
  enum class Kind {
    open_phase, current_offset_step, current_gain_step, adc_stuck, dc_sag, dc_surge, load_step, rs_drift, isr_overrun,
    dc_loss, current_saturation
  };
  Kind kind = Kind::open_phase;
  double time = 0.0;   // [s]
  int channel = 0;     // phase 0..2 (a, b, c): open_phase, current_*_step, adc_stuck, current_saturation
  double value = 0.0;  // counts (offset), relative (gain), V (dc source), N m (load), relative (rs),
                       // s (isr_overrun: the ISR's duration on the HAL's simulated clock),
                       // A (current_saturation: the sensor's limit)
  int code = -1;       // adc_stuck: the stuck code; -1 = frozen at its value at `time`
};

const char* fault_kind_name(FaultEvent::Kind kind);

struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;
  double duration = 1.0;                  // [s]
  afo::plant::PlantConfig plant;          // the real hardware
  afo::fw::DriveConfig drive;             // what the firmware is told
  afo::est::research::ResearchOptions research;  // the estimator's design choices: the product's unless a study selects others
  Profile speed_reference;                // [rad/s mech]
  Profile id_reference, iq_reference;     // [A], current mode
  double rs_adaptation_start = -1.0;      // [s], < 0: never
  double run_start = 0.0;                 // [s] run command from here
  int log_decimation = 1;                 // ISR periods per trace row
  int dlog_prescaler = 1;
  double isr_time = 25e-6;                // [s] every ISR's duration on the HAL's simulated clock ([timing])
  bool wall_clock = false;                // [timing] clock = "wall": the HAL's clock is the host's
  std::vector<FaultEvent> faults;         // sorted by time
  // Why the fixed-point build cannot run this configuration (file:line: key, as load_scenario
  // would have thrown it), if it cannot: a float run ignores it (hal_host/fixed_point_check.h).
  std::optional<afo::cfg::ConfigError> fixed_point_error;
};

// Reads a scenario file (and the motor file it names); throws afo::cfg::ConfigError.
Scenario load_scenario(const std::string& path);


}  // namespace afo::host
