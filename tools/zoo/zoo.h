#pragma once
// afodrive-zoo: the standard scenario set on every motor of a folder, scaled to each motor's
// ratings, in two variants (docs/results.md, "Motor zoo"; the scaling rules are in zoo.cpp and
// docs/results.md). Each case is a scenario file written to the output folder (rerun it with
// afodrive-hil), run closed loop in this process, and reduced to the statistics of
// hal_host/trace_stats.h: 10 ms trailing means of full-rate samples, from 1 s after each change.
#include <string>
#include <vector>

#include "config/motor_params.h"

namespace afo::zoo {

// The standard set (names are interfaces: they name the generated files and the table rows).
enum class Kind { fig12_reversal, fig14_load_step, rated_reversal, regen_low_speed, field_weakening, loaded_start };
const std::vector<Kind>& all_kinds();
const char* kind_name(Kind k);

enum class Variant { ideal, realistic };
const char* variant_name(Variant v);

// The motor quantities the scaling rules use, from the motor file.
struct MotorRatings {
  std::string name;        // file stem, e.g. "modelica_18p5kw"
  std::string path;        // absolute path of the motor file
  afo::cfg::MotorParams motor;
  double speed = 0.0;      // rated speed [rad/s mech]: nameplate speed, else power / torque
  double torque = 0.0;     // rated torque [N m]
  double vdc = 0.0;        // DC link of a diode rectifier on the rated line voltage, sqrt(2) V_ll [V]
  double current_full_scale = 0.0;  // [A]: 2 x the drive's current limit (the paper board: 5 A for 2.5 A)
  double vdc_full_scale = 0.0;      // [V]: 1.5 x vdc, rounded up to 50 V
};
MotorRatings motor_ratings(const std::string& motor_path);

struct Case {
  const MotorRatings* motor = nullptr;
  Kind kind = Kind::fig12_reversal;
  Variant variant = Variant::ideal;
  int seed = 11;              // ADC noise seed (realistic variant)
  std::string name;           // scenario name = file stem
  std::string scenario_path;  // the generated file
  // Filled by the generator: the scenario's changes (ends of reference ramps, load steps) and end.
  std::vector<double> changes;
  double duration = 0.0;
  double zero_crossing_t0 = -1.0, zero_crossing_t1 = -1.0;  // rated reversal: |omega_ref| <= 10 % rated
  double fw_flux_design = 0.0;  // field weakening: the rotor flux [Wb] the design gives at 1.5 x base speed
  double fw_voltage = 0.0;      // field weakening: the usable voltage [V peak phase] at the nominal link
};

// Writes the scenario file of (motor, kind, variant, seed) under dir and returns the case.
// `overrides`: "table.key=value" lines set in the generated file (a study, e.g.
// "control.speed_bandwidth_low_speed=121"; the value is TOML text).
Case make_case(const MotorRatings& m, Kind kind, Variant variant, int seed, const std::string& dir, double magnetise_time,
               const std::vector<std::string>& overrides = {});

struct Limits {
  double steady = 0.0;         // [rad/s] steady estimate and tracking error
  double zero_crossing = 0.0;  // [rad/s] estimate error through the rated reversal's zero crossing
  double zero_hold = 0.0;      // [rad/s] |omega_m| in the zero-speed hold
  double flux_rel = 0.05;      // field weakening: |flux / design - 1|
  double voltage_rel = 0.95;   // field weakening: mean |v| at least this fraction of the usable voltage
};
Limits limits_for(const Case& c);

struct Row {
  std::string motor, scenario, variant;
  int seed = 0;
  bool fixed_point = false;
  double rated_speed = 0.0;    // [rad/s mech]
  double err_hat = 0.0;        // worst window mean |omega_hat - omega_m| [rad/s mech]
  double track = 0.0;          // worst window |mean omega_m - omega_ref| [rad/s mech]
  double zero_crossing = -1.0; // max 10 ms mean |omega_hat - omega_m| through the zero crossing, -1 = n/a
  double zero_hold = -1.0;     // max 10 ms mean |omega_m| in the hold windows, -1 = n/a
  double fw_flux_rel = -1.0;   // field weakening: mean psi_r_true / design, -1 = n/a
  double fw_voltage_rel = -1.0;// field weakening: mean |v| / usable voltage, -1 = n/a
  int fault = 0;               // trip code, 0 = none, -1 = the run failed
  double fault_time = -1.0;
  double wall = 0.0;           // [s]
  Limits limits;
  std::string error;           // the run failed: why
  std::string misses;          // the limits missed, "" = pass
  bool pass() const { return misses.empty(); }
};

Row run_case(const Case& c, bool fixed_point);

std::string csv_header();
std::string csv_row(const Row& r);
std::string markdown_header();
std::string markdown_row(const Row& r);

}  // namespace afo::zoo
