// Acceptance tests of the simulated power stage (plant_sim): machine against the T-equivalent
// circuit, energy balance, CVODE against the RK4 reference, direct-on-line start, inverter
// mechanisms (averaging, switching, dead time, device drop), sensors, diode-only operation and the
// finite DC link. Figures measured by these tests are quoted in plant_sim/README.md.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "config/motor_params.h"
#include "plant_sim/plant.h"
#include "plant_test_util.h"

using namespace afo::plant;
using namespace afo::plant::test;

namespace {

struct SteadyMeasure {
  double i_amp, pf, torque;
};
// Run the sine supply for `settle` seconds, then measure over `cycles` whole 50 Hz cycles.
SteadyMeasure measure_steady(Plant& p, double settle, int cycles) {
  const double dt = 1e-4;
  const int ns = static_cast<int>(std::lround(settle / dt));
  for (int k = 0; k < ns; ++k) p.advance_sine(dt);
  const EnergyLedger e0 = p.energy();
  const int nm = static_cast<int>(std::lround(cycles * 0.02 / dt));
  double i2 = 0.0, te = 0.0;
  for (int k = 0; k < nm; ++k) {
    p.advance_sine(dt);
    const auto& t = p.truth();
    i2 += t.i_alpha * t.i_alpha + t.i_beta * t.i_beta;
    te += t.torque_e;
  }
  const EnergyLedger e1 = p.energy();
  SteadyMeasure s;
  s.i_amp = std::sqrt(i2 / nm);
  const double pw = (e1.electrical_in - e0.electrical_in) / (nm * dt);
  s.pf = pw / (1.5 * kVp * s.i_amp);
  s.torque = te / nm;
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------- T1 --
class SteadyState : public ::testing::TestWithParam<double> {};

TEST_P(SteadyState, MatchesEquivalentCircuit) {
  const double slip = GetParam();
  PlantConfig cfg = paper_config();
  // Tight tolerances: this test checks the model equations, not the integrator. With the default
  // rtol = 1e-6 the steady-state bias is 2e-4..5e-4 relative (README), inside 0.1 % but closer.
  cfg.integrator.rtol = 1e-9;
  cfg.integrator.atol_current = cfg.integrator.atol_flux = 1e-10;
  cfg.sine_supply.enabled = true;
  cfg.mechanics.imposed_speed = true;
  cfg.mechanics.initial_speed = (1.0 - slip) * kSyncMech;
  Plant p(cfg);
  const SteadyMeasure s = measure_steady(p, 1.0, 5);
  const Circuit c = equivalent_circuit(cfg.motor, slip);
  std::printf("slip %+.3f: |i| %.6f A (circuit %.6f)  pf %.6f (%.6f)  torque %.6f N m (%.6f)\n", slip,
              s.i_amp, std::abs(c.i_s), s.pf, c.pf, s.torque, c.torque);
  EXPECT_LT(rel(s.i_amp, std::abs(c.i_s)), 1e-3);
  EXPECT_LT(rel(s.pf, c.pf), 1e-3);
  if (slip == 0.0) {
    EXPECT_LT(std::fabs(s.torque), 1e-3 * cfg.motor.rated_torque);
  } else {
    EXPECT_LT(rel(s.torque, c.torque), 1e-3);
  }
}
// no load (synchronous), rated slip (motoring), generating
INSTANTIATE_TEST_SUITE_P(Plant, SteadyState, ::testing::Values(0.0, 0.076, -0.076));

TEST(SteadyState, RatedSlipGivesRatedTorqueRegion) {
  // sanity of the operating point itself (docs/equations.md section 10: rated torque ~0.94 pu of 1.5 N m at 7.6 %)
  const Circuit c = equivalent_circuit(afo::cfg::paper_motor(), 0.076);
  EXPECT_GT(c.torque, 1.2);
  EXPECT_LT(c.torque, 1.8);
}

// ---------------------------------------------------------------------------------------- T2 --
TEST(EnergyBalance, DirectOnLineStart) {
  PlantConfig cfg = paper_config();
  cfg.motor.viscous_friction = 2e-4;
  cfg.mechanics.load.push_back({LoadTerm::Kind::passive, 0.3, 0.0, 0.0, 0.0, 0.05});
  cfg.mechanics.load.push_back({LoadTerm::Kind::step, 0.4, 0.3, 0.0, 0.0, 0.05});
  cfg.rs_drift_rel = 0.2;
  cfg.rs_drift_t0 = 0.1;
  cfg.rs_drift_t1 = 0.4;
  Plant p(cfg);
  const EnergyLedger e0 = p.energy();
  for (int k = 0; k < 500; ++k) p.advance_sine(1e-3);
  const EnergyLedger e = p.energy();
  const double in = e.electrical_in - e0.electrical_in;
  const double out = e.copper_loss + (e.magnetic_stored - e0.magnetic_stored) + (e.kinetic_stored - e0.kinetic_stored) +
                     e.friction_loss + e.load_work;
  const double resid_el = in - e.copper_loss - (e.magnetic_stored - e0.magnetic_stored) - e.mechanical_out;
  std::printf("DOL 0.5 s: in %.6f J, copper %.6f, mech %.6f (kinetic %.6f friction %.6f load %.6f), magnetic %.6f; "
              "residual %.3e J = %.3e of input (electrical side %.3e)\n",
              in, e.copper_loss, e.mechanical_out, e.kinetic_stored, e.friction_loss, e.load_work, e.magnetic_stored,
              in - out, (in - out) / in, resid_el / in);
  EXPECT_GT(in, 10.0);
  EXPECT_GT(e.friction_loss, 0.0);
  EXPECT_GT(e.load_work, 0.0);
  EXPECT_LT(std::fabs(in - out), 1e-4 * in);
  EXPECT_LT(std::fabs(resid_el), 1e-4 * in);
}

// ---------------------------------------------------------------------------------------- T3 --
static std::pair<double, double> cvode_vs_rk4(double rtol, double atol) {
  PlantConfig cfg = paper_config();
  cfg.integrator.method = Integrator::cvode;
  cfg.integrator.rtol = rtol;
  cfg.integrator.atol_current = cfg.integrator.atol_flux = atol;
  cfg.mechanics.load.push_back({LoadTerm::Kind::viscous, 0.0, 0.0, 0.0, 2e-3, 0.05});
  PlantConfig cr = cfg;
  cr.integrator.method = Integrator::rk4;
  cr.integrator.rk4_step = 1e-6;
  Plant a(cfg), b(cr);
  double ei = 0.0, ew = 0.0, imax = 0.0;
  for (int k = 0; k < 1000; ++k) {
    a.advance_sine(1e-3);
    b.advance_sine(1e-3);
    const auto &x = a.truth(), &r = b.truth();
    ei = std::max({ei, std::fabs(x.i_alpha - r.i_alpha), std::fabs(x.i_beta - r.i_beta)});
    ew = std::max(ew, std::fabs(x.omega_m - r.omega_m));
    imax = std::max(imax, std::hypot(r.i_alpha, r.i_beta));
  }
  std::printf("CVODE (rtol %.0e) vs RK4 (h = 1 us), DOL 1 s: max |di| = %.3e A (peak current %.2f A), "
              "max |domega| = %.3e rad/s, final omega %.4f; CVODE steps %llu, RK4 steps %llu\n",
              cfg.integrator.rtol, ei, imax, ew, b.truth().omega_m,
              static_cast<unsigned long long>(a.stats().solver_steps),
              static_cast<unsigned long long>(b.stats().solver_steps));
  return {ei, ew};
}

TEST(Integrator, CvodeAgreesWithRk4OnDirectOnLineStart) {
  // Default tolerances (rtol 1e-6): measured 8.8e-6 A and 3.0e-4 rad/s (2e-6 of the speed).
  const auto d = cvode_vs_rk4(1e-6, 1e-7);
  EXPECT_LT(d.first, 2e-5);
  EXPECT_LT(d.second, 1e-3);
  // Tight tolerances: the difference shrinks to the RK4 reference's own level.
  const auto t = cvode_vs_rk4(1e-10, 1e-11);
  EXPECT_LT(t.first, 1e-7);
  EXPECT_LT(t.second, 1e-6);
}

TEST(Integrator, Rk4AtQuarterPeriodMatchesCvodeWithAveragedInverter) {
  // Averaged inverter, RK4 with 4 steps per period (afo_bench_plant).
  PlantConfig cfg = paper_config();
  cfg.integrator.method = Integrator::cvode;
  cfg.mechanics.load.push_back({LoadTerm::Kind::viscous, 0.0, 0.0, 0.0, 5e-3, 0.05});
  cfg.integrator.rtol = 1e-10;
  cfg.integrator.atol_current = cfg.integrator.atol_flux = 1e-11;
  PlantConfig cr = cfg;
  cr.integrator.method = Integrator::rk4;
  cr.integrator.rk4_step = 25e-6;
  Plant a(cfg), b(cr);
  const double we = 2.0 * 103.0, T = a.period();
  double th = 0.0, ei = 0.0, ew = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const auto d = sine_duties(th, 0.55);
    a.advance(d, true);
    b.advance(d, true);
    th += we * T;
    ei = std::max({ei, std::fabs(a.truth().i_alpha - b.truth().i_alpha), std::fabs(a.truth().i_beta - b.truth().i_beta)});
    ew = std::max(ew, std::fabs(a.truth().omega_m - b.truth().omega_m));
  }
  std::printf("averaged inverter, RK4 (25 us) vs CVODE (rtol 1e-10), 0.3 s start-up: max |di| %.2e A, max |dw| %.2e rad/s\n",
              ei, ew);
  EXPECT_LT(ei, 1e-6);
  EXPECT_LT(ew, 1e-5);
}

// ---------------------------------------------------------------------------------------- T4 --
TEST(DirectOnLine, ReachesNoLoadSpeedAndCurrent) {
  PlantConfig cfg = paper_config();
  // With the default rtol = 1e-6 the final speed is 157.08044 (+8e-4 rad/s integration bias) and
  // the current 2e-4 above the circuit value; tight tolerances remove both.
  cfg.integrator.rtol = 1e-9;
  cfg.integrator.atol_current = cfg.integrator.atol_flux = 1e-10;
  Plant p(cfg);
  double t_reach = -1.0;
  for (int k = 0; k < 1000; ++k) {
    p.advance_sine(1e-3);
    if (t_reach < 0 && p.truth().omega_m > 0.99 * kSyncMech) t_reach = p.time();
  }
  const SteadyMeasure s = measure_steady(p, 0.0, 5);
  const Circuit c = equivalent_circuit(cfg.motor, 0.0);
  std::printf("DOL: 99 %% speed at %.4f s, omega %.6f rad/s (sync %.6f), |i| %.6f A peak = %.6f A rms (circuit %.6f peak)\n",
              t_reach, p.truth().omega_m, kSyncMech, s.i_amp, s.i_amp / std::sqrt(2.0), std::abs(c.i_s));
  EXPECT_NEAR(p.truth().omega_m, kSyncMech, 1e-4);
  EXPECT_LT(rel(s.i_amp, std::abs(c.i_s)), 1e-3);
  EXPECT_NEAR(s.i_amp / std::sqrt(2.0), 0.60, 0.01);
}

// ---------------------------------------------------------------------------------------- T5 --
TEST(Inverter, AveragedConstantDutiesGiveExpectedPhaseVoltages) {
  PlantConfig cfg = paper_config();
  cfg.mechanics.imposed_speed = true;
  Plant p(cfg);
  const double vdc = cfg.inverter.dc.vdc_nominal;
  for (int k = 0; k < 10; ++k) p.advance({0.6, 0.5, 0.4}, true);
  // v_an = (0.6 - 0.5) vdc, v_bn = 0, v_cn = -0.1 vdc  ->  v_alpha = v_an, v_beta = (v_bn - v_cn)/sqrt3
  EXPECT_NEAR(p.truth().v_alpha, 0.1 * vdc, 1e-9 * vdc);
  EXPECT_NEAR(p.truth().v_beta, 0.1 * vdc / kSqrt3, 1e-9 * vdc);
  // common mode has no effect
  for (int k = 0; k < 10; ++k) p.advance({0.9, 0.8, 0.7}, true);
  EXPECT_NEAR(p.truth().v_alpha, 0.1 * vdc, 1e-9 * vdc);
  EXPECT_NEAR(p.truth().v_beta, 0.1 * vdc / kSqrt3, 1e-9 * vdc);
}

TEST(Inverter, SwitchingWithoutDeadTimeFollowsAveragedModel) {
  PlantConfig cfg = paper_config();
  cfg.mechanics.imposed_speed = true;
  cfg.mechanics.initial_speed = 100.0;
  PlantConfig cs = cfg;
  cs.inverter.model = InverterModel::switching;
  Plant a(cfg), s(cs);
  const double we = 2.0 * 103.0, T = a.period();
  double th = 0.0, eavg = 0.0, ebnd = 0.0, iamp = 0.0, evavg = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 0.2 s
    const auto d = sine_duties(th, 0.8);
    a.advance(d, true);
    s.advance(d, true);
    th += we * T;
    const auto &x = a.truth(), &y = s.truth();
    eavg = std::max({eavg, std::fabs(x.i_alpha_avg - y.i_alpha_avg), std::fabs(x.i_beta_avg - y.i_beta_avg)});
    ebnd = std::max({ebnd, std::fabs(x.i_alpha - y.i_alpha), std::fabs(x.i_beta - y.i_beta)});
    evavg = std::max({evavg, std::fabs(x.v_alpha - y.v_alpha), std::fabs(x.v_beta - y.v_beta)});
    iamp = std::max(iamp, std::hypot(x.i_alpha, x.i_beta));
  }
  std::printf("switching vs averaged (no dead time), 0.2 s: period-average current max diff %.3e A, at the carrier "
              "peak %.3e A (peak current %.3f A), period-average voltage max diff %.3e V; switching: %.2f reinits/period\n",
              eavg, ebnd, iamp, evavg, static_cast<double>(s.stats().reinits) / static_cast<double>(s.stats().periods));
  EXPECT_LT(evavg, 1e-6);       // same volt-seconds per period (no dead time, no drops)
  EXPECT_LT(eavg, 1e-3 * iamp); // same period-average current trajectory
  EXPECT_LT(ebnd, 1e-2 * iamp);
}

