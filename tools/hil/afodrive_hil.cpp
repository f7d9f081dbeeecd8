// afodrive-hil: runs a closed-loop scenario (firmware + host HAL + SUNDIALS plant), prints a short
// summary and writes the trace (CSV) and its plot (PNG).
//   afodrive-hil scenarios/default.toml [--out out] [--trace FILE] [--no-plot]
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "config/config_error.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "hal_host/trace.h"

namespace {
const char* fault_name(int code) {
  switch (code) {
    case 0: return "none";
    case 1: return "overcurrent";
    case 2: return "hardware trip";
    case 3: return "DC-link overvoltage";
    case 4: return "DC-link undervoltage";
    case 5: return "overspeed";
    case 6: return "ADC channel at rail";
    case 7: return "estimator non-finite";
    case 8: return "estimator flux out of range";
    case 9: return "estimator speed out of range";
    case 10: return "estimator diverged (current error persistently large)";
    case 11: return "stall (torque at limit, speed not approaching the reference)";
    case 12: return "open phase";
    case 13: return "current ADC channel stuck";
    case 14: return "current sensor fault (phase currents do not sum to zero)";
    case 15: return "ISR deadline overrun";
    case 16: return "Rs estimate pinned at its clamp";
    case 17: return "invalid command (not a finite number)";
    default: return "unknown";
  }
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"afodrive-hil: host closed-loop run of the drive firmware against the simulated motor"};
  std::string scenario_path;
  std::string out_dir = "out";
  std::string trace_path;
  bool no_plot = false;
  bool fixed_columns = false;
  bool fixed_point = false;
  int decimation = 0;
  app.add_option("scenario", scenario_path, "scenario file (TOML)")->required();
  app.add_option("--out", out_dir, "output folder for trace and plot");
  app.add_option("--trace", trace_path, "trace file (default OUT/<scenario name>.csv)");
  app.add_flag("--no-plot", no_plot, "do not render the PNG plot");
  app.add_flag("--fixed-point", fixed_point, "run the firmware built in fixed point (control Q24, estimator Q26, firmware/scalar_groups.h)");
  app.add_option("--decimation", decimation, "ISR periods per trace row, overriding the scenario's [log] decimation")
      ->check(CLI::Range(1, 100000));
  app.add_flag("--fixed-columns", fixed_columns,
               "write only the 19 fixed columns, 7 significant digits (committed regression traces)");
  CLI11_PARSE(app, argc, argv);

  afo::host::Scenario scenario;
  try {
    scenario = afo::host::load_scenario(scenario_path);
  } catch (const afo::cfg::ConfigError& e) {
    std::cerr << "afodrive-hil: " << e.what() << "\n";
    return 2;
  }
  if (fixed_point && scenario.fixed_point_error) {  // only the fixed-point build needs the range
    std::cerr << "afodrive-hil: " << scenario.fixed_point_error->what() << "\n";
    return 2;
  }
  if (decimation > 0) scenario.log_decimation = decimation;
  std::filesystem::create_directories(out_dir);
  if (trace_path.empty()) trace_path = out_dir + "/" + scenario.name + ".csv";

  afo::host::RunSummary s;
  try {
    std::vector<std::string> cols = afo::host::trace_columns();
    if (fixed_columns) cols.resize(afo::host::kFixedTraceColumns);
    afo::host::TraceWriter trace(trace_path, cols, fixed_columns ? 7 : 9);
    if (fixed_point) {
      afo::host::FixedHilSimulation sim(scenario);
      s = sim.run(&trace);
    } else {
      afo::host::HilSimulation sim(scenario);
      s = sim.run(&trace);
    }
    trace.close();
  } catch (const std::exception& e) {
    std::cerr << "afodrive-hil: " << e.what() << "\n";
    return 3;
  }

  std::printf("scenario      %s (%s)%s\n", scenario.name.c_str(), scenario_path.c_str(),
              fixed_point ? ", firmware in Q24 fixed point" : "");
  std::printf("simulated     %.3f s in %.2f s wall (%.1fx real time), %llu periods, %.2f solver steps/period\n",
              s.simulated, s.wall_seconds, s.simulated / s.wall_seconds, static_cast<unsigned long long>(s.periods),
              s.periods ? static_cast<double>(s.solver_steps) / static_cast<double>(s.periods) : 0.0);
  std::printf("speed error   final window: rms %.4f rad/s, max %.4f rad/s (omega_m - omega_ref)\n", s.final_tracking_rms,
              s.final_tracking_max);
  std::printf("estimate      max |omega_hat_obs - omega_m| while running: %.4f rad/s\n", s.max_estimate_error);
  std::printf("currents      peak phase %.3f A, rms over the final window %.3f A\n", s.peak_phase_current, s.rms_phase_current);
  std::printf("isr           longest %.1f us by the HAL clock (%s)\n", 1e6 * s.max_isr_time,
              scenario.wall_clock ? "the host's wall clock, [timing] clock = \"wall\"" : "simulated");
  if (s.fault) std::printf("TRIP          %s (code %d) at t = %.4f s\n", fault_name(s.fault), s.fault, s.fault_time);
  else std::printf("trip          none\n");
  std::printf("trace         %s\n", trace_path.c_str());

  if (!no_plot) {
    // NAME.csv or NAME.csv.gz (compressed, docs/trace-columns.md) -> NAME.png
    const std::string stem = afo::host::is_compressed_trace_path(trace_path) ? trace_path.substr(0, trace_path.size() - 3) : trace_path;
    std::string png = stem.substr(0, stem.size() - 4) + ".png";
    std::string cmd = "/usr/bin/python3 " + std::string(AFO_SOURCE_DIR) + "/tools/plot_trace.py '" + trace_path +
                      "' '" + png + "' --title '" + scenario.name + "'";
    if (std::system(cmd.c_str()) == 0) std::printf("plot          %s\n", png.c_str());
    else std::printf("plot          not written (needs /usr/bin/python3 with matplotlib: apt-get install python3-matplotlib)\n");
  }
  return 0;
}
