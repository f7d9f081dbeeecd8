#pragma once
// Configuration of the simulated drive hardware: machine, inverter, DC link, sensors, load.
// SI units; speeds mechanical unless the name says electrical. Host-only (C++17, double).
#include <cstdint>
#include <string>
#include <vector>

#include "config/motor_params.h"

namespace afo::plant {

enum class InverterModel { averaged, switching };
// exact: piecewise-exact solution of the linear electrical equations between input
// discontinuities, CVODE where the circuit is not linear (plant_sim/README.md, "Integrator");
// cvode: SUNDIALS CVODE throughout; rk4: fixed-step RK4 (the cross-check).
enum class Integrator { exact, cvode, rk4 };

struct DcLinkConfig {
  bool stiff = true;                 // ideal source at vdc_nominal
  double vdc_nominal = 537.0;        // [V] (380 V rms line, rectified peak)
  double capacitance = 470e-6;       // [F] finite link (stiff = false)
  double source_resistance = 2.0;    // [ohm] between rectifier/source and capacitor
  bool rectifier = true;             // diode: the source cannot absorb regenerated energy
  double brake_resistance = 0.0;     // [ohm] chopper resistor, 0 = none
  double brake_on_voltage = 700.0;   // [V] chopper threshold
  double brake_hysteresis = 10.0;    // [V] chopper turns off again below brake_on_voltage - this
};

struct InverterConfig {
  InverterModel model = InverterModel::averaged;
  double pwm_frequency = 10e3;   // [Hz]; the control period equals the PWM period
  double dead_time = 0.0;        // [s] (switching model)
  double device_drop = 0.0;      // [V] constant on-state drop of switch or diode (switching model)
  double device_resistance = 0.0;// [ohm] on-state slope resistance (switching model)
  DcLinkConfig dc;
};

struct AdcChannelError {
  double offset_counts = 0.0;  // added to the ideal code [counts]
  double gain_error = 0.0;     // relative, 0.01 = +1 %
};

struct SensorConfig {
  int adc_bits = 12;
  double current_full_scale = 5.0;   // [A] current at which the bipolar current ADC saturates (+-)
  double vdc_full_scale = 800.0;     // [V] DC-link voltage at full-scale code
  AdcChannelError current[3];        // phases a, b, c
  AdcChannelError vdc;
  double current_noise_counts = 0.0; // Gaussian noise sigma [counts]
  double vdc_noise_counts = 0.0;
  uint64_t noise_seed = 1;
  int encoder_lines = 1024;          // quadrature: 4 * lines counts per mechanical revolution
  // No noise, offset or gain error. The codes are still quantised (AdcSample holds integer
  // counts), so "ideal" means an ideal quantiser, not an infinite-resolution one.
  bool ideal = false;
};

// Load torque profile, the sum of its terms. Positive torque opposes positive rotation
// (a load), negative torque drives it (overhauling).
struct LoadTerm {
  enum class Kind { constant, passive, step, ramp, viscous } kind = Kind::constant;
  double torque = 0.0;      // [N m] constant / passive magnitude / step size / ramp end value
  double t_start = 0.0;     // [s] step time or ramp start
  double t_end = 0.0;       // [s] ramp end
  double coefficient = 0.0; // [N m s/rad] viscous (speed-proportional) load
  double speed_band = 0.05; // [rad/s] passive torque: tanh smoothing band around zero speed
};

struct MechanicsConfig {
  bool imposed_speed = false;     // speed held at initial_speed instead of the torque balance
  double initial_speed = 0.0;     // [rad/s mech]
  // The motor's own Coulomb friction (motor file [friction]) is smoothed like a passive load,
  // coulomb tanh(omega_m / friction_speed_band).
  double friction_speed_band = 0.05;  // [rad/s mech]
  double brake_release = 0.0;     // [s] holding brake: rotor held at initial_speed until then
                                  // (an active load cannot spin a motor that is still magnetising)
  std::vector<LoadTerm> load;
};

// Ideal three-phase sinusoidal supply for validation (direct-on-line start): it drives the machine
// instead of the inverter in Plant::advance_sine. Before `start` the terminals are shorted (zero
// voltage); from it v = V_p e^{j 2 pi f (t - start)}.
struct SineSupplyConfig {
  bool direct_on_line = false;    // a scenario's [supply]: the host runner drives the plant by it
  double voltage_ll_rms = 380.0;  // [V]
  double frequency = 50.0;        // [Hz]
  double start = 0.0;             // [s]
};

// Winding temperature of the real machine, when its motor file has a [thermal] table (whose
// coefficients turn temperature into Rs and Rr). One of: a scripted profile (piecewise linear in
// time, held beyond its ends), the motor file's first-order thermal model starting at
// initial_temperature, or a constant initial_temperature. Without either the windings stay at
// their reference temperatures (Rs, Rr as in the equivalent circuit).
struct WindingTemperatureConfig {
  std::vector<double> profile_time;    // [s], increasing
  std::vector<double> profile_stator;  // [deg C] stator winding at profile_time
  std::vector<double> profile_rotor;   // [deg C] rotor cage; empty: the stator's
  bool initial_given = false;
  double initial_temperature = 0.0;    // [deg C] both windings at t = 0 (default: the ambient with a thermal model)
};

// The defaults are those of every scenario (docs/file-formats.md, [integrator]). The CVODE
// tolerances apply to the cvode method and to the intervals the exact method hands to CVODE; at
// these values CVODE's steady current is within 0.006 % of the equivalent circuit (at rtol 1e-6,
// atol 1e-6: 0.05 %, from the order-1 restarts of every period; tests/plant, test_plant_exact).
struct IntegratorConfig {
  bool energy_ledger = false;   // integrate the energy ledger (energy-balance checks); by CVODE
                                // (or RK4): with it the exact method is CVODE throughout
  Integrator method = Integrator::exact;
  double rtol = 1e-7;           // CVODE relative tolerance
  double atol_current = 1e-7;   // [A] CVODE absolute tolerances
  double atol_flux = 1e-7;      // [Wb]
  double atol_speed = 1e-6;     // [rad/s mech] (and the angle [rad mech])
  double rk4_step = 1e-6;       // [s] largest step of the RK4 integrator
};

struct PlantConfig {
  afo::cfg::MotorParams motor;      // the real machine (may differ from the firmware's belief)
  InverterConfig inverter;
  SensorConfig sensors;
  MechanicsConfig mechanics;
  SineSupplyConfig sine_supply;
  IntegratorConfig integrator;
  WindingTemperatureConfig temperature;
  // Stator resistance drift of the real machine: rs(t) = rs * (1 + rs_drift_rel * ramp(t)),
  // ramp rising linearly from 0 at rs_drift_t0 to 1 at rs_drift_t1.
  double rs_drift_rel = 0.0;
  double rs_drift_t0 = 0.0;
  double rs_drift_t1 = 0.0;
};

}  // namespace afo::plant
