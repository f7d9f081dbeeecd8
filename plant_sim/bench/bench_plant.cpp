// Plant benchmark (not a test): simulated seconds per wall second for 2 s of representative
// operation: the paper motor running at about 100 rad/s (viscous load), sinusoidal duties (V/f,
// 10 kHz PWM), stiff DC link, after 0.5 s of run-up, with each integration method. Prints solver
// steps, RHS evaluations and reinits per control period, and the largest deviation of current and
// speed from a reference run (CVODE, rtol 1e-11) sampled at every period end.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "config/motor_params.h"
#include "plant_sim/plant.h"

using namespace afo::plant;

namespace {
constexpr double kPi = 3.14159265358979323846;

struct Case {
  std::string name;
  InverterModel model;
  Integrator integ;
  double rtol;
  double rk4_step;
  double dead_time;
  afo::cfg::MotorParams motor = afo::cfg::paper_motor();
};

struct Result {
  double speedup, us_per_period, steps, rhs, reinits;
  std::vector<double> ia, om;
};

Result run(const Case& c) {
  PlantConfig cfg;
  cfg.motor = c.motor;
  cfg.inverter.model = c.model;
  cfg.inverter.dead_time = c.dead_time;
  cfg.integrator.method = c.integ;
  cfg.integrator.rtol = c.rtol;
  cfg.integrator.atol_current = cfg.integrator.atol_flux = 0.1 * c.rtol;
  cfg.integrator.atol_speed = c.rtol;
  cfg.integrator.rk4_step = c.rk4_step;
  cfg.mechanics.load.push_back({LoadTerm::Kind::viscous, 0.0, 0.0, 0.0, 0.005, 0.05});
  Plant p(cfg);
  const double T = p.period();
  const double we = 2.0 * 103.0;  // electrical [rad/s]: ~100 rad/s mech with slip
  const double vph = std::sqrt(2.0 / 3.0) * c.motor.rated_voltage_ll_rms * we / (2.0 * kPi * c.motor.rated_frequency) +
                     15.0;  // V/f + boost
  const double m = vph / (cfg.inverter.dc.vdc_nominal / 2.0);
  double th = 0.0;
  std::array<double, 3> d{};
  auto step = [&]() {
    for (int k = 0; k < 3; ++k) d[k] = 0.5 + 0.5 * m * std::cos(th - 2.0 * kPi * k / 3.0);
    p.advance(d, true);
    th += we * T;
  };
  const int warm = static_cast<int>(std::lround(0.5 / T)), n = static_cast<int>(std::lround(2.0 / T));
  for (int k = 0; k < warm; ++k) step();
  Result r;
  r.ia.resize(static_cast<size_t>(n));
  r.om.resize(static_cast<size_t>(n));
  const PlantStats s0 = p.stats();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
    step();
    r.ia[static_cast<size_t>(k)] = p.truth().i_alpha;
    r.om[static_cast<size_t>(k)] = p.truth().omega_m;
  }
  const auto t1 = std::chrono::steady_clock::now();
  const PlantStats s1 = p.stats();
  const double wall = std::chrono::duration<double>(t1 - t0).count();
  const double per = static_cast<double>(s1.periods - s0.periods);
  r.speedup = 2.0 / wall;
  r.us_per_period = wall / per * 1e6;
  r.steps = static_cast<double>(s1.solver_steps - s0.solver_steps) / per;
  r.rhs = static_cast<double>(s1.rhs_evals - s0.rhs_evals) / per;
  r.reinits = static_cast<double>(s1.reinits - s0.reinits) / per;
  return r;
}

void report(const Case& c, const Result& ref) {
  const Result r = run(c);
  double ei = 0.0, ew = 0.0;
  for (size_t k = 0; k < r.ia.size(); ++k) {
    ei = std::max(ei, std::fabs(r.ia[k] - ref.ia[k]));
    ew = std::max(ew, std::fabs(r.om[k] - ref.om[k]));
  }
  std::printf("%-40s %7.1f x  %6.2f us/period  steps %6.2f  rhs %6.2f  reinits %5.2f  max|di| %.1e A  max|dw| %.1e rad/s\n",
              c.name.c_str(), r.speedup, r.us_per_period, r.steps, r.rhs, r.reinits, ei, ew);
}
}  // namespace

