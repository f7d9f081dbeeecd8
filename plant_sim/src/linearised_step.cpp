// The exact method's step for the machine's saturated and iron-loss forms (machine.h): the
// electrical equations at the interval's mean rotor speed, linearised at the interval's start,
// advanced by the exponential of the linearisation (the exponential Rosenbrock-Euler method):
//
//   x(tau) = x0 + tau phi1(tau J) f(x0),   phi1(z) = (e^z - 1) / z,
//
// with x = [i_s; lam] (saturated) or [i_s; lam; psi_m] (iron loss), f the right-hand side of
// (1s), (2s) in the form's variables (plant_sim/README.md, "Model") and J = df/dx. The iron-loss
// form without a curve is linear, so the step is its exact solution at that speed for any length,
// stiff mode included; with a curve the local error is of third order in the change of psi_m,
// which the step control bounds (kMaxFluxStep).
#include <algorithm>
#include <cmath>
#include <complex>

#include "exact_integrator.h"
#include "matrix_exponential.h"
#include "phases.h"

namespace afo::plant {
namespace {

// Largest change of the magnetising flux vector per piece of a saturating machine [Wb]: the
// linearisation's error grows with the cube of it.
constexpr double kMaxFluxStep = 5e-3;
// Largest change of the rotor speed per piece [rad/s electrical]: the speed's variation enters
// the linearisation at the start's state, and its product with the change of the rotor flux,
// neglected, is systematic and integrated by the slow flux mode (chapman_75kw against CVODE rtol
// 1e-9, averaged: 2.8e-4 A at 0.1 rad/s, 2.1e-5 A at 0.01; switching with dead time: 1.2e-4 A at
// 0.01, 3.7e-5 A at 0.003).
constexpr double kMaxSpeedStep = 0.003;
// Samples of the solution per piece, an even number: the midpoint and the end for Simpson's rule
// on the torque's nonlinear remainder, 8 where a sign-sensitive leg's current must be shown to
// keep its sign.
constexpr int kPlainSamples = 2;
constexpr int kSignSamples = 8;
constexpr int kMaxSamples = kSignSamples;

constexpr int kElectricalIndex[6] = {kIAlpha, kIBeta, kLamAlpha, kLamBeta, kPsiMAlpha, kPsiMBeta};

// The electrical right-hand side in the form's variables at state x (full layout: the speed in
// x[kOmegaM]), series resistance rs, stator voltage v.
void electrical_rhs(const Machine& machine, const double* x, double rs, const double v[2], int n, double* f) {
  double free[2], gain[2];
  machine.free_current_derivative(x, rs, free);
  machine.stator_inductance(x).gain(v, gain);
  f[0] = free[0] + gain[0];
  f[1] = free[1] + gain[1];
  machine.flux_derivative(x, f + 2);
  if (n > 4) machine.magnetising_derivative(x, f + 4);
}

}  // namespace

bool ExactIntegrator::step_linearised(double tb, const double v0[2], double r_series) {
  PlantSystem& s = system_;
  const Machine& machine = s.machine;
  const Mechanics& mechanics = s.mechanics;
  double* y = s.y;
  const double t = s.t;
  const int n = machine.form() == Machine::Form::iron_loss ? 6 : 4;
  const bool sine = s.sine;

  double x[kStateSize];
  std::copy(y, y + kStateSize, x);
  double v[2] = {v0[0], v0[1]};
  if (sine) {
    const std::complex<double> u = s.sine_supply.voltage_vector(t, s.segment_mid);
    v[0] = u.real();
    v[1] = u.imag();
  }
  const double omega0 = y[kOmegaM];
  double rs = machine.rs_at(t, s.segment_mid) + r_series;
  double f0[6];
  electrical_rhs(machine, x, rs, v, n, f0);

  // The interval: the rest of the segment, shorter on a saturating machine where the flux moves
  // more than kMaxFluxStep (p psi_m is bounded by |p lam| + Llr |p i_s|... taken as |p w| Llr with
  // w = i_s + lam / Llr for the saturated form, p psi_m itself with iron loss).
  const double rest = tb - t;
  const double g0 = mechanics.speed_derivative(machine.torque(y), mechanics.load_torque(t, omega0, s.segment_mid), omega0);
  double pieces = std::max(1.0, std::ceil(rest * std::fabs(machine.pole_pairs() * g0) / kMaxSpeedStep));
  double h = rest / pieces;
  if (machine.saturates()) {
    const double rate = n > 4 ? std::hypot(f0[4], f0[5])
                              : std::hypot(machine.llr() * f0[0] + f0[2], machine.llr() * f0[1] + f0[3]);
    pieces = std::max(pieces, std::ceil(rest * rate / kMaxFluxStep));
    h = rest / pieces;
  }
  rs = machine.rs_at(t + 0.5 * h, s.segment_mid) + r_series;  // Rs(t) frozen at the midpoint

  // The rotor speed over the piece, omega0 + g0 tau + g0' tau^2 / 2 from the torque (3) and its
  // rate at the start (the rate by a central difference along p x), as its least-squares line
  // omega_bar + omega_slope (tau - h/2): omega_bar = omega0 + g0 h/2 + g0' h^2/6, omega_slope = g0 + g0' h/2.
  double omega_bar = omega0, omega_slope = 0.0;
  if (!mechanics.held()) {
    double g0_rate = 0.0;
    double xp[kStateSize], xm[kStateSize];
    std::copy(y, y + kStateSize, xp);
    std::copy(y, y + kStateSize, xm);
    double fscale = 0.0, xscale = 0.0;
    for (int r = 0; r < n; ++r) {
      fscale = std::max(fscale, std::fabs(f0[r]));
      xscale = std::max(xscale, std::fabs(y[kElectricalIndex[r]]));
    }
    if (fscale > 0.0) {
      const double eps = 1e-6 * std::max(xscale, 1e-3) / fscale;
      for (int r = 0; r < n; ++r) {
        xp[kElectricalIndex[r]] += eps * f0[r];
        xm[kElectricalIndex[r]] -= eps * f0[r];
      }
      g0_rate = mechanics.speed_derivative((machine.torque(xp) - machine.torque(xm)) / (2.0 * eps), 0.0, 0.0);
    }
    omega_bar = omega0 + 0.5 * h * g0 + g0_rate * h * h / 6.0;
    omega_slope = g0 + 0.5 * g0_rate * h;
  }
  // Two passes: the first with the speed line predicted from the start, the second with the line
  // of the speed that the first pass's torque at the middle and the end gives (p omega_m
  // quadratic through its values at 0, h/2, h): on the iron-loss form the torque's rate at the
  // start is that of the fast mode's transient, not the piece's (chapman_75kw averaged: 2.8e-4 A
  // with one pass against CVODE rtol 1e-9).
  const int nr = sine ? 2 : 0, iq = n + nr, iqv = iq + n, itau = iqv + nr, ic = itau + 1, m = ic + 1;
  bool sensitive = false;
  if (!sine)
    for (int k = 0; k < 3; ++k) sensitive = sensitive || s.inverter.sign_sensitive(k);
  const int samples = sensitive ? kSignSamples : kPlainSamples;
  const double delta = h / samples;
  SmallMatrix a;
  SmallVector trajectory[kMaxSamples + 1];
  double f_omega[6], jac[6][6];
  const int passes = mechanics.held() ? 1 : 2;
  for (int pass = 0; pass < passes; ++pass) {
    if (pass > 0) {  // the speed line from the first pass's torque
      double xs[kStateSize];
      const double tau_mid = 0.5 * h;
      std::copy(y, y + kStateSize, xs);
      for (int r = 0; r < n; ++r) xs[kElectricalIndex[r]] += trajectory[samples / 2](r);
      const double om = omega_bar + omega_slope * (tau_mid - 0.5 * h);
      const double gm = mechanics.speed_derivative(machine.torque(xs), mechanics.load_torque(t + tau_mid, om, s.segment_mid), om);
      std::copy(y, y + kStateSize, xs);
      for (int r = 0; r < n; ++r) xs[kElectricalIndex[r]] += trajectory[samples](r);
      const double oe = omega_bar + omega_slope * 0.5 * h;
      const double ge = mechanics.speed_derivative(machine.torque(xs), mechanics.load_torque(t + h, oe, s.segment_mid), oe);
      // p omega_m = g0 + q1 tau + q2 tau^2; the least-squares line of its integral over [0, h].
      const double q1 = (4.0 * gm - 3.0 * g0 - ge) / h, q2 = 2.0 * (g0 - 2.0 * gm + ge) / (h * h);
      omega_bar = omega0 + g0 * h / 2.0 + q1 * h * h / 6.0 + q2 * h * h * h / 12.0;
      omega_slope = g0 + q1 * h / 2.0 + 0.3 * q2 * h * h;
    }
    // df/d omega_m at the start (f is linear in the speed: the rotor's j omega_r lam).
    f_omega[0] = f_omega[1] = f_omega[2] = f_omega[3] = f_omega[4] = f_omega[5] = 0.0;
    if (omega_slope != 0.0) {
      const double d_omega = 1e-3 * std::max(std::fabs(omega_bar), 1.0);
      double fp[6], fm[6];
      x[kOmegaM] = omega_bar + d_omega;
      electrical_rhs(machine, x, rs, v, n, fp);
      x[kOmegaM] = omega_bar - d_omega;
      electrical_rhs(machine, x, rs, v, n, fm);
      for (int r = 0; r < n; ++r) f_omega[r] = (fp[r] - fm[r]) / (2.0 * d_omega);
    }
    x[kOmegaM] = omega_bar;
    electrical_rhs(machine, x, rs, v, n, f0);

    // J = df/dx by central differences (exact to rounding for the linear iron-loss form).
    for (int c = 0; c < n; ++c) {
      const int idx = kElectricalIndex[c];
      const double group = std::max(std::hypot(x[kElectricalIndex[c & ~1]], x[kElectricalIndex[c | 1]]), 1e-3);
      const double dx = 1e-6 * group;
      double fp[6], fm[6];
      const double keep = x[idx];
      x[idx] = keep + dx;
      electrical_rhs(machine, x, rs, v, n, fp);
      x[idx] = keep - dx;
      electrical_rhs(machine, x, rs, v, n, fm);
      x[idx] = keep;
      for (int r = 0; r < n; ++r) jac[r][c] = (fp[r] - fm[r]) / (2.0 * dx);
    }
    // p x = L^-1 v dependence on a rotating supply voltage: B = df/dv at the start.
    double b[2][2] = {{0.0, 0.0}, {0.0, 0.0}};
    if (sine) {
      const StatorInductance l = machine.stator_inductance(x);
      const double e0[2] = {1.0, 0.0}, e1[2] = {0.0, 1.0};
      double g0v[2], g1v[2];
      l.gain(e0, g0v);
      l.gain(e1, g1v);
      b[0][0] = g0v[0];
      b[1][0] = g0v[1];
      b[0][1] = g1v[0];
      b[1][1] = g1v[1];
    }

    // The augmented linear system xi = [d; r; q; q_v; tau; c], d = x - x0, r = v - v0 (sine
    // supply), q = int d (its first two rows int (i - i0)), q_v = int r, c = 1:
    //   p d = J d + B r + f0 c + f_omega omega_slope (tau - h/2 c),  p r = W (r + v0 c),  p q = d,
    //   p q_v = r,  p tau = c,  p c = 0,
    // W the supply's rotation omega_s [[0, -1], [1, 0]]. The speed's variation enters at the start's
    // state (its product with d is of second order).
    a = SmallMatrix::Zero(m, m);
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) a(r, c) = jac[r][c];
      a(r, ic) = f0[r] - 0.5 * h * omega_slope * f_omega[r];
      a(r, itau) = omega_slope * f_omega[r];
    }
    a(itau, ic) = 1.0;
    if (sine) {
      const double ws = s.sine_supply.omega();
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) a(r, n + c) = b[r][c];
      a(n, n + 1) = -ws;
      a(n + 1, n) = ws;
      a(n, ic) = -ws * v[1];
      a(n + 1, ic) = ws * v[0];
      a(iqv, n) = 1.0;
      a(iqv + 1, n + 1) = 1.0;
    }
    for (int r = 0; r < n; ++r) a(iq + r, r) = 1.0;

    const SmallMatrix e = matrix_exponential(a * delta);
    trajectory[0] = SmallVector::Zero(m);
    trajectory[0](ic) = 1.0;
    for (int k = 1; k <= samples; ++k) trajectory[k] = e * trajectory[k - 1];

  }

  // A sign-sensitive leg's current must keep its sign over the piece: at every sample by more
  // than the change a sample spacing at the larger neighbouring rate can bring (the current's rate
  // from the linearisation at the samples). Otherwise CVODE takes the interval and locates the
  // crossing.
  if (sensitive) {
    double rate[kMaxSamples + 1][2];
    for (int k = 0; k <= samples; ++k) {
      const SmallVector dxi = a.topRows(2) * trajectory[k];
      rate[k][0] = dxi(0);
      rate[k][1] = dxi(1);
    }
    for (int leg = 0; leg < 3; ++leg) {
      if (!s.inverter.sign_sensitive(leg)) continue;
      const int c = s.inverter.cond()[leg];
      for (int k = 0; k <= samples; ++k) {
        const double ik = phase_component(leg, y[kIAlpha] + trajectory[k](0), y[kIBeta] + trajectory[k](1));
        double bound = std::fabs(phase_component(leg, rate[k][0], rate[k][1]));
        if (k > 0) bound = std::max(bound, std::fabs(phase_component(leg, rate[k - 1][0], rate[k - 1][1])));
        if (k < samples) bound = std::max(bound, std::fabs(phase_component(leg, rate[k + 1][0], rate[k + 1][1])));
        if (!(c * ik > 1.5 * delta * bound)) return false;
      }
    }
  }

  auto state_at = [&](int k, double* out) {
    std::copy(y, y + kStateSize, out);
    for (int r = 0; r < n; ++r) out[kElectricalIndex[r]] += trajectory[k](r);
  };

  // Mechanics, J d omega_m/dt = T_e - T_L - friction (3). The torque is split into its value and
  // gradient at the start, whose integral follows exactly from int d, and the remainder
  // T(x0 + d) - T(x0) - grad T . d, of second order in d: the iron-loss form's fast mode puts a
  // transient of a few microseconds into the torque after every switching edge, which a
  // three-point rule over the interval would miss (1e-2 A and 4e-3 rad/s after 0.25 s of switching
  // on modelica_18p5kw), but not into the remainder, which vanishes at the start. The remainder,
  // the load and the friction (at the speeds of the least-squares line) by composite Simpson.
  const double torque0 = machine.torque(y);
  double grad[6];
  {
    double xg[kStateSize];
    std::copy(y, y + kStateSize, xg);
    for (int c = 0; c < n; ++c) {
      const int idx = kElectricalIndex[c];
      const double step = 1e-6 * std::max(std::hypot(y[kElectricalIndex[c & ~1]], y[kElectricalIndex[c | 1]]), 1e-3);
      xg[idx] = y[idx] + step;
      const double tp = machine.torque(xg);
      xg[idx] = y[idx] - step;
      const double tm = machine.torque(xg);
      xg[idx] = y[idx];
      grad[c] = (tp - tm) / (2.0 * step);
    }
  }
  const SmallVector& last = trajectory[samples];
  double torque_integral = h * torque0;  // int T_e, exact in its linear part
  for (int c = 0; c < n; ++c) torque_integral += grad[c] * last(iq + c);
  const double inv_inertia = mechanics.speed_derivative(1.0, 0.0, 0.0);  // 1/J, 0 while held
  double x_k[kStateSize];
  double remainder = 0.0, g_end = g0;  // sum of the weighted remainders and p omega_m; p omega_m at h
  for (int k = 1; k <= samples; ++k) {
    const double tau = k * delta;
    const double omega_k = omega_bar + omega_slope * (tau - 0.5 * h);
    state_at(k, x_k);
    const double torque_k = machine.torque(x_k);
    double linear = torque0;
    for (int c = 0; c < n; ++c) linear += grad[c] * trajectory[k](c);
    const double g = mechanics.speed_derivative(torque_k, mechanics.load_torque(t + tau, omega_k, s.segment_mid), omega_k);
    const double weight = k == samples ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    remainder += weight * (g - inv_inertia * linear);
    if (k == samples) g_end = g;
  }
  remainder += g0 - inv_inertia * torque0;
  const double omega1 = omega0 + inv_inertia * torque_integral + delta / 3.0 * remainder;
  const double omega_half = 0.5 * (omega0 + omega1) + h / 8.0 * (g0 - g_end);  // cubic Hermite midpoint
  const double theta1 = y[kThetaM] + h / 6.0 * (omega0 + 4.0 * omega_half + omega1);
  double x_end[kStateSize];
  state_at(samples, x_end);

  // Period averages of v and i: int i = h i0 + q_i; int v = h v0 - r_series int i (inverter) or
  // h v0 + q_v (sine supply).
  const double qi[2] = {h * y[kIAlpha] + last(iq), h * y[kIBeta] + last(iq + 1)};
  double qv[2];
  for (int r = 0; r < 2; ++r) qv[r] = sine ? h * v[r] + last(iqv + r) : h * v0[r] - r_series * qi[r];
  for (int r = 0; r < n; ++r) y[kElectricalIndex[r]] = x_end[kElectricalIndex[r]];
  y[kOmegaM] = omega1;
  y[kThetaM] = theta1;
  y[kQVAlpha] += qv[0];
  y[kQVBeta] += qv[1];
  y[kQIAlpha] += qi[0];
  y[kQIBeta] += qi[1];
  s.t = pieces > 1.0 ? t + h : tb;
  return true;
}

}  // namespace afo::plant
