#pragma once
// Estimator replay: the firmware's adaptive flux observer run alone on a trace's
// recorded stator currents and voltages, as a board's data logger captures them, and its speed
// estimate compared with the trace's measured speed. Any CSV trace with the documented columns
// is accepted (docs/trace-columns.md, docs/tools.md section "afodrive-replay"):
//   t                                    [s], uniform sample period = the control period
//   i_a, i_b, i_c   or i_a, i_b   or i_alpha, i_beta      [A] phase / stationary currents at t
//   v_alpha, v_beta                      [V] average stator voltage over [t, t + dt]
//     or duty_a, duty_b, duty_c with vdc [0..1], [V] duties active over [t, t + dt]
//   omega_m (optional)                   [rad/s mech] measured speed, the reference
// The estimator parameters are built exactly as the firmware builds them
// (afo::fw::make_drive_params<float> on the DriveConfig, with the PWM frequency set to 1/dt).
#include <string>
#include <vector>

#include "firmware/drive_config.h"
#include "firmware/drive_params.h"
#include "hal_host/trace.h"

namespace afo::host {

enum class ReplayVoltage { automatic, alpha_beta, duties };

struct ReplayOptions {
  int gain_design = -1;              // est::research::ObserverGainDesign; < 0: the product's (stabilised)
  bool rs_adaptation = false;        // run the Rs adaptation (with the estimator's own gates)
  double rs_start = 0.0;             // [s] trace time from which Rs adaptation may integrate
  bool allow_slow = false;           // accept a sample period too long for the discretisation
  ReplayVoltage voltage = ReplayVoltage::automatic;  // automatic: v_alpha/v_beta if present
  // Speed adaptation is switched on (and stays on) once |lam_hat| first reaches this fraction of
  // the rated flux; below it the estimator's own floor (min_flux_rel) still holds it.
  double speed_start_flux_rel = 0.5;
  double stator_frequency_filter = 1e-3;  // [s] low-pass of the flux-rotation frequency (Rs gate)
  // Largest |lambda h| of the observer matrix (its eigenvalues per step, at the top speed)
  // accepted without allow_slow.
  double max_step_norm = 0.3;
  // [s] the drive's control period if known (from a scenario); > 0: dt must match it within 1 %
  // (a longer dt means the trace was decimated) unless allow_slow.
  double control_period = 0.0;
};

// The trace's columns as the estimator needs them, SI, validated.
struct ReplayInput {
  std::string source;           // file name, for messages
  double dt = 0.0;              // [s] mean sample period
  std::string current_columns;  // the columns used, e.g. "i_a,i_b,i_c"
  std::string voltage_columns;  // e.g. "v_alpha,v_beta" or "duty_a,duty_b,duty_c,vdc"
  std::vector<double> t, i_alpha, i_beta, v_alpha, v_beta;
  std::vector<double> omega_m;        // empty if the trace has no omega_m
  std::vector<double> omega_hat_obs;  // the firmware's own estimate if traced, else empty
};

// Picks and checks the columns: a missing column, a non-finite or unparsable cell, t not
// strictly increasing, or a non-uniform sample period (beyond 1 %) throws afo::cfg::ConfigError
// naming the file, the line and the column. The sample period itself is checked by
// make_replay_params, which knows the motor.
ReplayInput replay_input(const Trace& trace, const std::string& path, ReplayVoltage voltage = ReplayVoltage::automatic);
// The same from a file (read_trace, then replay_input).
ReplayInput read_replay_input(const std::string& path, ReplayVoltage voltage = ReplayVoltage::automatic);

// make_drive_params<float>(config with board.pwm_frequency = 1/dt and the options' gain design).
// Throws afo::cfg::ConfigError (file = input.source, line 0, column t) if dt is too long for the
// estimator (|lambda h| at the top speed above options.max_step_norm, or dt longer than a known
// control period: a decimated trace) unless allow_slow.
afo::fw::DriveParams<float> make_replay_params(const afo::fw::DriveConfig& config, const ReplayInput& input,
                                                const ReplayOptions& options, double* step_norm = nullptr);

// max |lambda h| over the eigenvalues of the observer matrix (per step) at the top speed
// (motor.max_speed) and nominal Rs: the quantity the discretisation's accuracy depends on.
double observer_step_norm(const afo::fw::DriveParams<float>& params, const afo::fw::DriveConfig& config);

struct ReplayResult {
  std::vector<double> t;
  std::vector<double> omega_m;        // copied from the input (empty if none)
  std::vector<double> omega_hat;      // [rad/s mech] the replayed estimate after row k
  std::vector<double> psi_r_hat;      // [Wb] |lam_hat| after row k
  std::vector<double> rs_hat;         // [ohm]
  std::vector<double> omega_hat_obs;  // copied from the input (empty if none)
  int fault = 0;                      // est::EstimatorFault, 0 = none
  double fault_time = -1.0;           // [s] row at which the estimator stopped
  double speed_adaptation_start = -1.0;  // [s] first row with speed adaptation on
  double step_norm = 0.0;             // max |lambda h| at the top speed
  double dt = 0.0;
};

// Runs est::observer_step once per row. Rows after an estimator fault are not written.
ReplayResult run_replay(const afo::fw::DriveConfig& config, const ReplayInput& input, const ReplayOptions& options);

struct ReplayStats {
  size_t samples = 0;
  double max_abs_err = 0.0;   // max |omega_hat - reference| of the 10 ms moving means
  double mean_abs_err = 0.0;  // mean of the same
};
// Statistics of |omega_hat - reference| over t >= from on `window`-second trailing moving means
// (smooth_trace); reference = omega_m or omega_hat_obs. samples = 0 if the reference is absent.
ReplayStats replay_stats(const ReplayResult& r, double from, bool against_firmware = false, double window = 0.01);

// OUT.csv with t, omega_m (if known), omega_hat_replay, psi_r_hat, rs_hat.
void write_replay(const ReplayResult& r, const std::string& path);

}  // namespace afo::host
