// afodrive-bench: how fast the host closed loop runs (firmware + host HAL + CVODE plant), with the
// averaged and with the switching inverter, on the default scenario. Prints simulated seconds per
// wall-clock second and CVODE steps per control period. Run via `make bench` (not a test: wall
// time depends on the machine and its load; run it on an idle machine).
#include <CLI/CLI.hpp>

#include <cstdio>

#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

namespace {
struct Figure {
  double realtime, steps_per_period, us_per_period;
};

Figure measure(afo::host::Scenario s, double duration, int repeats) {
  s.duration = duration;
  Figure best{0, 0, 0};
  for (int r = 0; r < repeats; ++r) {
    afo::host::HilSimulation sim(s);
    const auto sum = sim.run(nullptr);
    const double rt = sum.simulated / sum.wall_seconds;
    if (rt > best.realtime) {
      best.realtime = rt;
      best.steps_per_period = static_cast<double>(sum.solver_steps) / static_cast<double>(sum.periods);
      best.us_per_period = sum.wall_seconds / static_cast<double>(sum.periods) * 1e6;
    }
  }
  return best;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"afodrive-bench: host closed-loop simulation speed"};
  std::string scenario_path = std::string(AFO_SOURCE_DIR) + "/scenarios/default.toml";
  int repeats = 3;
  app.add_option("--scenario", scenario_path, "scenario to time");
  app.add_option("--repeats", repeats, "best of N runs");
  CLI11_PARSE(app, argc, argv);
  const afo::host::Scenario base = afo::host::load_scenario(scenario_path);
  std::printf("afodrive-bench: %s, %.0f Hz control and PWM rate, one core, best of %d\n", base.name.c_str(),
              base.plant.inverter.pwm_frequency, repeats);
  std::printf("%-52s %12s %12s %14s\n", "case", "x real time", "us/period", "CVODE steps/T");

  auto row = [&](const char* name, const afo::host::Scenario& s, double duration) {
    const Figure f = measure(s, duration, repeats);
    std::printf("%-52s %12.1f %12.2f %14.2f\n", name, f.realtime, f.us_per_period, f.steps_per_period);
  };
  afo::host::Scenario s = base;
  s.plant.inverter.model = afo::plant::InverterModel::averaged;
  row("averaged inverter, CVODE Adams rtol 1e-4 (default)", s, base.duration);
  afo::host::Scenario s5 = s;
  s5.plant.integrator.rtol = 1e-5;
  s5.plant.integrator.atol_current = s5.plant.integrator.atol_flux = 1e-6;
  s5.plant.integrator.atol_speed = 1e-5;
  row("averaged inverter, CVODE Adams rtol 1e-5", s5, base.duration);
  afo::host::Scenario sw = base;
  sw.plant.inverter.model = afo::plant::InverterModel::switching;
  row("switching inverter, no dead time, CVODE", sw, 1.0);
  sw.plant.inverter.dead_time = 1e-6;
  sw.drive.board.dead_time = 1e-6f;
  sw.drive.control.deadtime_compensation = true;
  row("switching inverter, 1 us dead time, CVODE", sw, 1.0);
  afo::host::Scenario rk = base;
  rk.plant.integrator.method = afo::plant::Integrator::rk4;
  rk.plant.integrator.rk4_step = 25e-6;
  row("averaged inverter, RK4 25 us (reference integrator)", rk, base.duration);
  return 0;
}
