#include "exact_integrator.h"

#include <algorithm>
#include <cmath>

#include "linear_segment.h"
#include "phases.h"

namespace afo::plant {
namespace {

constexpr int kZ = Machine::kElectricalStates;

// True when c i_k(tau) > 0 on the whole interval is certain from the series of z (row 0 is the
// stator current): by the first-order bound, else by the quadratic's minimum against the bound of
// the higher-order terms.
bool keeps_sign(const TaylorSolution<kZ>& z, int k, int c) {
  const cplx& i0 = z.coefficient(0)[0];
  const double margin = c * phase_component(k, i0.real(), i0.imag());
  if (margin > z.variation()[0]) return true;  // |i_k(tau) - i_k(0)| <= |i(tau) - i(0)|
  const double h = z.length();
  const int n = z.terms();
  double p[TaylorSolution<kZ>::kMaxTerms] = {};
  for (int j = 0; j < n; ++j) {
    const cplx& i = z.coefficient(j)[0];
    p[j] = c * phase_component(k, i.real(), i.imag());
  }
  if (!(p[0] > 0.0)) return false;
  double tail1 = 0.0, tail3 = 0.0, hj = h;
  for (int j = 1; j < n; ++j, hj *= h) {
    tail1 += std::fabs(p[j]) * hj;
    if (j >= 3) tail3 += std::fabs(p[j]) * hj;
  }
  if (p[0] > tail1) return true;
  const double p1 = n > 1 ? p[1] : 0.0, p2 = n > 2 ? p[2] : 0.0;
  double q_min = std::min(p[0], p[0] + (p1 + p2 * h) * h);
  if (p2 > 0.0) {
    const double vertex = -p1 / (2.0 * p2);
    if (vertex > 0.0 && vertex < h) q_min = std::min(q_min, p[0] + (p1 + p2 * vertex) * vertex);
  }
  return q_min > tail3;
}

}  // namespace

IntegratorConfig exact_fallback_settings(const IntegratorConfig& configured, const Machine& machine) {
  IntegratorConfig c = configured;
  if (machine.ideal()) return c;
  c.rtol = std::min(c.rtol, 1e-9);
  c.atol_current = std::min(c.atol_current, 1e-10);
  c.atol_flux = std::min(c.atol_flux, 1e-10);
  return c;
}

bool ExactIntegrator::linear_circuit(double v0[2], double& r_series) const {
  if (system_.sine) {
    r_series = 0.0;
    return true;
  }
  return system_.dc_link.stiff() && system_.inverter.linear_voltage(system_.y[kVdc], v0, r_series);
}

bool ExactIntegrator::step(double tb, const double v0[2], double r_series) {
  if (!system_.machine.linear()) return step_linearised(tb, v0, r_series);
  PlantSystem& s = system_;
  const Machine& machine = s.machine;
  const Mechanics& mechanics = s.mechanics;
  double* y = s.y;
  const double t = s.t;

  // p z = A z + b e^{s tau}, eqs. (1s), (2s) (docs/equations.md section 2): the stator voltage
  // over the interval as the input.
  LinearSystem<kZ> sys;
  cplx z0[kZ];
  machine.electrical_state(y, z0);
  if (s.sine) {
    sys.b[0] = machine.voltage_gain() * s.sine_supply.voltage_vector(t, s.segment_mid);
    sys.s = cplx(0.0, s.sine_supply.omega());
  } else {
    sys.b[0] = machine.voltage_gain() * cplx(v0[0], v0[1]);
  }
  for (int r = 1; r < kZ; ++r) sys.b[r] = 0.0;

  // The interval: the rest of the segment, or the part of it the series covers.
  const double omega0 = y[kOmegaM];
  machine.electrical_matrix(machine.pole_pairs() * omega0, machine.rs_at(t, s.segment_mid) + r_series, sys.a);
  const double rest = tb - t;
  const double pieces = std::ceil(rest * row_sum_norm(sys) / kMaxNormStep);
  const double h = pieces > 1.0 ? rest / pieces : rest;
  const double rs = machine.rs_at(t + 0.5 * h, s.segment_mid) + r_series;  // Rs(t) frozen at the midpoint
  machine.electrical_matrix(machine.pole_pairs() * omega0, rs, sys.a);

  // The rotor speed over the interval: omega(tau) = omega0 + g0 tau + g0' tau^2 / 2 from the
  // torque (3) and its rate at the start (the load torque's rate neglected against the
  // electrical torque's), taken into A as its least-squares line over [0, h],
  // omega0 - g0' h^2/12 + (g0 + g0' h/2) tau: the mean and the slope are right, the error is of
  // the order of g0' h^3 (plant_sim/README.md, "Integrator").
  const double g0 = mechanics.speed_derivative(machine.torque(z0), mechanics.load_torque(t, omega0, s.segment_mid), omega0);
  if (!mechanics.held()) {
    cplx dz[kZ];  // p z at the start, (1s), (2s)
    for (int r = 0; r < kZ; ++r) {
      dz[r] = sys.b[r];
      for (int c = 0; c < kZ; ++c) dz[r] += mul(sys.a[r][c], z0[c]);
    }
    const double g0_rate = mechanics.speed_derivative(machine.torque_rate(z0, dz), 0.0, g0);
    const double p = machine.pole_pairs();
    machine.electrical_matrix(p * (omega0 - g0_rate * h * h / 12.0), rs, sys.a);
    machine.speed_derivative_of_matrix(sys.a_rate);
    const double omega_r_rate = p * (g0 + 0.5 * g0_rate * h);  // [rad/s^2 electrical]
    for (int r = 0; r < kZ; ++r)
      for (int c = 0; c < kZ; ++c) sys.a_rate[r][c] *= omega_r_rate;
    sys.varying = true;
  }

  TaylorSolution<kZ> z;
  z.build(sys, z0, h);
  if (!s.sine)
    for (int k = 0; k < 3; ++k)
      if (s.inverter.sign_sensitive(k) && !keeps_sign(z, k, s.inverter.cond()[k])) return false;

  // Mechanics, J d omega_m/dt = T_e - T_L - B omega_m (3): Simpson's rule with the torque of the
  // exact solution at the start, middle and end, the load at the speeds predicted for them.
  const double omega_mid = omega0 + 0.5 * h * g0;
  const double g_mid = mechanics.speed_derivative(
      machine.torque(z.mid()), mechanics.load_torque(t + 0.5 * h, omega_mid, s.segment_mid), omega_mid);
  const double omega_end = omega0 + h * g_mid;
  const double g_end = mechanics.speed_derivative(
      machine.torque(z.end()), mechanics.load_torque(t + h, omega_end, s.segment_mid), omega_end);
  const double omega1 = omega0 + h / 6.0 * (g0 + 4.0 * g_mid + g_end);
  const double omega_half = 0.5 * (omega0 + omega1) + h / 8.0 * (g0 - g_end);  // cubic Hermite midpoint
  y[kThetaM] += h / 6.0 * (omega0 + 4.0 * omega_half + omega1);
  y[kOmegaM] = omega1;

  // Electrical state; period averages of v and i.
  machine.set_electrical_state(z.end(), y);
  const cplx v_int = z.input_integral()[0] * machine.l_sigma() - r_series * z.integral();
  y[kQVAlpha] += v_int.real();
  y[kQVBeta] += v_int.imag();
  y[kQIAlpha] += z.integral().real();
  y[kQIBeta] += z.integral().imag();
  s.t = pieces > 1.0 ? t + h : tb;
  return true;
}

bool ExactIntegrator::try_segment(double tb) {
  PlantSystem& s = system_;
  const double t0 = s.t;
  double y0[kStateSize];  // psi_m (iron-loss form) follows the ledger in the layout
  std::copy(s.y, s.y + kStateSize, y0);
  uint64_t steps = 0;
  while (tb - s.t > 1e-13) {
    double v0[2] = {0.0, 0.0}, r_series = 0.0;
    if (!linear_circuit(v0, r_series) || !step(tb, v0, r_series)) {
      s.t = t0;
      std::copy(y0, y0 + kStateSize, s.y);
      return false;
    }
    ++steps;
  }
  s.t = tb;
  stats_.solver_steps += steps;
  return true;
}

void ExactIntegrator::integrate_segment(double tb, bool reuse_first_step) {
  double& t = system_.t;
  while (tb - t > 1e-13) {
    double v0[2] = {0.0, 0.0}, r_series = 0.0;
    if (!linear_circuit(v0, r_series) || !step(tb, v0, r_series)) {
      ++stats_.cvode_segments;
      fallback_.integrate_segment(tb, reuse_first_step);
      return;
    }
    ++stats_.solver_steps;
  }
  t = tb;
}

}  // namespace afo::plant

