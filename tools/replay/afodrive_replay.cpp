// afodrive-replay: the estimator alone on a trace's recorded currents and voltages.
//   afodrive-replay TRACE (--motor MOTOR.toml | --scenario SCENARIO.toml) [--gain-design D]
//                   [--rs-adaptation] [--rs-start T] [--voltage auto|alpha_beta|duties]
//                   [--out OUT.csv] [--from T0] [--allow-slow]
// Builds est::ObserverParams exactly as the firmware does (make_drive_params<float> with the PWM
// frequency = 1/dt), runs est::observer_step per row, writes OUT.csv and prints the agreement
// of the replayed speed estimate with omega_m (10 ms moving means). docs/tools.md.
// Exit code 0 done, 1 the estimator stopped on a fault, 2 bad input.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "config/config_error.h"
#include "config/motor_params.h"
#include "hal_host/drive_config_io.h"
#include "hal_host/estimator_replay.h"
#include "hal_host/scenario.h"

using namespace afo::host;

int main(int argc, char** argv) {
  CLI::App app{"afodrive-replay: the adaptive flux observer alone on a trace's currents and voltages"};
  std::string trace_path, motor_path, scenario_path, out_path, gain = "config", voltage = "auto";
  double from = 1.0, rs_start = -1.0;
  ReplayOptions opt;
  app.add_option("trace", trace_path, "trace CSV (columns: docs/tools.md, afodrive-replay)")->required();
  auto* motor_opt = app.add_option("--motor", motor_path, "motor file (firmware configuration designed from it)");
  auto* scen_opt = app.add_option("--scenario", scenario_path, "scenario file: its motor, board and [estimator] settings");
  motor_opt->excludes(scen_opt);
  app.add_option("--gain-design", gain, "observer gain: stabilised, pole_placement, zero, published (default: the configuration's)")
      ->check(CLI::IsMember({"config", "stabilised", "pole_placement", "zero", "published"}));
  app.add_flag("--rs-adaptation", opt.rs_adaptation, "run the stator-resistance adaptation");
  app.add_option("--rs-start", rs_start, "time [s] from which Rs adaptation may run (default: the scenario's "
                                         "rs_adaptation_start, else 0)");
  app.add_option("--voltage", voltage, "voltage columns: auto (v_alpha,v_beta if present), alpha_beta, duties")
      ->check(CLI::IsMember({"auto", "alpha_beta", "duties"}));
  app.add_option("--out", out_path, "write t, omega_m, omega_hat_replay, psi_r_hat, rs_hat to this CSV");
  app.add_option("--from", from, "statistics over [FROM, end] [s]")->capture_default_str();
  app.add_flag("--allow-slow", opt.allow_slow, "accept a sample period longer than the estimator needs");
  CLI11_PARSE(app, argc, argv);
  if (motor_path.empty() && scenario_path.empty()) {
    std::cerr << "afodrive-replay: give --motor MOTOR.toml or --scenario SCENARIO.toml\n";
    return 2;
  }

  ReplayResult r;
  ReplayInput in;
  try {
    afo::fw::DriveConfig config;
    if (!scenario_path.empty()) {
      const Scenario sc = load_scenario(scenario_path);
      config = sc.drive;
      opt.control_period = 1.0 / sc.plant.inverter.pwm_frequency;
      if (rs_start < 0.0 && sc.rs_adaptation_start >= 0.0) rs_start = sc.rs_adaptation_start;
    } else {
      afo::plant::PlantConfig plant;
      plant.motor = afo::cfg::load_motor_file(motor_path);
      config = afo::host::product_drive_config(plant.motor, plant);
    }
    opt.rs_start = std::max(rs_start, 0.0);
    const std::map<std::string, int> designs = {{"config", -1}, {"zero", 0}, {"pole_placement", 1}, {"stabilised", 2}, {"published", 3}};
    opt.gain_design = designs.at(gain);
    const std::map<std::string, ReplayVoltage> volts = {
        {"auto", ReplayVoltage::automatic}, {"alpha_beta", ReplayVoltage::alpha_beta}, {"duties", ReplayVoltage::duties}};
    opt.voltage = volts.at(voltage);
    in = read_replay_input(trace_path, opt.voltage);
    r = run_replay(config, in, opt);
  } catch (const afo::cfg::ConfigError& e) {
    std::cerr << "afodrive-replay: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "afodrive-replay: " << e.what() << "\n";
    return 2;
  }

  static const char* const kDesigns[] = {"zero", "pole_placement", "stabilised", "published"};
  std::printf("trace         %s: %zu rows, dt %.6g ms (%.6g Hz)\n", trace_path.c_str(), in.t.size(), in.dt * 1e3,
              1.0 / in.dt);
  std::printf("inputs        currents %s, voltages %s%s\n", in.current_columns.c_str(), in.voltage_columns.c_str(),
              in.omega_m.empty() ? ", no omega_m (estimate only)" : "");
  char rs_text[64] = "off";
  if (opt.rs_adaptation) std::snprintf(rs_text, sizeof rs_text, "from t = %g s", opt.rs_start);
  std::printf("estimator     gain %s, |lambda h| at top speed %.3g, Rs adaptation %s\n",
              opt.gain_design >= 0 ? kDesigns[opt.gain_design] : "from the configuration", r.step_norm, rs_text);
  if (r.speed_adaptation_start >= 0) std::printf("speed adapt.  on from t = %.4f s\n", r.speed_adaptation_start);
  if (!r.rs_hat.empty()) std::printf("rs_hat        final %.4g ohm\n", r.rs_hat.back());
  int rc = 0;
  if (r.fault) {
    static const char* const kFaults[] = {"none", "non-finite value", "flux out of range", "speed out of range"};
    std::printf("FAULT         estimator stopped at t = %.6g s: %s\n", r.fault_time, kFaults[r.fault & 3]);
    rc = 1;
  }
  const ReplayStats s = replay_stats(r, from);
  if (s.samples)
    std::printf("vs omega_m    over [%g, end], 10 ms means: max |omega_hat_replay - omega_m| = %.4g rad/s, mean = %.4g rad/s\n",
                from, s.max_abs_err, s.mean_abs_err);
  else if (!r.omega_m.empty())
    std::printf("vs omega_m    no rows at t >= %g\n", from);
  const ReplayStats f = replay_stats(r, from, true);
  if (f.samples)
    std::printf("vs trace      over [%g, end], 10 ms means: max |omega_hat_replay - omega_hat_obs| = %.4g rad/s, mean = %.4g rad/s\n",
                from, f.max_abs_err, f.mean_abs_err);
  if (!out_path.empty()) {
    try {
      write_replay(r, out_path);
      std::printf("output        %s\n", out_path.c_str());
    } catch (const std::exception& e) {
      std::cerr << "afodrive-replay: " << e.what() << "\n";
      return 3;
    }
  }
  return rc;
}