namespace {
// Phase voltage error of the switching model against the ideal volt-seconds of the duties,
// with a DC current (i_a > 0, i_b = i_c < 0) in a standing machine.
std::array<double, 3> phase_voltage_error(double dead_time, double drop, double resistance, std::array<double, 3>* i_out) {
  PlantConfig cfg = paper_config();
  cfg.mechanics.imposed_speed = true;
  cfg.inverter.model = InverterModel::switching;
  cfg.inverter.dead_time = dead_time;
  cfg.inverter.device_drop = drop;
  cfg.inverter.device_resistance = resistance;
  Plant p(cfg);
  const double vdc = cfg.inverter.dc.vdc_nominal;
  const double dv = 38.0 / vdc;  // ~1 A in phase a
  const std::array<double, 3> d = {0.5 + 2.0 / 3.0 * dv, 0.5 - 1.0 / 3.0 * dv, 0.5 - 1.0 / 3.0 * dv};
  for (int k = 0; k < 1000; ++k) p.advance(d, true);
  double va = 0.0, vb = 0.0;
  for (int k = 0; k < 10; ++k) {
    p.advance(d, true);
    va += p.truth().v_alpha / 10.0;
    vb += p.truth().v_beta / 10.0;
  }
  const double ia = (2.0 / 3.0) * vdc * (d[0] - 0.5 * d[1] - 0.5 * d[2]);
  const double ib = (d[1] - d[2]) * vdc / kSqrt3;
  const double ea = va - ia, eb = vb - ib;
  *i_out = p.truth().i_phase;
  return {ea, -0.5 * ea + 0.5 * kSqrt3 * eb, -0.5 * ea - 0.5 * kSqrt3 * eb};
}
}  // namespace

