#include "inverter.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "phases.h"
#include "state.h"

namespace afo::plant {
namespace {

// v = (2/3) sum_k e_k U[k]: the stator voltage of the leg potentials (floating neutral).
void stator_voltage(const double e[3], double v[2]) {
  v[0] = (2.0 / 3.0) * (e[0] * kU[0][0] + e[1] * kU[1][0] + e[2] * kU[2][0]);
  v[1] = (2.0 / 3.0) * (e[1] * kU[1][1] + e[2] * kU[2][1]);
}

}  // namespace

void Inverter::set_gates_off() {
  for (int k = 0; k < 3; ++k) {
    sw_[k] = LegSwitch::off;
    carry_[k] = 0.0;
    diode_[k] = false;
  }
}

void Inverter::set_averaged(const double duty[3]) {
  for (int k = 0; k < 3; ++k) {
    sw_[k] = LegSwitch::averaged;
    duty_[k] = duty[k];
    diode_[k] = false;
  }
}

bool Inverter::set_switches(const LegSwitch sw[3]) {
  bool changed = false;
  for (int k = 0; k < 3; ++k)
    if (sw[k] != sw_[k] || diode_[k]) {
      diode_[k] = false;
      sw_[k] = sw[k];
      changed = true;
    }
  return changed;
}

bool Inverter::equivalent_run(const PeriodPlan& plan, int first, const double* y, EquivalentRun& run) const {
  constexpr double kSignCurrent = 1e-9;  // [A] as the conduction resolver's
  LegSwitch side[3];  // the switch a diode of this leg stands for
  for (int k = 0; k < 3; ++k) {
    if (open_[k]) return false;
    const double i_k = phase_component(k, y[kIAlpha], y[kIBeta]);
    if (!(std::fabs(i_k) > kSignCurrent)) return false;
    side[k] = i_k > 0.0 ? LegSwitch::lower : LegSwitch::upper;
  }
  auto equivalent = [&](int s, int k) { return plan.sw[s][k] == LegSwitch::off ? side[k] : plan.sw[s][k]; };
  for (int k = 0; k < 3; ++k) {
    run.sw[k] = equivalent(first, k);
    run.diode[k] = plan.sw[first][k] == LegSwitch::off;
  }
  run.last = first;
  for (int s = first + 1; s < plan.count; ++s) {
    bool same = true;
    for (int k = 0; k < 3; ++k) same = same && equivalent(s, k) == run.sw[k];
    if (!same) break;
    for (int k = 0; k < 3; ++k) run.diode[k] = run.diode[k] || plan.sw[s][k] == LegSwitch::off;
    run.last = s;
  }
  return true;
}

void Inverter::set_equivalent_switches(const EquivalentRun& run) {
  for (int k = 0; k < 3; ++k) {
    sw_[k] = run.sw[k];
    diode_[k] = run.diode[k];
  }
}

// Centred PWM, carrier peak at the period boundaries: upper commanded on in
// [(1-d)T/2, (1+d)T/2); every turn-on delayed by the dead time.
LegSwitch Inverter::leg_state(int k, double d, double trel) const {
  const double td = config_.dead_time, T = period_;
  if (trel < carry_[k]) return LegSwitch::off;
  if (d <= 0.0) return LegSwitch::lower;
  if (d >= 1.0) return LegSwitch::upper;
  const double t1 = 0.5 * (1.0 - d) * T, t2 = 0.5 * (1.0 + d) * T;
  if (trel < t1) return LegSwitch::lower;
  if (trel < t2) return trel >= t1 + td ? LegSwitch::upper : LegSwitch::off;
  return trel >= t2 + td ? LegSwitch::lower : LegSwitch::off;
}

PeriodPlan Inverter::plan_period(const double d[3]) {
  const double td = config_.dead_time, T = period_;
  if (!last_gates_)
    for (int k = 0; k < 3; ++k) carry_[k] = td;  // first turn-on after enabling
  // commanded state at the start of the period; a change at the boundary delays the turn-on
  for (int k = 0; k < 3; ++k) {
    const LegSwitch cmd0 = d[k] >= 1.0 ? LegSwitch::upper : LegSwitch::lower;
    if (last_gates_ && cmd0 != last_cmd_[k]) carry_[k] = std::max(carry_[k], td);
  }
  double edges[PeriodPlan::kMaxIntervals];  // at most 15: 3 carried turn-ons, 4 per leg
  int ne = 0;
  for (int k = 0; k < 3; ++k) {
    if (carry_[k] > 0.0) edges[ne++] = carry_[k];
    if (d[k] > 0.0 && d[k] < 1.0) {
      const double t1 = 0.5 * (1.0 - d[k]) * T, t2 = 0.5 * (1.0 + d[k]) * T;
      edges[ne++] = t1;
      if (td > 0.0 && t1 + td < t2) edges[ne++] = t1 + td;
      edges[ne++] = t2;
      if (td > 0.0) edges[ne++] = t2 + td;
    }
  }
  std::sort(edges, edges + ne);
  PeriodPlan plan;
  double ta = 0.0;
  for (int e = 0; e <= ne; ++e) {
    const double tb = (e < ne) ? std::min(edges[e], T) : T;
    if (tb - ta <= 1e-13 && e < ne) continue;
    const double mid = 0.5 * (ta + tb);
    plan.end[plan.count] = tb;
    for (int k = 0; k < 3; ++k) plan.sw[plan.count][k] = leg_state(k, d[k], mid);
    ++plan.count;
    ta = tb;
    if (tb >= T) break;
  }
  return plan;
}

void Inverter::finish_period(const double d[3]) {
  const double td = config_.dead_time, T = period_;
  for (int k = 0; k < 3; ++k) {
    carry_[k] = 0.0;
    if (d[k] > 0.0 && d[k] < 1.0) carry_[k] = std::max(0.0, 0.5 * (1.0 + d[k]) * T + td - T);
    last_cmd_[k] = (d[k] >= 1.0) ? LegSwitch::upper : LegSwitch::lower;
  }
}

void Inverter::band(int k, double vdc, double& lo, double& hi) const {
  const double vd = config_.device_drop;
  switch (sw_[k]) {
    case LegSwitch::upper: lo = vdc - vd; hi = vdc + vd; break;
    case LegSwitch::lower: lo = -vd; hi = vd; break;
    default: lo = -vd; hi = vdc + vd; break;
  }
}

double Inverter::leg_potential(int k, double vdc, int c) const {
  if (sw_[k] == LegSwitch::averaged) return duty_[k] * vdc;
  double lo, hi;
  band(k, vdc, lo, hi);
  const double vd = config_.device_drop;
  return (c > 0 ? lo + vd : hi - vd) - c * vd;
}

void Inverter::solve(const double* x, const int* c, const StatorInductance& l, StatorCircuit& o) const {
  const double l_sigma = l.l;
  const double vdc = x[kVdc];
  const double rd = config_.device_resistance;
  double ik[3];
  for (int k = 0; k < 3; ++k) ik[k] = phase_component(k, x[kIAlpha], x[kIBeta]);
  for (int k = 0; k < 3; ++k) {
    if (open_[k]) {  // disconnected: floats like a blocked leg, whatever its switches do
      o.e[k] = 0.0;
      ++o.nblocked;
      o.blocked = k;
    } else if (sw_[k] == LegSwitch::averaged) {
      o.e[k] = leg_potential(k, vdc, 1);
      o.i_inv += duty_[k] * ik[k];
    } else if (c[k] == 0) {
      o.e[k] = 0.0;
      ++o.nblocked;
      o.blocked = k;
    } else {
      const double vd = config_.device_drop;
      o.e[k] = leg_potential(k, vdc, c[k]) - rd * ik[k];
      o.dev_loss += vd * std::fabs(ik[k]) + rd * ik[k] * ik[k];
      if (sw_[k] == LegSwitch::upper || (sw_[k] == LegSwitch::off && c[k] < 0)) o.i_inv += ik[k];
    }
  }
  if (o.nblocked >= 2) {  // all currents zero: terminals float at the back-EMF
    o.nblocked = 3;
    o.di[0] = o.di[1] = 0.0;
    if (l.matrix) {
      double lf[2];
      l.times(o.f, lf);
      o.v[0] = -lf[0];
      o.v[1] = -lf[1];
    } else {
      o.v[0] = -l_sigma * o.f[0];
      o.v[1] = -l_sigma * o.f[1];
    }
    for (int k = 0; k < 3; ++k) o.vph[k] = phase_component(k, o.v[0], o.v[1]);
    return;
  }
  if (o.nblocked == 1) {  // the floating terminal takes the potential that keeps i_k at zero
    const int k = o.blocked;
    if (l.matrix) {
      // u_k . (f + L^-1 v) = 0 with v = v_rest + (2/3) e_k U[k]: linear in e_k.
      o.e[k] = 0.0;
      double v_rest[2], g_rest[2], g_k[2];
      stator_voltage(o.e, v_rest);
      l.gain(v_rest, g_rest);
      const double uk[2] = {2.0 / 3.0 * kU[k][0], 2.0 / 3.0 * kU[k][1]};
      l.gain(uk, g_k);
      o.e[k] = -(phase_component(k, o.f[0], o.f[1]) + phase_component(k, g_rest[0], g_rest[1])) /
               phase_component(k, g_k[0], g_k[1]);
    } else {
      const double uf = phase_component(k, o.f[0], o.f[1]);
      o.e[k] = 0.5 * (o.e[(k + 1) % 3] + o.e[(k + 2) % 3]) - 1.5 * l_sigma * uf;
    }
  }
  stator_voltage(o.e, o.v);
  if (l.matrix) {
    double g[2];
    l.gain(o.v, g);
    o.di[0] = o.f[0] + g[0];
    o.di[1] = o.f[1] + g[1];
    return;
  }
  o.di[0] = o.f[0] + o.v[0] / l_sigma;
  o.di[1] = o.f[1] + o.v[1] / l_sigma;
}

bool Inverter::any_leg_root_needed() const {
  for (int k = 0; k < 3; ++k) {
    if (sw_[k] == LegSwitch::off) return true;
    if ((sw_[k] == LegSwitch::upper || sw_[k] == LegSwitch::lower) && config_.device_drop > 0.0) return true;
  }
  return false;
}

bool Inverter::any_switching_leg() const {
  for (int k = 0; k < 3; ++k)
    if (sw_[k] != LegSwitch::averaged) return true;
  return false;
}

bool Inverter::linear_voltage(double vdc, double v0[2], double& r_series) const {
  double e[3];
  bool switching = false;
  for (int k = 0; k < 3; ++k) {
    if (open_[k]) return false;
    if (sw_[k] != LegSwitch::averaged) {
      if (cond_[k] == 0) return false;
      switching = true;
    }
    e[k] = leg_potential(k, vdc, cond_[k]);
  }
  stator_voltage(e, v0);
  r_series = switching ? config_.device_resistance : 0.0;
  return true;
}

bool Inverter::sign_sensitive(int k) const {
  if (sw_[k] == LegSwitch::averaged) return false;
  return sw_[k] == LegSwitch::off || diode_[k] || config_.device_drop > 0.0;  // band(): hi > lo
}

void Inverter::leg_roots(const double* x, const StatorCircuit& o, double* g) const {
  const double vdc = x[kVdc];
  for (int k = 0; k < 3; ++k) {
    if (sw_[k] == LegSwitch::averaged || open_[k]) continue;
    double lo, hi;
    band(k, vdc, lo, hi);
    if (cond_[k] != 0 && o.nblocked == 0) {
      if (hi > lo) g[k] = cond_[k] * phase_component(k, x[kIAlpha], x[kIBeta]);
    } else if (o.nblocked == 1 && k == o.blocked) {
      g[3 + k] = o.e[k] - lo;
      g[6 + k] = hi - o.e[k];
    }
  }
  if (o.nblocked == 1) {  // the two conducting legs carry +-the same current
    for (int k = 0; k < 3; ++k)
      if (k != o.blocked && sw_[k] != LegSwitch::averaged && !open_[k])
        g[k] = cond_[k] * phase_component(k, x[kIAlpha], x[kIBeta]);
  }
  if (o.nblocked == 3) {
    int r = 9;
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        if (j == k) continue;
        if (open_[j] || open_[k]) { ++r; continue; }  // a disconnected terminal conducts nothing
        double loj, hij, lok, hik;
        band(j, vdc, loj, hij);
        band(k, vdc, lok, hik);
        g[r++] = hij - lok - (o.vph[j] - o.vph[k]);
      }
  }
}

