// Plant benchmark (not a test): simulated seconds per wall second for 2 s of representative
// operation: the paper motor running at about 100 rad/s, sinusoidal duties (V/f, 10 kHz PWM),
// stiff DC link. Prints CVODE steps, RHS evaluations and reinits per control period.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "config/motor_params.h"
#include "plant_sim/plant.h"

using namespace afo::plant;

namespace {
struct Case {
  std::string name;
  InverterModel model;
  CvodeMethod method;
  Integrator integ;
  double dead_time;
  double rtol;
};

void run(const Case& c) {
  PlantConfig cfg;
  cfg.motor = afo::cfg::paper_motor();
  cfg.inverter.model = c.model;
  cfg.inverter.dead_time = c.dead_time;
  cfg.integrator.method = c.integ;
  cfg.integrator.cvode_method = c.method;
  cfg.integrator.rtol = c.rtol;
  cfg.integrator.rk4_step = 25e-6;
  cfg.mechanics.load.push_back({LoadTerm::Kind::viscous, 0.0, 0.0, 0.0, 0.005, 0.05});
  Plant p(cfg);
  const double T = p.period();
  const double we = 2.0 * 103.0;                   // electrical [rad/s]: ~100 rad/s mech with slip
  const double vph = 310.27 * we / (2.0 * M_PI * 50.0) + 15.0;  // V/f with a little boost
  const double m = vph / (cfg.inverter.dc.vdc_nominal / 2.0);
  double th = 0.0;
  auto step = [&]() {
    std::array<double, 3> d;
    for (int k = 0; k < 3; ++k) d[k] = 0.5 + 0.5 * m * std::cos(th - 2.0 * M_PI * k / 3.0);
    p.advance(d, true);
    th += we * T;
  };
  const int warm = static_cast<int>(0.5 / T), n = static_cast<int>(2.0 / T);
  for (int k = 0; k < warm; ++k) step();
  const PlantStats s0 = p.stats();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) step();
  const auto t1 = std::chrono::steady_clock::now();
  const PlantStats s1 = p.stats();
  const double wall = std::chrono::duration<double>(t1 - t0).count();
  const double per = static_cast<double>(s1.periods - s0.periods);
  std::printf("%-34s %8.1f x real time  %6.2f us/period  steps/period %6.2f  rhs/period %6.2f  reinits/period %5.2f  omega %.2f rad/s\n",
              c.name.c_str(), 2.0 / wall, wall / per * 1e6, static_cast<double>(s1.solver_steps - s0.solver_steps) / per,
              static_cast<double>(s1.rhs_evals - s0.rhs_evals) / per, static_cast<double>(s1.reinits - s0.reinits) / per, p.truth().omega_m);
}
}  // namespace

int main() {
  std::printf("plant benchmark: paper motor, ~100 rad/s, sinusoidal duties at 10 kHz, 2 s simulated\n");
  run({"averaged, CVODE Adams (default)", InverterModel::averaged, CvodeMethod::adams, Integrator::cvode, 0.0, 1e-6});
  run({"averaged, CVODE BDF + dense Jac", InverterModel::averaged, CvodeMethod::bdf, Integrator::cvode, 0.0, 1e-6});
  run({"averaged, CVODE Adams rtol 1e-4", InverterModel::averaged, CvodeMethod::adams, Integrator::cvode, 0.0, 1e-4});
  run({"averaged, RK4 25 us", InverterModel::averaged, CvodeMethod::adams, Integrator::rk4, 0.0, 1e-6});
  run({"switching, CVODE Adams", InverterModel::switching, CvodeMethod::adams, Integrator::cvode, 0.0, 1e-6});
  run({"switching 1us dead time, Adams", InverterModel::switching, CvodeMethod::adams, Integrator::cvode, 1e-6, 1e-6});
  run({"switching, CVODE BDF + dense Jac", InverterModel::switching, CvodeMethod::bdf, Integrator::cvode, 0.0, 1e-6});
  return 0;
}
