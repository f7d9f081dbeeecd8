// The real motor's effects in the plant, each against a closed form: main-flux saturation (the
// no-load current on the curve), iron loss (the core loss at rated voltage), the energy balance
// with every loss term, the thermal model (steady rise and time constant), and a zoo motor's
// direct-on-line start and load point against its published equivalent circuit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include "config/motor_params.h"
#include "plant_sim/plant.h"
#include "plant_test_util.h"

namespace afo::plant::test {
namespace {

std::string motor_path(const char* file) { return std::string(AFO_SOURCE_DIR) + "/motors/" + file; }

// The T circuit with the core-loss resistance across the magnetising branch (r_fe = 0: none), at
// slip s, supply w [rad/s electrical], peak phase voltage v. Peak amplitude-invariant phasors.
struct LossCircuit {
  cplx i_s, e, i_r;     // stator current, air-gap voltage, rotor current [A, V]
  double pf, torque;    // [-], air-gap torque [N m]
  double iron_loss;     // 3/2 |E|^2 / R_fe [W]
  double copper_loss;   // [W]
};
LossCircuit loss_circuit(const afo::cfg::MotorParams& m, double s, double w, double v) {
  const cplx j(0.0, 1.0);
  const double r_fe = m.iron_loss ? m.iron_loss->r_fe : 0.0;
  const cplx z_s = m.rs + j * w * (m.ls - m.lm);
  cplx z_m = j * w * m.lm;
  if (r_fe > 0.0) z_m = z_m * r_fe / (z_m + r_fe);
  cplx z_par = z_m;
  if (s != 0.0) {
    const cplx z_r = m.rr / s + j * w * (m.lr - m.lm);
    z_par = z_m * z_r / (z_m + z_r);
  }
  LossCircuit c;
  c.i_s = v / (z_s + z_par);
  c.e = v - z_s * c.i_s;
  c.i_r = s != 0.0 ? -c.e / (m.rr / s + j * w * (m.lr - m.lm)) : cplx(0.0);
  c.pf = std::cos(std::arg(z_s + z_par));
  c.torque = s != 0.0 ? 1.5 * std::norm(c.i_r) * m.rr / s * m.pole_pairs / w : 0.0;
  c.iron_loss = r_fe > 0.0 ? 1.5 * std::norm(c.e) / r_fe : 0.0;
  c.copper_loss = 1.5 * (m.rs * std::norm(c.i_s) + m.rr * std::norm(c.i_r));
  return c;
}

// Amplitude and phase (against the supply) of the stator current over whole supply cycles.
struct Measured {
  double i_amp = 0.0, pf = 0.0, torque = 0.0, omega_m = 0.0;
};
Measured measure_sine(Plant& p, double w, double v, int cycles, double dt, double start = 0.0) {
  const int n = static_cast<int>(std::lround(cycles * 2.0 * kPi / w / dt));
  cplx s_vi = 0.0;
  double i2 = 0.0, torque = 0.0, omega = 0.0;
  for (int k = 0; k < n; ++k) {
    p.advance_sine(dt);
    const PlantTruth& x = p.truth();
    const cplx i(x.i_alpha, x.i_beta);
    const cplx u = v * std::exp(cplx(0.0, w * (x.t - start)));
    s_vi += u * std::conj(i);
    i2 += std::norm(i);
    torque += x.torque_e;
    omega += x.omega_m;
  }
  Measured m;
  m.i_amp = std::sqrt(i2 / n);
  m.pf = std::cos(std::arg(s_vi));
  m.torque = torque / n;
  m.omega_m = omega / n;
  return m;
}

PlantConfig sine_config(const afo::cfg::MotorParams& motor, double v_ll, double f) {
  PlantConfig c;
  c.motor = motor;
  c.sine_supply.voltage_ll_rms = v_ll;
  c.sine_supply.frequency = f;
  return c;
}

// --- main-flux saturation --------------------------------------------------------------------

// At no load (synchronous speed, i_r = 0) with the curve, |V| = |I| |Rs + j w (Lls + psi_m(I)/I)|:
// the circuit's current, by bisection.
double saturated_no_load_current(const afo::cfg::MotorParams& m, double w, double v) {
  double lo = 0.0, hi = 10.0 * v / (w * (m.ls - m.lm));
  for (int it = 0; it < 200; ++it) {
    const double i = 0.5 * (lo + hi);
    const double x = w * (m.ls - m.lm + m.psi_m(i) / i);
    (i * std::hypot(m.rs, x) < v ? lo : hi) = i;
  }
  return 0.5 * (lo + hi);
}

// The no-load current at rated voltage, by the given integrator (CVODE rtol 1e-9, or the exact
// method's linearised step with its defaults).
void expect_no_load_current_on_the_curve(Integrator method) {
  const afo::cfg::MotorParams motor = afo::cfg::load_motor_file(motor_path("motulator_2p2kw.toml"));
  ASSERT_TRUE(motor.saturation);
  const double f = motor.rated_frequency, w = 2.0 * kPi * f;
  const double v = std::sqrt(2.0 / 3.0) * motor.rated_voltage_ll_rms;
  PlantConfig cfg = sine_config(motor, motor.rated_voltage_ll_rms, f);
  cfg.integrator.method = method;
  if (method == Integrator::cvode) {
    cfg.integrator.rtol = 1e-9;
    cfg.integrator.atol_current = cfg.integrator.atol_flux = 1e-10;
  }
  Plant p(cfg);
  // Start on the circuit's no-load point (i_s along the supply lagging by the circuit's angle),
  // the speed held synchronous: only the small transient of the start remains.
  const double i0 = saturated_no_load_current(motor, w, v);
  const cplx z = motor.rs + cplx(0.0, w * (motor.ls - motor.lm + motor.psi_m(i0) / i0));
  const cplx is0 = v / z, lam0 = motor.psi_m(i0) * is0 / i0;
  p.set_state(is0.real(), is0.imag(), lam0.real(), lam0.imag(), w / motor.pole_pairs);
  p.set_imposed_speed(w / motor.pole_pairs);
  const double dt = 1e-4;
  for (int k = 0; k < 5000; ++k) p.advance_sine(dt);  // 0.5 s
  // The magnetising flux the circuit gives at the measured current: E = V - (Rs + j w Lls) I,
  // psi_m = |E| / w; the curve's current there.
  const PlantTruth& x = p.truth();
  const cplx i(x.i_alpha, x.i_beta), u = v * std::exp(cplx(0.0, w * x.t));
  const cplx e = u - (motor.rs + cplx(0.0, w * (motor.ls - motor.lm))) * i;
  const double psi_m = std::abs(e) / w, i_curve = motor.i_m(psi_m), i_meas = std::abs(i);
  // The linear machine of the curve's unsaturated inductance (the leakages unchanged).
  afo::cfg::MotorParams linear = motor;
  linear.saturation.reset();
  linear.lm = motor.lm_static(0.0);
  linear.ls = motor.ls - motor.lm + linear.lm;
  linear.lr = motor.lr - motor.lm + linear.lm;
  const double i_linear = std::abs(equivalent_circuit(linear, 0.0, w, v).i_s);
  std::printf("%s: no load, rated voltage: |i| %.6f A peak, curve i_m(psi_m = %.6f Wb) %.6f A (%+.2e), circuit %.6f A; "
              "unsaturated lm %.6f H: %.6f A\n",
              method == Integrator::cvode ? "CVODE" : "exact", i_meas, psi_m, i_curve, i_meas / i_curve - 1.0, i0,
              linear.lm, i_linear);
  EXPECT_LT(rel(i_meas, i_curve), 0.01);
  EXPECT_LT(rel(i_meas, i0), 1e-4);
  EXPECT_GT(i_meas, 1.2 * i_linear);  // saturated: more current than the unsaturated lm draws
  if (method == Integrator::exact) {
    EXPECT_EQ(p.stats().cvode_segments, 0u) << "the fast path carried the run";
  }
}

TEST(Saturation, NoLoadCurrentFollowsTheCurve) { expect_no_load_current_on_the_curve(Integrator::cvode); }
TEST(Saturation, NoLoadCurrentFollowsTheCurveOnTheFastPath) { expect_no_load_current_on_the_curve(Integrator::exact); }

// Gates off on a spinning saturated machine: the legs float through the diodes with the 2x2
// transient inductance (a leg's current held at zero by its terminal potential), the currents
// reach zero and stay there, and the rotor flux then decays by p lam = -Rr i_r + j w_r lam with
// i_s = 0: |lam| = Llr i_r + psi_m(i_r), integrated here by RK4 as a scalar.
TEST(Saturation, GatesOffCurrentsVanishAndFluxDecaysOnTheCurve) {
  const afo::cfg::MotorParams motor = afo::cfg::load_motor_file(motor_path("motulator_2p2kw.toml"));
  PlantConfig cfg;
  cfg.motor = motor;
  cfg.inverter.model = InverterModel::switching;
  cfg.integrator.rtol = 1e-10;
  cfg.integrator.atol_current = cfg.integrator.atol_flux = 1e-12;
  Plant p(cfg);
  p.set_imposed_speed(50.0);  // back-EMF well below the link
  p.set_state(3.0, -1.0, 0.9, 0.0, 50.0);
  double t_zero = -1.0, lam_zero = 0.0, imax_after = 0.0;
  for (int k = 0; k < 1000; ++k) {
    p.advance({0.5, 0.5, 0.5}, false);
    const PlantTruth& x = p.truth();
    const double ia = std::hypot(x.i_alpha, x.i_beta);
    if (t_zero < 0.0 && ia == 0.0) {
      t_zero = x.t;
      lam_zero = std::hypot(x.lam_alpha, x.lam_beta);
    } else if (t_zero >= 0.0) {
      imax_after = std::max(imax_after, ia);
    }
  }
  ASSERT_GT(t_zero, 0.0);
  const double llr = motor.lr - motor.lm;
  const auto rotor_current = [&](double lam) {  // Llr i + psi_m(i) = lam, by bisection
    double lo = 0.0, hi = lam / llr;
    for (int it = 0; it < 200; ++it) {
      const double i = 0.5 * (lo + hi);
      (llr * i + motor.psi_m(i) < lam ? lo : hi) = i;
    }
    return 0.5 * (lo + hi);
  };
  double lam = lam_zero;
  const int n = 2000;
  const double h = (p.time() - t_zero) / n;
  for (int k = 0; k < n; ++k) {
    const auto f = [&](double l) { return -motor.rr * rotor_current(l); };
    const double k1 = f(lam), k2 = f(lam + 0.5 * h * k1), k3 = f(lam + 0.5 * h * k2), k4 = f(lam + h * k3);
    lam += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  const double lam_plant = std::hypot(p.truth().lam_alpha, p.truth().lam_beta);
  std::printf("gates off, saturated: currents zero after %.3f ms, then max |i| %.1e A; flux %.10f Wb (curve decay %.10f)\n",
              t_zero * 1e3, imax_after, lam_plant, lam);
  EXPECT_LT(t_zero, 10e-3);
  EXPECT_EQ(imax_after, 0.0);
  EXPECT_NEAR(lam_plant, lam, 1e-6 * lam_zero);
}

// --- iron loss -------------------------------------------------------------------------------

TEST(IronLoss, CoreLossAtRatedVoltageIsTheGivenFigure) {
  const afo::cfg::MotorParams motor = afo::cfg::load_motor_file(motor_path("chapman_75kw.toml"));
  ASSERT_TRUE(motor.iron_loss);
  const double f = 50.0, w = 2.0 * kPi * f, v = std::sqrt(2.0 / 3.0) * 440.0;  // the file's loss figure: 1100 W at 440 V
  PlantConfig cfg = sine_config(motor, 440.0, f);
  cfg.integrator.energy_ledger = true;
  Plant p(cfg);
  const LossCircuit c = loss_circuit(motor, 0.0, w, v);
  const cplx psi_m = c.e / cplx(0.0, w);
  p.set_state(c.i_s.real(), c.i_s.imag(), psi_m.real(), psi_m.imag(), w / motor.pole_pairs);
  p.set_magnetising_flux(psi_m.real(), psi_m.imag());
  p.set_imposed_speed(w / motor.pole_pairs);
  const double dt = 1e-4;
  for (int k = 0; k < 200; ++k) p.advance_sine(dt);  // 20 ms
  const double e0 = p.energy().iron_loss;
  for (int k = 0; k < 1000; ++k) p.advance_sine(dt);  // 5 supply cycles
  const double loss = (p.energy().iron_loss - e0) / 0.1;
  std::printf("core loss at 440 V, 50 Hz, no load: %.3f W (file 1100 W, circuit %.3f W), r_fe %.3f ohm\n", loss,
              c.iron_loss, motor.iron_loss->r_fe);
  EXPECT_LT(rel(loss, 1100.0), 0.01);
  EXPECT_LT(rel(loss, c.iron_loss), 1e-3);
}

// --- energy balance --------------------------------------------------------------------------

// Input energy against copper, iron, friction and windage, load work, stored magnetic and kinetic
// energy, over a direct-on-line start.
void expect_energy_balance(const afo::cfg::MotorParams& motor, double v_ll, double f, double duration,
                           const char* what) {
  PlantConfig cfg = sine_config(motor, v_ll, f);
  cfg.integrator.energy_ledger = true;
  cfg.integrator.rtol = 1e-9;
  cfg.integrator.atol_current = cfg.integrator.atol_flux = 1e-9;
  LoadTerm l;
  l.kind = LoadTerm::Kind::passive;
  l.torque = 0.2 * motor.rated_torque;
  l.speed_band = 1.0;
  cfg.mechanics.load.push_back(l);
  Plant p(cfg);
  const double dt = 1e-4;
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < n; ++k) p.advance_sine(dt);
  const EnergyLedger e = p.energy();
  const double out = e.copper_loss + e.iron_loss + e.friction_loss + e.load_work + e.magnetic_stored + e.kinetic_stored;
  const double electrical = e.copper_loss + e.iron_loss + e.mechanical_out + e.magnetic_stored;
  std::printf("%s, %.2f s: input %.4f J; copper %.4f, iron %.4f, friction %.4f, load %.4f, magnetic %.4f, kinetic "
              "%.4f J; residual %.2e (electrical side %.2e)\n",
              what, duration, e.electrical_in, e.copper_loss, e.iron_loss, e.friction_loss, e.load_work,
              e.magnetic_stored, e.kinetic_stored, (e.electrical_in - out) / e.electrical_in,
              (e.electrical_in - electrical) / e.electrical_in);
  EXPECT_LT(std::fabs(e.electrical_in - out), 1e-4 * e.electrical_in) << what;
  EXPECT_LT(std::fabs(e.electrical_in - electrical), 1e-4 * e.electrical_in) << what;
  EXPECT_GT(e.friction_loss, 0.0);
}

TEST(EnergyBalance, IronLossFrictionWindageAndSaturation) {
  afo::cfg::MotorParams motor = afo::cfg::load_motor_file(motor_path("modelica_18p5kw.toml"));
  ASSERT_TRUE(motor.iron_loss && motor.friction);
  motor.friction->coulomb = 2.0;
  // A saturation curve on the same machine (static Lm at 1 Wb about the file's lm), so that the
  // stored magnetic energy is the curve's integral.
  motor.saturation = afo::cfg::MagnetisingCurve::inverse_power(1.4 * motor.lm, 0.75, 4.0);
  expect_energy_balance(motor, 400.0, 50.0, 0.3, "18.5 kW, iron loss, saturation, Coulomb, windage");
}

TEST(EnergyBalance, SaturationWithoutIronLoss) {
  afo::cfg::MotorParams motor = afo::cfg::load_motor_file(motor_path("motulator_2p2kw.toml"));
  ASSERT_TRUE(motor.saturation && !motor.iron_loss);
  afo::cfg::Friction fr;
  fr.coulomb = 0.1;
  fr.windage = 0.3;
  fr.windage_speed = 150.0;
  motor.friction = fr;
  motor.viscous_friction = 1e-3;
  expect_energy_balance(motor, 400.0, 50.0, 0.3, "2.2 kW, saturation, friction");
}

// --- thermal model ---------------------------------------------------------------------------

afo::cfg::MotorParams thermal_motor(double alpha) {
  afo::cfg::MotorParams m = afo::cfg::paper_motor();
  afo::cfg::Thermal th;
  th.stator_reference_temperature = th.rotor_reference_temperature = 20.0;
  th.stator_temperature_coefficient = th.rotor_temperature_coefficient = alpha;
  th.ambient_temperature = 40.0;
  th.thermal_resistance = 0.5;      // [K/W]
  th.thermal_capacitance = 0.4;     // [J/K]: tau = 0.2 s, a short run
  m.thermal = th;
  return m;
}

TEST(Thermal, TimeConstantAndSteadyRise) {
  // A negligible temperature coefficient keeps the copper loss constant, so the rise follows the
  // closed form R P (1 - e^{-t/tau}) of the first-order model.
  const afo::cfg::MotorParams motor = thermal_motor(1e-7);
  const double slip = 0.076, w = kWs, omega_m = (1.0 - slip) * w / motor.pole_pairs;
  PlantConfig cfg = sine_config(motor, 380.0, 50.0);
  cfg.temperature.initial_given = true;
  cfg.temperature.initial_temperature = 40.0;  // at ambient
  Plant p(cfg);
  const LossCircuit c = loss_circuit(motor, slip, w, kVp);
  const cplx lam = (motor.lm * c.i_s + motor.lr * c.i_r);  // rotor flux linkage of the circuit
  p.set_state(c.i_s.real(), c.i_s.imag(), lam.real(), lam.imag(), omega_m);
  p.set_imposed_speed(omega_m);
  const double dt = 1e-4, tau = 0.2, r_th = 0.5;
  double worst = 0.0;
  for (int k = 1; k <= 8000; ++k) {  // 4 tau
    p.advance_sine(dt);
    if (k % 2000 == 0) {
      const double t = k * dt, rise = p.truth().temperature_stator - 40.0;
      const double expected = r_th * c.copper_loss * (1.0 - std::exp(-t / tau));
      std::printf("t = %.1f s: rise %.6f K, closed form %.6f K\n", t, rise, expected);
      worst = std::max(worst, std::fabs(rise - expected) / (r_th * c.copper_loss));
    }
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(Thermal, SteadyRiseWithCopperCoefficient) {
  // Copper and aluminium coefficients: the steady rise is the fixed point theta = R_th P_cu(T),
  // P_cu from the circuit at the resistances of T (closed form, solved by iteration), and the
  // plant's resistances are the motor file's at that temperature.
  const afo::cfg::MotorParams motor = thermal_motor(0.00393);
  const double slip = 0.076, w = kWs, omega_m = (1.0 - slip) * w / motor.pole_pairs;
  PlantConfig cfg = sine_config(motor, 380.0, 50.0);
  Plant p(cfg);  // starts at the ambient
  p.set_imposed_speed(omega_m);
  for (int k = 0; k < 20000; ++k) p.advance_sine(1e-4);  // 10 tau
  double t_ss = 40.0;
  for (int it = 0; it < 100; ++it) {
    afo::cfg::MotorParams hot = motor;
    hot.rs = motor.rs_at(t_ss);
    hot.rr = motor.rr_at(t_ss);
    t_ss = 40.0 + 0.5 * loss_circuit(hot, slip, w, kVp).copper_loss;
  }
  const PlantTruth& x = p.truth();
  std::printf("steady winding temperature %.4f C (closed form %.4f C); Rs %.4f ohm (%.4f), Rr %.4f ohm (%.4f)\n",
              x.temperature_stator, t_ss, x.rs, motor.rs_at(t_ss), x.rr, motor.rr_at(t_ss));
  EXPECT_NEAR(x.temperature_stator, t_ss, 1e-3 * (t_ss - 40.0));
  EXPECT_LT(rel(x.rs, motor.rs_at(t_ss)), 1e-5);
  EXPECT_LT(rel(x.rr, motor.rr_at(t_ss)), 1e-5);
  EXPECT_GT(t_ss - 40.0, 10.0);
}

TEST(Thermal, ScriptedProfileSetsTheResistances) {
  const afo::cfg::MotorParams motor = thermal_motor(0.00393);
  const double slip = 0.076, w = kWs, omega_m = (1.0 - slip) * w / motor.pole_pairs;
  PlantConfig cfg = sine_config(motor, 380.0, 50.0);
  cfg.motor.thermal->thermal_resistance.reset();
  cfg.motor.thermal->thermal_capacitance.reset();
  cfg.temperature.profile_time = {0.0, 1.0};
  cfg.temperature.profile_stator = {20.0, 120.0};
  cfg.temperature.profile_rotor = {20.0, 140.0};
  Plant p(cfg);
  p.set_imposed_speed(omega_m);
  for (int k = 0; k < 15000; ++k) p.advance_sine(1e-4);  // held at 120 / 140 C after 1 s
  afo::cfg::MotorParams hot = motor;
  hot.rs = motor.rs_at(120.0);
  hot.rr = motor.rr_at(140.0);
  const Measured m = measure_sine(p, w, kVp, 5, 1e-4);
  const LossCircuit c = loss_circuit(hot, slip, w, kVp);
  std::printf("profile at 120 / 140 C: Rs %.4f ohm, Rr %.4f ohm; |i| %.6f A, circuit %.6f A; torque %.6f N m (%.6f)\n",
              p.truth().rs, p.truth().rr, m.i_amp, std::abs(c.i_s), m.torque, c.torque);
  EXPECT_LT(rel(p.truth().rs, hot.rs), 1e-12);
  EXPECT_LT(rel(p.truth().rr, hot.rr), 1e-12);
  EXPECT_LT(rel(m.i_amp, std::abs(c.i_s)), 2e-4);
  EXPECT_LT(rel(m.torque, c.torque), 2e-4);
}

// --- friction and windage -------------------------------------------------------------------

// At no load the steady air-gap torque is the motor's own friction: Coulomb (tanh(w/band) = 1 at
// speed) + viscous + fan law, T_c + B w + T_w (w / w_n)^2.
TEST(Friction, NoLoadTorqueIsCoulombViscousAndWindage) {
  afo::cfg::MotorParams motor = afo::cfg::load_motor_file(motor_path("fitzgerald_7p5kw.toml"));
  ASSERT_TRUE(motor.friction);
  motor.friction->coulomb = 1.5;
  motor.viscous_friction = 0.01;
  const double f = 60.0, w = 2.0 * kPi * f, v = std::sqrt(2.0 / 3.0) * 220.0;
  Plant p(sine_config(motor, 220.0, f));
  for (int k = 0; k < 15000; ++k) p.advance_sine(1e-4);  // 1.5 s
  const Measured m = measure_sine(p, w, v, 12, 1e-4);
  const double x = m.omega_m / motor.friction->windage_speed;
  const double expected = 1.5 + 0.01 * m.omega_m + motor.friction->windage * x * x;
  std::printf("no load at %.4f rad/s: torque %.6f N m; Coulomb 1.5 + viscous %.6f + windage %.6f = %.6f N m\n",
              m.omega_m, m.torque, 0.01 * m.omega_m, motor.friction->windage * x * x, expected);
  EXPECT_LT(rel(m.torque, expected), 1e-4);
}

// --- a zoo motor on the line -----------------------------------------------------------------

// Fitzgerald, Kingsley, Umans, Example 6.2: 7.5 kW, 220 V, 60 Hz, 6 poles; at 2 % slip the book
// finds 18.8 A, power factor 0.845 lagging, 5.63 kW internal mechanical power (45.7 N m air-gap
// torque at 1176 r/min), with 403 W of friction, windage and core loss taken as constant.
TEST(DirectOnLine, ZooMotorStartsAndSettlesOnItsEquivalentCircuit) {
  const afo::cfg::MotorParams motor = afo::cfg::load_motor_file(motor_path("fitzgerald_7p5kw.toml"));
  ASSERT_TRUE(motor.friction);
  const double f = 60.0, w = 2.0 * kPi * f, v = std::sqrt(2.0 / 3.0) * 220.0, slip = 0.02;
  const double omega_load = (1.0 - slip) * w / motor.pole_pairs;
  const LossCircuit c = loss_circuit(motor, slip, w, v);
  // The shaft load that leaves the rotor at 2 % slip: the air-gap torque less friction and windage.
  PlantConfig cfg = sine_config(motor, 220.0, f);
  cfg.sine_supply.start = 0.01;
  LoadTerm l;
  l.kind = LoadTerm::Kind::constant;
  l.torque = c.torque - motor.friction_torque(omega_load);
  cfg.mechanics.load.push_back(l);
  Plant p(cfg);
  const double dt = 1e-4;
  double t_up = -1.0;
  for (int k = 0; k < 20000; ++k) {  // 2 s
    p.advance_sine(dt);
    if (t_up < 0.0 && p.truth().omega_m > 0.95 * omega_load) t_up = p.time();
  }
  const Measured m = measure_sine(p, w, v, 12, dt, cfg.sine_supply.start);
  const double s_meas = 1.0 - m.omega_m * motor.pole_pairs / w;
  const LossCircuit cm = loss_circuit(motor, s_meas, w, v);
  std::printf("DOL 7.5 kW: 95 %% of the load speed at %.3f s; slip %.6f (2 %%), |I| %.4f A rms (circuit %.4f, book 18.8), "
              "pf %.5f (%.5f, book 0.845), torque %.4f N m (%.4f, book 45.7), shaft load %.4f N m\n",
              t_up, s_meas, m.i_amp / std::sqrt(2.0), std::abs(cm.i_s) / std::sqrt(2.0), m.pf, cm.pf, m.torque,
              cm.torque, l.torque);
  EXPECT_GT(t_up, 0.01);
  EXPECT_LT(t_up, 1.5);
  EXPECT_NEAR(s_meas, slip, 1e-4);
  EXPECT_LT(rel(m.i_amp, std::abs(cm.i_s)), 1e-3);
  EXPECT_LT(std::fabs(m.pf - cm.pf), 1e-3);
  EXPECT_LT(rel(m.torque, cm.torque), 1e-3);
  // The book's rounded figures.
  EXPECT_LT(rel(m.i_amp / std::sqrt(2.0), 18.8), 0.01);
  EXPECT_LT(std::fabs(m.pf - 0.845), 0.005);
  EXPECT_LT(rel(m.torque, 45.7), 0.01);
}

}  // namespace
}  // namespace afo::plant::test
