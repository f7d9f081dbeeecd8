// The plant's integrators at their default settings against the steady-state equivalent circuit
// (closed form), and the exact method against tight CVODE where its circuit changes with the
// state: dead time with currents crossing zero, device drops, gates off (diodes, floating
// terminals), and the direct-on-line start, where the speed changes fastest within an interval.
// Figures quoted in plant_sim/README.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "config/motor_params.h"
#include "plant_sim/plant.h"
#include "plant_test_util.h"

using namespace afo::plant;
using namespace afo::plant::test;

namespace {

PlantConfig default_config(Integrator method) {
  PlantConfig c;  // the integrator's defaults: those of every scenario
  c.motor = afo::cfg::paper_motor();
  c.integrator.method = method;
  return c;
}

PlantConfig tight_cvode(PlantConfig c) {
  c.integrator.method = Integrator::cvode;
  c.integrator.rtol = 1e-10;
  c.integrator.atol_current = c.integrator.atol_flux = 1e-11;
  c.integrator.atol_speed = 1e-10;
  return c;
}

const char* name_of(Integrator m) { return m == Integrator::exact ? "exact" : "cvode"; }

// ---------------------------------------------------------------------------------------------
// At the default settings, the steady current is within 0.02 % of the equivalent circuit.
class DefaultIntegrator : public ::testing::TestWithParam<Integrator> {};

TEST_P(DefaultIntegrator, SineSupplySteadyCurrentMatchesEquivalentCircuit) {
  for (double slip : {0.0, 0.076, -0.076}) {
    PlantConfig cfg = default_config(GetParam());
    cfg.sine_supply.enabled = true;
    cfg.mechanics.imposed_speed = true;
    cfg.mechanics.initial_speed = (1.0 - slip) * kSyncMech;
    Plant p(cfg);
    const double dt = 1e-4;
    for (int k = 0; k < 10000; ++k) p.advance_sine(dt);  // 1 s: 24 rotor time constants
    double i2 = 0.0;
    const int n = 1000;                                  // 5 cycles
    for (int k = 0; k < n; ++k) {
      p.advance_sine(dt);
      i2 += p.truth().i_alpha * p.truth().i_alpha + p.truth().i_beta * p.truth().i_beta;
    }
    const double i_amp = std::sqrt(i2 / n), i_circuit = std::abs(equivalent_circuit(cfg.motor, slip).i_s);
    std::printf("%s, sine supply, slip %+.3f: |i| %.7f A, circuit %.7f A, relative %+.2e\n", name_of(GetParam()), slip,
                i_amp, i_circuit, i_amp / i_circuit - 1.0);
    EXPECT_LT(rel(i_amp, i_circuit), 2e-4) << "slip " << slip;
  }
}

// The averaged inverter with sinusoidal duties, the angle taken at each period's middle: the
// stator voltage is a staircase whose fundamental is V sinc(w T/2) e^{j w t}; the fundamental of
// the period-average current (which the staircase's ripple does not bias) is I sinc(w T/2).
TEST_P(DefaultIntegrator, AveragedInverterSteadyCurrentMatchesEquivalentCircuit) {
  const double slip = 0.076, w = kWs, m = 0.8;
  PlantConfig cfg = default_config(GetParam());
  cfg.mechanics.imposed_speed = true;
  cfg.mechanics.initial_speed = (1.0 - slip) * kSyncMech;
  Plant p(cfg);
  const double T = p.period(), vdc = cfg.inverter.dc.vdc_nominal;
  const int per_cycle = static_cast<int>(std::lround(2.0 * kPi / (w * T)));  // 200
  cplx fundamental = 0.0;
  const int settle = 50 * per_cycle, n = 5 * per_cycle;
  for (int k = 0; k < settle + n; ++k) {
    const double t_mid = (k + 0.5) * T;
    p.advance(sine_duties(w * t_mid, m), true);
    if (k >= settle) fundamental += cplx(p.truth().i_alpha_avg, p.truth().i_beta_avg) * std::exp(cplx(0.0, -w * t_mid));
  }
  const double sinc = std::sin(0.5 * w * T) / (0.5 * w * T);
  const double i_amp = std::abs(fundamental) / n / sinc;
  const double i_circuit = std::abs(equivalent_circuit(cfg.motor, slip, w, 0.5 * m * vdc * sinc).i_s);
  std::printf("%s, averaged inverter, slip %+.3f: fundamental |i| %.7f A, circuit %.7f A, relative %+.2e; "
              "%.2f solver steps per period\n",
              name_of(GetParam()), slip, i_amp, i_circuit, i_amp / i_circuit - 1.0,
              static_cast<double>(p.stats().solver_steps) / static_cast<double>(p.stats().periods));
  EXPECT_LT(rel(i_amp, i_circuit), 2e-4);
}

INSTANTIATE_TEST_SUITE_P(Plant, DefaultIntegrator, ::testing::Values(Integrator::exact, Integrator::cvode),
                         [](const ::testing::TestParamInfo<Integrator>& i) { return std::string(name_of(i.param)); });

// ---------------------------------------------------------------------------------------------
// Exact against tight CVODE, period by period, with the same inputs.
struct Deviation {
  double current = 0.0, speed = 0.0, flux = 0.0;
  double cvode_segments_per_period = 0.0;
};

template <typename Input>
Deviation compare_with_tight_cvode(const PlantConfig& cfg, int periods, Input input) {
  Plant a(cfg), b(tight_cvode(cfg));
  Deviation d;
  for (int k = 0; k < periods; ++k) {
    input(a, k);
    input(b, k);
    const auto &x = a.truth(), &y = b.truth();
    d.current = std::max({d.current, std::fabs(x.i_alpha - y.i_alpha), std::fabs(x.i_beta - y.i_beta)});
    d.flux = std::max({d.flux, std::fabs(x.lam_alpha - y.lam_alpha), std::fabs(x.lam_beta - y.lam_beta)});
    d.speed = std::max(d.speed, std::fabs(x.omega_m - y.omega_m));
  }
  d.cvode_segments_per_period =
      static_cast<double>(a.stats().cvode_segments) / static_cast<double>(std::max<uint64_t>(1, a.stats().periods));
  return d;
}

// V/f at 5 Hz with the switching inverter: the phase currents cross zero (with their ripple,
// several times per crossing) inside dead bands, where the leg's potential jumps with the
// current's sign; the exact method hands those intervals to CVODE, which locates the crossing.
Deviation dead_time_run(double dead_time, double device_drop, double device_resistance) {
  PlantConfig cfg = default_config(Integrator::exact);
  cfg.inverter.model = InverterModel::switching;
  cfg.inverter.dead_time = dead_time;
  cfg.inverter.device_drop = device_drop;
  cfg.inverter.device_resistance = device_resistance;
  cfg.mechanics.load.push_back({LoadTerm::Kind::viscous, 0.0, 0.0, 0.0, 2e-3, 0.05});
  const double w = 2.0 * kPi * 5.0, T = 1.0 / cfg.inverter.pwm_frequency;
  const double m = (kVp * 5.0 / 50.0 + 20.0) / (0.5 * cfg.inverter.dc.vdc_nominal);  // V/f with boost
  return compare_with_tight_cvode(cfg, 4000, [&](Plant& p, int k) { p.advance(sine_duties(w * (k + 0.5) * T, m), true); });
}

TEST(ExactMethod, DeadTimeZeroCrossingsMatchTightCvode) {
  const Deviation d = dead_time_run(2e-6, 0.0, 0.0);
  std::printf("exact vs CVODE rtol 1e-10, 5 Hz V/f, 2 us dead time, 0.4 s: max |di| %.2e A, |dlam| %.2e Wb, "
              "|domega| %.2e rad/s; %.3f CVODE segments per period\n",
              d.current, d.flux, d.speed, d.cvode_segments_per_period);
  EXPECT_GT(d.cvode_segments_per_period, 0.001);  // zero crossings in dead bands did occur
  EXPECT_LT(d.current, 1e-5);
  EXPECT_LT(d.speed, 1e-4);
}

TEST(ExactMethod, DeviceDropMatchesTightCvode) {
  const Deviation d = dead_time_run(1e-6, 1.5, 0.5);
  std::printf("exact vs CVODE rtol 1e-10, 5 Hz V/f, 1 us dead time, 1.5 V + 0.5 ohm, 0.4 s: max |di| %.2e A, "
              "|dlam| %.2e Wb, |domega| %.2e rad/s; %.3f CVODE segments per period\n",
              d.current, d.flux, d.speed, d.cvode_segments_per_period);
  EXPECT_GT(d.cvode_segments_per_period, 0.001);
  EXPECT_LT(d.current, 1e-5);
  EXPECT_LT(d.speed, 1e-4);
}

// Direct-on-line start on the sine supply: up to ~1e4 rad/s^2 on the paper motor's small inertia,
// the hardest case for an electrical solution at a given speed within each interval.
TEST(ExactMethod, DirectOnLineStartMatchesTightCvode) {
  PlantConfig cfg = default_config(Integrator::exact);
  cfg.sine_supply.enabled = true;
  cfg.mechanics.load.push_back({LoadTerm::Kind::viscous, 0.0, 0.0, 0.0, 2e-3, 0.05});
  const Deviation d = compare_with_tight_cvode(cfg, 5000, [](Plant& p, int) { p.advance_sine(1e-4); });
  std::printf("exact vs CVODE rtol 1e-10, DOL start 0.5 s: max |di| %.2e A, |dlam| %.2e Wb, |domega| %.2e rad/s\n",
              d.current, d.flux, d.speed);
  EXPECT_LT(d.current, 1e-5);
  EXPECT_LT(d.speed, 1e-4);
}

// Gates off: the currents decay through the diodes to zero and stay zero (terminals floating at
// the back-EMF), the flux decays freely with T_r.
TEST(ExactMethod, GatesOffMatchesTightCvode) {
  for (InverterModel model : {InverterModel::averaged, InverterModel::switching}) {
    PlantConfig cfg = default_config(Integrator::exact);
    cfg.inverter.model = model;
    cfg.mechanics.imposed_speed = true;
    cfg.mechanics.initial_speed = 50.0;
    const Deviation d = compare_with_tight_cvode(cfg, 1000, [](Plant& p, int k) {
      if (k == 0) p.set_state(1.0, -0.5, 0.85, 0.0, 50.0);
      p.advance({0.5, 0.5, 0.5}, k >= 500);  // off, then on again at 50 % duties
    });
    std::printf("exact vs CVODE rtol 1e-10, gates off 50 ms then on (%s): max |di| %.2e A, |dlam| %.2e Wb\n",
                model == InverterModel::averaged ? "averaged" : "switching", d.current, d.flux);
    EXPECT_LT(d.current, 1e-5);
    EXPECT_LT(d.flux, 1e-5);
  }
}

}  // namespace
