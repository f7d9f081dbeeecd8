#pragma once
// The firmware configuration on the host: the motor and board views of the motor file and the
// simulated power stage, and the TOML form of DriveConfig, all over the one field list
// (firmware/config_fields.h). The design values themselves come from firmware/default_config.h.
#include <ostream>
#include <string>

#include "config/motor_params.h"
#include "config/toml_reader.h"
#include "firmware/drive_config.h"
#include "plant_sim/plant_config.h"

namespace afo::host {

// What the firmware is told about the motor (SI, float), with the [saturation] curve, if the file
// has one, as the firmware's table (saturation_table).
afo::fw::MotorConfig motor_config(const afo::cfg::MotorParams& m);
// The curve sampled at the firmware's knots (fractions of the rated flux [Wb peak]) into c's
// saturation table (docs/equations.md 8.11).
void saturation_table(const afo::cfg::MagnetisingCurve& curve, double rated_flux, afo::fw::MotorConfig& c);
// What the firmware is told about the power stage the plant simulates: PWM, ADC full scales, DC
// link, dead time, encoder, and the host HAL's 100 MHz tick counter and 5000-count period.
afo::fw::BoardConfig board_config(const afo::plant::PlantConfig& plant);
// The product configuration (firmware/default_config.h) for that motor and power stage.
afo::fw::DriveConfig product_drive_config(const afo::cfg::MotorParams& m, const afo::plant::PlantConfig& plant);

// True for the tables whose fields a scenario or a configuration file may set.
bool is_design_table(const char* table);

// Sets every field of the design tables (control, estimator, protection) that `root` names,
// checking the field's range; an error names the file, line and key.
void read_design_overrides(const afo::cfg::TableView& root, afo::fw::DriveConfig& c);

// The whole configuration as TOML, one table per group of the field list, every field with its
// unit; mode as its scenario name. What afodrive-design --emit-config writes.
void write_drive_config(std::ostream& out, const afo::fw::DriveConfig& c);

// A configuration file (write_drive_config's format) applied to `c`: its design tables replace
// c's; its [motor] and [board] tables, if present, must equal c's (the file was designed for
// this motor and power stage), else ConfigError naming the first field that differs.
void apply_drive_config_file(const std::string& path, afo::fw::DriveConfig& c);

// A C++03 header (target code) defining `afo::c2000::motor_config()`, the MotorConfig of `m`, for
// a target build that has no file system (hal/c2000). `source` names the motor file in its comment.
void write_motor_header(std::ostream& out, const afo::fw::MotorConfig& m, const std::string& source,
                        const std::string& motor_name);

// The control mode's scenario name ("vf", "current", "sensored", "sensorless") and back.
const char* mode_name(int mode);
int mode_of(const afo::cfg::TableView& t, const char* key);  // ConfigError on an unknown name

}  // namespace afo::host
