#pragma once
// The simulated motor drive power stage: induction machine (stationary frame, stator current and
// rotor flux, docs/equations.md section 2), mechanics and load, inverter (averaged or switching), DC link
// and sensors. The plant owns time: the host HAL asks it to advance exactly one control period
// with the compare values the firmware wrote, then samples the ADC at the carrier peak.
#include <array>
#include <cstdint>
#include <memory>

#include "plant_sim/plant_config.h"

namespace afo::plant {

// Raw converter codes as the microcontroller's ADC would return them.
struct AdcSample {
  uint16_t current[3];  // phases a, b, c [counts], bipolar around mid-scale
  uint16_t vdc;         // [counts]
};

// True physical state, for traces and tests (never fed to the firmware).
struct PlantTruth {
  double t = 0.0;                     // [s]
  double i_alpha = 0.0, i_beta = 0.0; // stator current [A, alpha-beta, peak]
  double lam_alpha = 0.0, lam_beta = 0.0; // rotor flux [Wb, alpha-beta]
  double omega_m = 0.0;               // [rad/s mech]
  double theta_m = 0.0;               // rotor angle [rad mech], unwrapped
  double torque_e = 0.0;              // [N m]
  double torque_load = 0.0;           // [N m]
  double vdc = 0.0;                   // [V]
  double v_alpha = 0.0, v_beta = 0.0; // stator voltage averaged over the last period [V]
  double rs = 0.0;                    // [ohm] current value of the machine's Rs
  double rr = 0.0;                    // [ohm] current value of the machine's Rr (temperature)
  double temperature_stator = 0.0;    // [deg C] winding temperatures (the reference ones without
  double temperature_rotor = 0.0;     //   a [thermal] model or profile; 0 without [thermal])
  double iron_loss = 0.0;             // [W] core loss now (0 without [iron_loss])
  double friction_torque = 0.0;       // [N m] the motor's own friction and windage now
  std::array<double, 3> i_phase{};    // [A]
  double i_alpha_avg = 0.0, i_beta_avg = 0.0; // stator current averaged over the last period [A]
};

// Energy bookkeeping integrated with the state (for the energy-balance test).
struct EnergyLedger {
  double electrical_in = 0.0;  // int 3/2 Re(v i*) dt [J]
  double copper_loss = 0.0;    // stator + rotor [J]
  double mechanical_out = 0.0; // int T_e omega_m dt [J]
  double magnetic_stored = 0.0;// current stored magnetic energy [J]
  double kinetic_stored = 0.0; // 1/2 J omega^2 [J]
  // Additions: the rest of the mechanical and DC-link books.
  double friction_loss = 0.0;  // int T_f omega_m dt [J]: viscous, Coulomb and windage (mechanics.h)
  double iron_loss = 0.0;      // int 3/2 |e|^2 / R_fe dt [J] (machine with iron loss)
  double load_work = 0.0;      // int T_load omega_m dt [J] (work done on the load)
  double dc_link_out = 0.0;    // int vdc i_inverter dt [J] (energy drawn from the link by the inverter)
  double device_loss = 0.0;    // int sum (V_drop |i| + R i^2) dt [J] (switch and diode conduction)
  double source_in = 0.0;      // int vdc i_source dt [J] (finite link: into the capacitor node)
  double brake_loss = 0.0;     // int vdc i_brake dt [J]
  double capacitor_stored = 0.0; // 1/2 C vdc^2 [J] (finite link; 0 when stiff)
};

struct PlantStats {
  uint64_t periods = 0;
  uint64_t solver_steps = 0;   // CVODE internal steps, RK4 steps, or exact-solution intervals
  uint64_t rhs_evals = 0;
  uint64_t reinits = 0;        // CVODE restarts
  uint64_t cvode_segments = 0; // exact method: segments handed to CVODE (a circuit that is not linear)
};

class Plant {
 public:
  explicit Plant(const PlantConfig& config);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Advance exactly one control period T = 1/pwm_frequency with the given duties (fraction of the
  // period each leg's upper switch is commanded on, centred on the period's middle, [0, 1]) and
  // gate enable. With the gates disabled the legs conduct through the diodes only.
  void advance(const std::array<double, 3>& duty, bool gates_enabled);

  // Advance by dt with the sine supply (validation mode), no inverter involved.
  void advance_sine(double dt);

  // ADC sample at the carrier peak, i.e. now (the start of the next period).
  AdcSample sample_adc();
  // Quadrature encoder count (4 * lines per revolution), wrapping modulo 2^32.
  uint32_t encoder_count() const;

  const PlantTruth& truth() const;
  EnergyLedger energy() const;
  const PlantStats& stats() const;
  double period() const;
  double time() const;

  // Test hooks: set the electrical and mechanical state directly (a machine with iron loss takes
  // the magnetising flux the branch would carry without R_fe).
  void set_state(double i_alpha, double i_beta, double lam_alpha, double lam_beta, double omega_m);
  // The machine with iron loss: its magnetising flux psi_m [Wb] (after set_state).
  void set_magnetising_flux(double psi_alpha, double psi_beta);
  // Imposed speed (validation, estimator tests): speed held at omega_m [rad/s mech].
  void set_imposed_speed(double omega_m);

  // Fault injection (the host runner's [[fault]] tables, docs/reliability.md). Each acts from the
  // next advance() / sample_adc() on.
  // Phase 0..2 disconnected between its inverter leg and the machine: its current is forced to
  // zero at once (the energy of its inductance is dropped, as in an arc that quenches within the
  // period) and stays zero; the machine terminal floats at the back-EMF.
  void set_phase_open(int phase, bool open);
  // Current channel 0..2: an offset [counts] and a relative gain error added to the configured
  // ones; they act with ideal sensors too.
  void set_current_fault_offset(int phase, double counts);
  void set_current_fault_gain(int phase, double gain_error);
  // Current channel 0..2 stuck at `code`; code < 0 freezes it at the code of its next sample.
  void set_adc_stuck(int phase, int code);
  // Voltage of the source behind the finite DC link's resistance [V] (default: vdc_nominal); the
  // capacitor follows through the source resistance. No effect on a stiff link.
  void set_dc_source_voltage(double volts);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace afo::plant