int main() {
  std::printf("plant benchmark: paper motor at ~100 rad/s, sinusoidal duties, 10 kHz, 2 s simulated (per control period figures)\n");
  const auto A = InverterModel::averaged, S = InverterModel::switching;
  const auto EX = Integrator::exact, CV = Integrator::cvode, RK = Integrator::rk4;
  const Result ref_a = run({"ref", A, CV, 1e-11, 0, 0});
  const Result ref_s = run({"ref", S, CV, 1e-11, 0, 0});
  const Result ref_d = run({"ref", S, CV, 1e-11, 0, 1e-6});
  std::printf("averaged inverter (reference: CVODE Adams rtol 1e-11, %.1f x):\n", ref_a.speedup);
  report({"exact", A, EX, 1e-6, 0, 0}, ref_a);
  report({"CVODE Adams rtol 1e-6", A, CV, 1e-6, 0, 0}, ref_a);
  report({"CVODE Adams rtol 1e-5", A, CV, 1e-5, 0, 0}, ref_a);
  report({"CVODE Adams rtol 1e-4", A, CV, 1e-4, 0, 0}, ref_a);
  report({"RK4 h = 25 us (T/4)", A, RK, 1e-6, 25e-6, 0}, ref_a);
  report({"RK4 h = 50 us (T/2)", A, RK, 1e-6, 50e-6, 0}, ref_a);
  report({"RK4 h = 100 us (T)", A, RK, 1e-6, 100e-6, 0}, ref_a);
  std::printf("switching inverter, no dead time (reference: CVODE Adams rtol 1e-11, %.1f x):\n", ref_s.speedup);
  report({"exact", S, EX, 1e-6, 0, 0}, ref_s);
  report({"CVODE Adams rtol 1e-6", S, CV, 1e-6, 0, 0}, ref_s);
  report({"CVODE Adams rtol 1e-4", S, CV, 1e-4, 0, 0}, ref_s);
  report({"RK4 h = 5 us", S, RK, 1e-6, 5e-6, 0}, ref_s);
  std::printf("switching inverter, 1 us dead time (reference: CVODE Adams rtol 1e-11, %.1f x):\n", ref_d.speedup);
  report({"exact", S, EX, 1e-6, 0, 1e-6}, ref_d);
  report({"CVODE Adams rtol 1e-6", S, CV, 1e-6, 0, 1e-6}, ref_d);

  // The real-motor effects (motor file tables), averaged inverter, at the default settings
  // (rtol 1e-7; the saturated and iron-loss machines are integrated by CVODE throughout).
  const afo::cfg::MotorParams paper = afo::cfg::paper_motor();
  afo::cfg::MotorParams thermal = paper;
  afo::cfg::Thermal th;
  th.thermal_resistance = 0.5;
  th.thermal_capacitance = 400.0;
  thermal.thermal = th;
  afo::cfg::MotorParams saturated = paper;  // the paper motor with a curve: 20 % saturated at its rated flux
  saturated.saturation = afo::cfg::MagnetisingCurve::inverse_power(1.2 * paper.lm, 1.0 / 0.93, 5.0);
  afo::cfg::MotorParams iron = paper;
  afo::cfg::IronLoss fe;
  fe.r_fe = 20.0 * 2.0 * kPi * 50.0 * paper.lm;  // core loss 5 % of the magnetising reactive power
  iron.iron_loss = fe;
  const Result ref_sat = run({"ref", A, CV, 1e-10, 0, 0, saturated});
  const Result ref_fe = run({"ref", A, CV, 1e-10, 0, 0, iron});
  const Result ref_th = run({"ref", A, CV, 1e-11, 0, 0, thermal});
  std::printf("real-motor effects on the paper motor, averaged inverter (reference: CVODE rtol 1e-10 / 1e-10 / 1e-11):\n");
  report({"thermal model, exact", A, EX, 1e-7, 0, 0, thermal}, ref_th);
  report({"saturation (CVODE rtol 1e-7)", A, EX, 1e-7, 0, 0, saturated}, ref_sat);
  report({"iron loss (CVODE rtol 1e-7)", A, EX, 1e-7, 0, 0, iron}, ref_fe);
  return 0;
}