TEST(Inverter, DeadTimeVoltageErrorOpposesCurrent) {
  const double td = 2e-6, T = 1e-4, vdc = 537.0;
  std::array<double, 3> i;
  const auto e = phase_voltage_error(td, 0.0, 0.0, &i);
  const double x = vdc * td / T;  // per leg
  double ms = 0.0;
  for (int k = 0; k < 3; ++k) ms += (i[k] > 0 ? 1.0 : -1.0) / 3.0;
  std::printf("dead time %.1f us: currents %.3f %.3f %.3f A, phase voltage errors %.4f %.4f %.4f V (per leg vdc td/T = %.4f V)\n",
              td * 1e6, i[0], i[1], i[2], e[0], e[1], e[2], x);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(e[k] * i[k], 0.0) << "phase " << k;
    const double expect = -x * ((i[k] > 0 ? 1.0 : -1.0) - ms);
    EXPECT_NEAR(e[k], expect, 0.01 * x) << "phase " << k;
  }
}

TEST(Inverter, DeviceDropOpposesCurrent) {
  const double vd = 1.5, rd = 0.5;
  std::array<double, 3> i;
  const auto e = phase_voltage_error(0.0, vd, rd, &i);
  // leg error -sign(i)(vd + rd |i|), phase error = leg error - mean
  double le[3], mean = 0.0;
  for (int k = 0; k < 3; ++k) {
    le[k] = -(i[k] > 0 ? 1.0 : -1.0) * vd - rd * i[k];
    mean += le[k] / 3.0;
  }
  std::printf("device drop %.1f V + %.1f ohm: phase voltage errors %.4f %.4f %.4f V (expected %.4f %.4f %.4f)\n", vd, rd,
              e[0], e[1], e[2], le[0] - mean, le[1] - mean, le[2] - mean);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(e[k] * i[k], 0.0);
    EXPECT_NEAR(e[k], le[k] - mean, 0.02 * vd);  // the current ripple makes rd|i| slightly different
  }
}