// A small linear complementarity problem solved by enumeration: each diode/switch leg conducts
// with the sign of its current, or floats; a floating terminal's required potential must lie
// within its band; a conducting leg with zero current must have its current moving in its
// direction.
void Inverter::resolve(double* y, const double f[2], const StatorInductance& l) {
  const double l_sigma = l.l;
  const double eps_i = 1e-9;
  double ik[3];
  for (int k = 0; k < 3; ++k) ik[k] = phase_component(k, y[kIAlpha], y[kIBeta]);
  // Every leg carrying current (no phase open): the only admissible pattern conducts with the
  // currents' signs, and it needs no projection; the enumeration below would find the same.
  bool all_carry = true;
  for (int k = 0; k < 3; ++k) all_carry = all_carry && !open_[k] && std::fabs(ik[k]) > eps_i;
  if (all_carry) {
    for (int k = 0; k < 3; ++k) cond_[k] = (sw_[k] == LegSwitch::averaged || ik[k] > 0.0) ? 1 : -1;
    return;
  }
  int best[3] = {cond_[0], cond_[1], cond_[2]};
  double best_viol = std::numeric_limits<double>::infinity();
  int best_nb = 4;
  const double vdc = y[kVdc];
  for (int p = 0; p < 27; ++p) {
    int c[3] = {p % 3 - 1, (p / 3) % 3 - 1, (p / 9) - 1};  // -1, 0, +1
    bool ok = true;
    int nb = 0;
    for (int k = 0; k < 3; ++k) {
      if (open_[k]) { if (c[k] != 0) ok = false; else ++nb; continue; }
      if (sw_[k] == LegSwitch::averaged) { c[k] = 1; continue; }
      double lo, hi;
      band(k, vdc, lo, hi);
      if (c[k] == 0 && !(hi > lo)) ok = false;  // zero-width band: never floats
      if (ik[k] > eps_i && c[k] != 1) ok = false;
      if (ik[k] < -eps_i && c[k] != -1) ok = false;
      if (c[k] == 0) ++nb;
    }
    if (!ok) continue;  // nb == 2 means all currents zero, like nb == 3
    StatorCircuit o;
    o.f[0] = f[0];
    o.f[1] = f[1];
    o.i_inv = 0.0;
    o.dev_loss = 0.0;
    o.nblocked = 0;
    o.blocked = -1;
    solve(y, c, l, o);
    double viol = 0.0;
    for (int k = 0; k < 3; ++k) {
      if (sw_[k] == LegSwitch::averaged || open_[k]) continue;
      double lo, hi;
      band(k, vdc, lo, hi);
      if (c[k] != 0 && std::fabs(ik[k]) <= eps_i && hi > lo && o.nblocked < 3) {
        const double dik = phase_component(k, o.di[0], o.di[1]);
        viol += std::max(0.0, -c[k] * dik * l_sigma) + 1e-9;
      }
      if (c[k] == 0 && o.nblocked == 1) viol += std::max(0.0, lo - o.e[k]) + std::max(0.0, o.e[k] - hi);
    }
    if (o.nblocked == 3) {
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          if (j == k || open_[j] || open_[k]) continue;
          double loj, hij, lok, hik;
          band(j, vdc, loj, hij);
          band(k, vdc, lok, hik);
          viol += std::max(0.0, -(hij - lok - (o.vph[j] - o.vph[k])));
        }
    }
    if (viol < best_viol - 1e-12 || (viol <= best_viol + 1e-12 && nb < best_nb && viol < 1e-6)) {
      best_viol = viol;
      best_nb = nb;
      for (int k = 0; k < 3; ++k) best[k] = c[k];
    }
  }
  for (int k = 0; k < 3; ++k) cond_[k] = best[k];
  // project the state onto the constraint
  int nb = 0, kb = -1;
  for (int k = 0; k < 3; ++k)
    if (sw_[k] != LegSwitch::averaged && cond_[k] == 0) { ++nb; kb = k; }
  if (nb >= 2) {
    y[kIAlpha] = y[kIBeta] = 0.0;
  } else if (nb == 1) {
    const double i_k = phase_component(kb, y[kIAlpha], y[kIBeta]);
    y[kIAlpha] -= i_k * kU[kb][0];
    y[kIBeta] -= i_k * kU[kb][1];
  }
}

void Inverter::project_open_phases(double* y) const {
  int n_open = 0;
  for (int k = 0; k < 3; ++k)
    if (open_[k]) ++n_open;
  if (n_open == 0) return;
  if (n_open >= 2) {
    y[kIAlpha] = y[kIBeta] = 0.0;
    return;
  }
  for (int k = 0; k < 3; ++k)
    if (open_[k]) {
      const double i_k = phase_component(k, y[kIAlpha], y[kIBeta]);
      y[kIAlpha] -= i_k * kU[k][0];
      y[kIBeta] -= i_k * kU[k][1];
    }
}

}  // namespace afo::plant
