#include "plant_system.h"

#include <cmath>

#include "phases.h"

namespace afo::plant {

PlantSystem::PlantSystem(const PlantConfig& c)
    : machine(c.motor, RsDrift{c.rs_drift_rel, c.rs_drift_t0, c.rs_drift_t1}),
      mechanics(c.mechanics, c.motor),
      inverter(c.inverter, 1.0 / c.inverter.pwm_frequency),
      dc_link(c.inverter.dc),
      sine_supply(c.sine_supply) {}

void PlantSystem::electrical(double tt, const double* x, const int* c, StatorCircuit& o) const {
  machine.free_current_derivative(x, machine.rs_at(tt, segment_mid), o.f);
  o.i_inv = 0.0;
  o.dev_loss = 0.0;
  o.nblocked = 0;
  o.blocked = -1;
  if (sine) {
    sine_supply.voltage(tt, segment_mid, o.v);
    if (machine.ideal()) {
      o.di[0] = o.f[0] + o.v[0] / machine.l_sigma();
      o.di[1] = o.f[1] + o.v[1] / machine.l_sigma();
      return;
    }
    double g[2];
    machine.stator_inductance(x).gain(o.v, g);
    o.di[0] = o.f[0] + g[0];
    o.di[1] = o.f[1] + g[1];
    return;
  }
  inverter.solve(x, c, machine.stator_inductance(x), o);
}

void PlantSystem::rhs(double tt, const double* x, double* dx) const {
  StatorCircuit o;
  electrical(tt, x, inverter.cond(), o);
  dx[kIAlpha] = o.di[0];
  dx[kIBeta] = o.di[1];
  machine.flux_derivative(x, dx + kLamAlpha);
  machine.magnetising_derivative(x, dx + kPsiMAlpha);
  const double te = machine.torque(x);
  const double tl = mechanics.load_torque(tt, x[kOmegaM], segment_mid);
  dx[kOmegaM] = mechanics.speed_derivative(te, tl, x[kOmegaM]);
  dx[kThetaM] = x[kOmegaM];
  DcLinkFlows link;
  if (dc_link.stiff() || sine) {
    dx[kVdc] = 0.0;
  } else {
    link = dc_link.flows(x[kVdc], o.i_inv);
    dx[kVdc] = link.dvdc;
  }
  // ledger
  const double rs = machine.rs_at(tt, segment_mid);
  dx[kQIn] = 1.5 * (o.v[0] * x[kIAlpha] + o.v[1] * x[kIBeta]);
  dx[kQCopper] = machine.copper_loss(x, rs);
  dx[kQMech] = te * x[kOmegaM];
  dx[kQFriction] = mechanics.friction_loss(x[kOmegaM]);
  dx[kQLoad] = mechanics.load_power(tl, x[kOmegaM]);
  dx[kQDcLink] = x[kVdc] * o.i_inv;
  dx[kQDevice] = o.dev_loss;
  dx[kQSource] = x[kVdc] * link.i_source;
  dx[kQBrake] = x[kVdc] * link.i_brake;
  dx[kQIron] = machine.iron_loss(x);
  dx[kQVAlpha] = o.v[0];
  dx[kQVBeta] = o.v[1];
  dx[kQIAlpha] = x[kIAlpha];
  dx[kQIBeta] = x[kIBeta];
}

bool PlantSystem::any_root_needed() const {
  if (sine) return false;
  if (dc_link.has_brake()) return true;
  return inverter.any_leg_root_needed();
}

void PlantSystem::roots(double tt, const double* x, double* g) const {
  for (int r = 0; r < kRoots; ++r) g[r] = 1.0;
  if (sine) return;
  StatorCircuit o;
  electrical(tt, x, inverter.cond(), o);
  inverter.leg_roots(x, o, g);
  if (dc_link.has_brake()) g[kBrakeRoot] = dc_link.brake_root(x[kVdc]);
}

void PlantSystem::handle_roots(const int* rf) {
  if (rf[kBrakeRoot]) dc_link.toggle_brake();
  bool leg = false;
  for (int r = 0; r < kLegRoots; ++r) leg = leg || rf[r] != 0;
  if (!leg) return;
  // a conducting leg whose current reached zero may float, or a floating one conducts
  for (int k = 0; k < 3; ++k)
    if (rf[k] && !inverter.leg_is_averaged(k)) {
      const double i_k = phase_component(k, y[kIAlpha], y[kIBeta]);
      if (std::fabs(i_k) < 1e-6) {  // make the resolver treat it as zero
        y[kIAlpha] -= i_k * kU[k][0];
        y[kIBeta] -= i_k * kU[k][1];
      }
    }
  resolve_conduction(t);
}

void PlantSystem::resolve_conduction(double tt) {
  if (sine) return;
  inverter.project_open_phases(y);
  if (!inverter.any_switching_leg()) return;
  double f[2];
  machine.free_current_derivative(y, machine.rs_at(tt, segment_mid), f);
  inverter.resolve(y, f, machine.stator_inductance(y));
}

}  // namespace afo::plant