// ---------------------------------------------------------------------------------------- T6 --
TEST(Sensors, IdealCodesAndClamping) {
  PlantConfig cfg = paper_config();
  cfg.sensors.ideal = true;
  cfg.mechanics.imposed_speed = true;
  Plant p(cfg);
  p.set_state(1.0, 0.0, 0.0, 0.0, 0.0);
  AdcSample a = p.sample_adc();
  EXPECT_EQ(a.current[0], 2458);  // 2048 + 1/5 * 2048 = 2457.6
  EXPECT_EQ(a.current[1], 1843);  // 2048 - 0.5/5 * 2048 = 1843.2
  EXPECT_EQ(a.current[2], 1843);
  EXPECT_EQ(a.vdc, 2749);         // 537/800 * 4095 = 2748.79
  p.set_state(10.0, 0.0, 0.0, 0.0, 0.0);
  a = p.sample_adc();
  EXPECT_EQ(a.current[0], 4095);
  EXPECT_EQ(a.current[1], 0);
  EXPECT_EQ(a.current[2], 0);
}

TEST(Sensors, GainOffsetAndDeterministicNoise) {
  PlantConfig cfg = paper_config();
  cfg.mechanics.imposed_speed = true;
  cfg.sensors.current[0].gain_error = 0.01;
  cfg.sensors.current[0].offset_counts = 3.0;
  cfg.sensors.vdc.gain_error = -0.02;
  cfg.sensors.vdc.offset_counts = -5.0;
  {
    Plant p(cfg);
    p.set_state(1.0, 0.0, 0.0, 0.0, 0.0);
    const AdcSample a = p.sample_adc();
    EXPECT_EQ(a.current[0], 2465);  // 2048 + 409.6 * 1.01 + 3 = 2464.696
    EXPECT_EQ(a.current[1], 1843);
    EXPECT_EQ(a.vdc, 2689);         // 2748.79 * 0.98 - 5 = 2688.81
  }
  cfg.sensors.current_noise_counts = 2.0;
  cfg.sensors.vdc_noise_counts = 1.0;
  cfg.sensors.noise_seed = 42;
  Plant p1(cfg), p2(cfg);
  PlantConfig c3 = cfg;
  c3.sensors.noise_seed = 43;
  Plant p3(c3);
  for (Plant* q : {&p1, &p2, &p3}) q->set_state(0.0, 0.0, 0.0, 0.0, 0.0);
  int same12 = 0, same13 = 0;
  double s1 = 0.0, s2 = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const AdcSample a = p1.sample_adc(), b = p2.sample_adc(), c = p3.sample_adc();
    same12 += (a.current[1] == b.current[1] && a.vdc == b.vdc) ? 1 : 0;
    same13 += (a.current[1] == c.current[1]) ? 1 : 0;
    const double x = a.current[1] - 2048.0;
    s1 += x;
    s2 += x * x;
  }
  EXPECT_EQ(same12, n);  // same seed: identical sequence
  EXPECT_LT(same13, n / 2);
  const double mean = s1 / n, sd = std::sqrt(s2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.15);
  EXPECT_NEAR(sd, std::sqrt(4.0 + 1.0 / 12.0), 0.15);  // noise plus quantisation
}

