// afodrive-bench: how fast the host closed loop runs (firmware + host HAL + plant), with the
// averaged and with the switching inverter, on the default scenario, with the plant's exact
// method (the default) and with CVODE throughout at the tolerances the closed loop used before
// the exact method existed. Prints simulated seconds per wall-clock second and per CPU second of
// the running thread, microseconds per control period and solver steps per period, and for each
// exact row its speed-up over the CVODE row of the same case, measured in the same run. Run via
// `make bench` (not a test: wall time depends on the machine and its load; run it on an idle
// machine; the CPU-time figure is less sensitive to other processes).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <ctime>
#include <string>

#include "bench_cases.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

namespace {

struct Figure {
  double realtime = 0.0;      // simulated / wall seconds
  double realtime_cpu = 0.0;  // simulated / thread CPU seconds
  double us_per_period = 0.0; // wall
  double steps_per_period = 0.0;
};

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Best of `repeats` runs (the least disturbed by other processes).
Figure measure(const afo::host::Scenario& s, int repeats) {
  Figure best;
  for (int r = 0; r < repeats; ++r) {
    afo::host::HilSimulation sim(s);
    const double cpu0 = thread_cpu_seconds();
    const auto sum = sim.run(nullptr);
    const double cpu = thread_cpu_seconds() - cpu0;
    const double rt = sum.simulated / sum.wall_seconds;
    best.realtime_cpu = std::max(best.realtime_cpu, sum.simulated / cpu);
    if (rt > best.realtime) {
      best.realtime = rt;
      best.steps_per_period = static_cast<double>(sum.solver_steps) / static_cast<double>(sum.periods);
      best.us_per_period = sum.wall_seconds / static_cast<double>(sum.periods) * 1e6;
    }
  }
  return best;
}

// The CVODE tolerances of the closed loop before the exact method: rtol 1e-4 (atol 1e-5 A,
// 1e-5 Wb, 1e-4 rad/s) with the averaged inverter, rtol 1e-6 (1e-6, 1e-6, 1e-5) switching.
afo::host::Scenario cvode_as_before(afo::host::Scenario s) {
  auto& ic = s.plant.integrator;
  ic.method = afo::plant::Integrator::cvode;
  const bool averaged = s.plant.inverter.model == afo::plant::InverterModel::averaged;
  ic.rtol = averaged ? 1e-4 : 1e-6;
  ic.atol_current = ic.atol_flux = averaged ? 1e-5 : 1e-6;
  ic.atol_speed = averaged ? 1e-4 : 1e-5;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"afodrive-bench: host closed-loop simulation speed"};
  std::string scenario_path = std::string(AFO_SOURCE_DIR) + "/scenarios/default.toml";
  int repeats = 3;
  double duration = 0.0;
  app.add_option("--scenario", scenario_path, "scenario to time");
  app.add_option("--duration", duration, "simulated seconds of every case [s] (default: the cases' own)");
  app.add_option("--repeats", repeats, "best of N runs");
  CLI11_PARSE(app, argc, argv);
  const afo::host::Scenario base = afo::host::load_scenario(scenario_path);
  std::printf("afodrive-bench: %s, %.0f Hz control and PWM rate, one core, best of %d\n", base.name.c_str(),
              base.plant.inverter.pwm_frequency, repeats);
  std::printf("%-62s %12s %12s %12s %14s %10s\n", "case", "x real time", "x (CPU)", "us/period", "solver steps/T",
              "vs CVODE");

  auto row = [&](const std::string& name, const afo::host::Scenario& s, const Figure* cvode) {
    const Figure f = measure(s, repeats);
    std::printf("%-62s %12.1f %12.1f %12.2f %14.2f", name.c_str(), f.realtime, f.realtime_cpu, f.us_per_period,
                f.steps_per_period);
    if (cvode) std::printf(" %9.1fx", f.realtime_cpu / cvode->realtime_cpu);
    std::printf("\n");
    return f;
  };
  std::vector<afo::bench::BenchCase> cases = afo::bench::bench_cases(base);
  if (duration > 0.0)
    for (auto& c : cases) c.scenario.duration = duration;
  // RK4 at 25 us is unstable on the iron-loss form's fast mode (up to 6e5 1/s).
  const bool stiff_motor = base.plant.motor.iron_loss.has_value();
  for (const auto& c : cases) {
    const bool averaged = c.scenario.plant.inverter.model == afo::plant::InverterModel::averaged;
    const Figure before = row(c.name + (averaged ? ", CVODE rtol 1e-4 (before)" : ", CVODE rtol 1e-6 (before)"),
                              cvode_as_before(c.scenario), nullptr);
    const Figure exact = row(c.name + ", exact", c.scenario, &before);
    // Targets of the exact method (docs/performance.md): averaged >= 100x, switching with dead
    // time >= 20x real time.
    const double target = averaged ? 100.0 : (c.scenario.plant.inverter.dead_time > 0.0 ? 20.0 : 0.0);
    if (target > 0.0)
      std::printf("  target >= %.0fx real time: wall %.1fx %s, CPU %.1fx %s; %.1fx the CVODE path of this run\n", target,
                  exact.realtime, exact.realtime >= target ? "met" : "NOT met", exact.realtime_cpu,
                  exact.realtime_cpu >= target ? "met" : "NOT met", exact.realtime_cpu / before.realtime_cpu);
    if (averaged && !stiff_motor) {
      afo::host::Scenario rk = c.scenario;
      rk.plant.integrator.method = afo::plant::Integrator::rk4;
      rk.plant.integrator.rk4_step = 25e-6;
      row(c.name + ", RK4 25 us", rk, &before);
    }
  }
  return 0;
}
