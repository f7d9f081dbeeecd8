#pragma once
// afodrive-commission: the drive identifies its motor and its inverter (docs/commissioning.md).
// The plant is built from the motor file (the truth); the firmware is given only the nameplate
// (firmware/identify/nameplate.h) and the board, runs its identification state in the closed loop,
// and its result record is compared with the truth. SI units.
#include <string>
#include <vector>

#include "zoo.h"

namespace afo::commission {

// A change of the plant against its motor file: the tests' teeth (a truth moved by 10 % must move
// the identified value by about as much).
struct PlantChange {
  double rs_factor = 1.0;         // stator resistance x this
  double dead_time_factor = 1.0;  // inverter dead time x this (realistic variant)
  double open_phase_time = -1.0;  // [s] phase open_phase_channel opens at this time, < 0 = never
  int open_phase_channel = 0;
  double nameplate_current_factor = 1.0;  // the nameplate current the firmware is given, x this
  double leakage_factor = 1.0;    // both leakage inductances Lls, Llr x this (Lm kept)
  double rr_factor = 1.0;         // rotor resistance x this
  double inertia_factor = 1.0;    // the rotor's inertia x this
  double lm_factor = 1.0;         // magnetising inductance (and a [saturation] curve's flux) x this, leakages kept
};

struct Options {
  std::string motor_path;
  afo::zoo::Variant variant = afo::zoo::Variant::realistic;
  bool no_rotation = false;
  std::string out_dir;
  PlantChange plant;
  double max_time = 60.0;  // [s] simulated: the run is stopped (and fails) beyond this
  int seed = 11;           // ADC noise seed (realistic variant)
};

// One compared value.
struct Compared {
  std::string name, unit;
  double identified = 0.0, truth = 0.0;
  double error = 0.0;      // relative, or absolute [unit] when `absolute`
  bool absolute = false;
  double limit = 0.0;      // the documented accuracy (docs/commissioning.md)
  bool pass = false;
  bool informative = false;  // shown, not identified (no limit, not in Result::pass)
};

struct Result {
  std::string motor;          // file stem
  int status = 0;             // identify::IdentifyStatus of the record
  int fault = 0;              // FaultCode if the run tripped
  double fault_time = -1.0;   // [s]
  double duration = 0.0;      // [s] simulated, the firmware's own count
  double end_time = 0.0;      // [s] plant time when the run ended (idle or fault)
  double standstill_duration = 0.0;  // [s] of the standstill steps
  std::vector<Compared> rows;
  // The DC test's level means: axis (0 phase a, 1 beta), current [A], commanded voltage [V].
  struct Level { int axis; double current, voltage; };
  std::vector<Level> levels;
  // The AC test's impedances: angular frequency [rad/s electrical], Z [ohm].
  struct Impedance { double omega, re, im; };
  std::vector<Impedance> impedances;
  // The no-load test's points (docs/equations.md 13.3): magnetising current [A], stator flux
  // along the current and magnetising flux [Wb], the plant's flux at that current [Wb].
  struct CurvePoint { double current, stator_flux, flux, true_flux; };
  std::vector<CurvePoint> curve;
  double no_load_frequency = 0.0;  // [Hz] electrical
  double rated_flux = 0.0;         // [Wb] identified psi_m at the nameplate's no-load stator flux
  double curve_top = 0.0;          // highest point's psi_m / rated_flux
  double ramp_torque_up = 0.0, ramp_torque_down = 0.0;  // [N m] the ramps' mean air-gap torques
  std::vector<std::string> not_identified;  // parameters the run does not identify yet
  std::string identified_file, trace_file, plot_file;
  bool pass = false;          // every compared value within its limit, status valid, no fault
};

// Runs the identification; writes DIR/NAME_identified.toml and the trace DIR/NAME_commission.csv.
Result run(const Options& o);

// The documented accuracy (docs/commissioning.md): realistic variant, the ideal is a quarter.
struct Accuracy {
  double rs_rel = 0.02;
  double inverter_rel = 0.10;
  double inverter_abs = 0.2;  // [V] the larger of the two counts
  double l_sigma_rel = 0.05;  // transient inductance
  double rr_rel = 0.05;       // rotor resistance (referred R_R, and the T circuit's Rr)
  double lm_rel = 0.05;       // Lm at the rated flux
  double curve_rel = 0.05;    // the magnetising curve's flux at each point within [curve_from, curve_to] x rated
  double curve_from = 0.5, curve_to = 1.2;
  double inertia_rel = 0.05;
};
Accuracy accuracy_for(afo::zoo::Variant v);

}  // namespace afo::commission