TEST(Sensors, EncoderCounts) {
  PlantConfig cfg = paper_config();
  cfg.mechanics.imposed_speed = true;
  cfg.mechanics.initial_speed = 2.0 * kPi;  // 1 rev/s
  Plant p(cfg);
  EXPECT_EQ(p.encoder_count(), 0u);
  for (int k = 0; k < 2500; ++k) p.advance({0.5, 0.5, 0.5}, true);  // 0.25 s = a quarter turn
  EXPECT_NEAR(p.truth().theta_m, 0.5 * kPi, 1e-9);
  const uint32_t c = p.encoder_count();
  EXPECT_TRUE(c == 1023u || c == 1024u) << c;  // floor(0.25 * 4096) at the boundary of a count
  p.set_imposed_speed(-2.0 * kPi);
  for (int k = 0; k < 5000; ++k) p.advance({0.5, 0.5, 0.5}, true);  // back a half turn: -0.25 rev
  EXPECT_NEAR(p.truth().theta_m, -0.5 * kPi, 1e-9);
  const uint32_t cn = p.encoder_count();
  EXPECT_TRUE(cn == 4294966272u || cn == 4294966271u) << cn;  // -1024 (or -1025) modulo 2^32
}

// ---------------------------------------------------------------------------------------- T7 --
TEST(GatesDisabled, CurrentsDecayToZeroAndStayZero) {
  for (InverterModel model : {InverterModel::averaged, InverterModel::switching}) {
    PlantConfig cfg = paper_config();
    cfg.inverter.model = model;
    cfg.mechanics.imposed_speed = true;
    cfg.integrator.rtol = 1e-10;  // compare the flux decay with the exact exponential
    cfg.integrator.atol_current = cfg.integrator.atol_flux = 1e-12;
    Plant p(cfg);
    p.set_imposed_speed(50.0);  // line back-EMF ~130 V peak, far below vdc
    p.set_state(1.0, -0.5, 0.85, 0.0, 50.0);
    double t_zero = -1.0, lam_zero = 0.0, imax_after = 0.0;
    for (int k = 0; k < 500; ++k) {
      p.advance({0.5, 0.5, 0.5}, false);
      const auto& t = p.truth();
      const double ia = std::hypot(t.i_alpha, t.i_beta);
      if (t_zero < 0.0 && ia == 0.0) {
        t_zero = t.t;
        lam_zero = std::hypot(t.lam_alpha, t.lam_beta);
      } else if (t_zero >= 0.0) {
        imax_after = std::max(imax_after, ia);
      }
    }
    ASSERT_GT(t_zero, 0.0);
    const auto& t = p.truth();
    const double lam = std::hypot(t.lam_alpha, t.lam_beta);
    const double expect = lam_zero * std::exp(-(t.t - t_zero) / cfg.motor.t_r());
    std::printf("gates off (%s): currents zero after %.3f ms, then max |i| %.1e A; flux %.6f Wb (free decay %.6f)\n",
                model == InverterModel::averaged ? "averaged" : "switching", t_zero * 1e3, imax_after, lam, expect);
    EXPECT_LT(t_zero, 5e-3);
    EXPECT_EQ(imax_after, 0.0);
    EXPECT_NEAR(lam, expect, 1e-6 * lam_zero);
  }
}

