#pragma once
// Induction-motor parameters in SI, T-equivalent circuit referred to the stator, as read from a
// motor file (docs/file-formats.md). Peak (amplitude-invariant) quantities, docs/equations.md section 0.
// The equivalent circuit is per phase of the equivalent star, whatever the winding's connection.
#include <optional>
#include <string>
#include <vector>

#include "config/magnetising_curve.h"

namespace afo::cfg {

enum class Connection { kUnknown, kStar, kDelta };

// [iron_loss]: an equivalent core-loss resistance in parallel with the magnetising branch of the
// T circuit (across the air-gap voltage), per phase of the equivalent star. Constant, so the
// loss it gives is 3 E^2 / r_fe: proportional to (frequency x flux)^2, the eddy-current law.
struct IronLoss {
  double r_fe = 0.0;  // [ohm]
};

// [friction]: load torque of the motor's own bearings and fan, opposing the rotation
// (the viscous term is MotorParams::viscous_friction).
struct Friction {
  double coulomb = 0.0;        // [N m], constant magnitude
  double windage = 0.0;        // [N m] at windage_speed, proportional to speed squared (fan law)
  double windage_speed = 0.0;  // [rad/s mech] the speed windage is given at (the rated speed)
};

// [thermal]: winding resistances against temperature and an optional first-order thermal model.
// Resistances follow R(T) = R_ref (1 + alpha (T - 20 C)) / (1 + alpha (T_ref - 20 C)), alpha the
// conductor's coefficient at 20 C.
struct Thermal {
  double stator_reference_temperature = 20.0;  // [deg C] where equivalent_circuit.rs holds
  double rotor_reference_temperature = 20.0;   // [deg C] where equivalent_circuit.rr holds
  double stator_temperature_coefficient = 0.00393;  // [1/K] at 20 C (copper)
  double rotor_temperature_coefficient = 0.00403;   // [1/K] at 20 C (aluminium)
  double ambient_temperature = 40.0;                 // [deg C]
  // First-order model (winding temperature rise over ambient), when the file gives one.
  std::optional<double> thermal_resistance;   // [K/W]
  std::optional<double> thermal_capacitance;  // [J/K]
};

// The inverter's voltage error as a drive identified it (afodrive-commission writes it,
// docs/commissioning.md): the per-leg error amplitude A = V_dc t_d / T + v_0 at the link vdc, and
// the measured characteristic u(i) (phase current, per-leg error). Belongs to the drive that
// measured it, not to the machine: only a firmware belief uses it (a scenario's
// firmware_motor), the plant never does.
struct InverterError {
  double amplitude = 0.0;        // [V] per leg, beyond the current ripple
  double vdc = 0.0;              // [V] the DC link it was measured at
  std::vector<double> current;   // [A] phase current of each point, increasing
  std::vector<double> voltage;   // [V] per-leg error at it
};

struct MotorParams {
  std::string name;
  std::string source_file;
  int pole_pairs = 2;
  // nameplate
  double rated_power = 0.0;           // [W]
  double rated_voltage_ll_rms = 0.0;  // [V]
  double rated_frequency = 0.0;       // [Hz]
  double rated_torque = 0.0;          // [N m]
  double rated_current_rms = 0.0;     // [A] (informative)
  std::optional<double> rated_speed;         // [rad/s mech] nameplate speed, when the file gives it
  std::optional<double> rated_power_factor;  // [-]
  std::optional<double> rated_efficiency;    // [-]
  Connection connection = Connection::kUnknown;  // informative
  // equivalent circuit
  double rs = 0.0;  // stator resistance [ohm]
  double rr = 0.0;  // rotor resistance, stator-referred [ohm]
  double ls = 0.0;  // stator self-inductance Lls + Lm [H]
  double lr = 0.0;  // rotor self-inductance Llr + Lm [H]
  double lm = 0.0;  // magnetising inductance [H]
  // mechanics
  double inertia = 0.0;           // rotor plus coupled load [kg m^2]
  double viscous_friction = 0.0;  // [N m s / rad mech]
  // operating limits used for design and protection
  double rated_flux = 0.0;   // rotor flux reference below base speed [Wb peak]
  double max_current = 0.0;  // drive current limit [A peak]
  double max_speed = 0.0;    // [rad/s mech]
  // optional tables; absent means the ideal machine (constant lm, no core loss, no friction
  // beyond viscous_friction, resistances independent of temperature)
  std::optional<MagnetisingCurve> saturation;
  std::optional<IronLoss> iron_loss;
  std::optional<Friction> friction;
  std::optional<Thermal> thermal;
  std::optional<InverterError> inverter_error;

  // Derived coefficients (docs/equations.md section 1).
  double sigma() const { return 1.0 - lm * lm / (ls * lr); }
  double l_sigma() const { return ls - lm * lm / lr; }  // stator transient inductance [H]
  double t_r() const { return lr / rr; }                // rotor time constant [s]
  double t_s() const { return ls / rs; }                // stator time constant [s]
  double n() const { return lm / (lr * l_sigma()); }    // [1/H]
  double rated_speed_electrical() const { return 2.0 * 3.14159265358979323846 * rated_frequency; }

  // Magnetising branch: the [saturation] curve if the file has one, else the linear lm.
  double psi_m(double i_m) const { return saturation ? saturation->psi_m(i_m) : lm * i_m; }
  double i_m(double psi_m) const { return saturation ? saturation->i_m(psi_m) : psi_m / lm; }
  double lm_static(double i_m) const { return saturation ? saturation->lm_static(i_m) : lm; }
  double lm_incremental(double i_m) const { return saturation ? saturation->lm_incremental(i_m) : lm; }

  // Winding resistances at a temperature [deg C]; rs and rr themselves without a [thermal] table.
  double rs_at(double temperature) const;
  double rr_at(double temperature) const;
  // Torque of the motor's own friction and windage [N m] at omega_m [rad/s mech], with the sign of
  // omega_m (0 at standstill; a plant smooths the Coulomb step itself).
  double friction_torque(double omega_m) const;
};

// Reads and validates a motor file; throws ConfigError naming file, line and key.
MotorParams load_motor_file(const std::string& path);

// The motor of the paper's Table I converted with the base of docs/equations.md section 10, for tests that
// must not depend on a file. Identical to motors/paper_250w.toml (a test checks it).
MotorParams paper_motor();

}  // namespace afo::cfg