TEST(GatesDisabled, RegeneratesThroughDiodesIntoFiniteLink) {
  PlantConfig cfg = paper_config();
  cfg.inverter.dc.stiff = false;
  cfg.mechanics.imposed_speed = true;
  Plant p(cfg);
  p.set_imposed_speed(300.0);                 // line back-EMF ~ 760 V peak > vdc
  p.set_state(0.0, 0.0, 0.85, 0.0, 300.0);
  const EnergyLedger e0 = p.energy();
  double vmax = 0.0;
  for (int k = 0; k < 300; ++k) {
    p.advance({0.5, 0.5, 0.5}, false);
    vmax = std::max(vmax, p.truth().vdc);
  }
  const EnergyLedger e = p.energy();
  const double dcap = e.capacitor_stored - e0.capacitor_stored;
  std::printf("diode regeneration: vdc max %.2f V, capacitor +%.4f J, from inverter %.4f J, device loss %.4f J\n", vmax,
              dcap, -e.dc_link_out, e.device_loss);
  EXPECT_GT(vmax, cfg.inverter.dc.vdc_nominal + 5.0);
  EXPECT_NEAR(dcap, e.source_in - e.dc_link_out - e.brake_loss, 1e-4 * std::fabs(e.dc_link_out) + 1e-9);
  // machine side: electrical input (negative: generated) equals what the link received
  EXPECT_NEAR(e.electrical_in, e.dc_link_out - e.device_loss, 1e-4 * std::fabs(e.dc_link_out) + 1e-9);
}

TEST(DcLink, GeneratingMachineChargesCapacitorAndBrakeLimitsIt) {
  for (double rbrake : {0.0, 200.0}) {
    PlantConfig cfg = paper_config();
    cfg.inverter.dc.stiff = false;
    cfg.inverter.dc.brake_resistance = rbrake;
    cfg.inverter.dc.brake_on_voltage = 600.0;
    cfg.mechanics.imposed_speed = true;
    cfg.mechanics.initial_speed = 1.076 * kSyncMech;  // generating at 50 Hz
    Plant p(cfg);
    const double T = p.period();
    double th = 0.0;
    const EnergyLedger e0 = p.energy();
    double vmax = 0.0;
    for (int k = 0; k < 5000; ++k) {  // 0.5 s
      // V/f at 50 Hz with the nominal-link modulation index (the duties do not follow vdc)
      p.advance(sine_duties(th, kVp / (0.5 * cfg.inverter.dc.vdc_nominal)), true);
      th += kWs * T;
      vmax = std::max(vmax, p.truth().vdc);
    }
    const EnergyLedger e = p.energy();
    const double dcap = e.capacitor_stored - e0.capacitor_stored;
    std::printf("generating, brake %.0f ohm: vdc %.2f V (max %.2f), machine electrical in %.3f J, brake %.3f J\n", rbrake,
                p.truth().vdc, vmax, e.electrical_in, e.brake_loss);
    EXPECT_LT(e.electrical_in, 0.0);
    EXPECT_GT(vmax, cfg.inverter.dc.vdc_nominal + 20.0);
    EXPECT_NEAR(dcap, e.source_in - e.dc_link_out - e.brake_loss, 1e-4 * std::fabs(e.dc_link_out));
    EXPECT_NEAR(e.electrical_in, e.dc_link_out, 1e-4 * std::fabs(e.dc_link_out));  // averaged: lossless
    if (rbrake > 0.0) {
      EXPECT_GT(e.brake_loss, 0.0);
      EXPECT_LT(vmax, 600.0 + 5.0);
    }
  }
}
