#pragma once
// The plant's equations assembled from its parts: the right-hand side of the state equation
// (state.h), the root functions of its events and the handling of an event. The integrators
// (cvode_integrator.h, rk4_integrator.h) advance this system; plant.cpp drives them period by period.
#include "dc_link.h"
#include "inverter.h"
#include "machine.h"
#include "mechanics.h"
#include "plant_sim/plant_config.h"
#include "sine_supply.h"
#include "state.h"

namespace afo::plant {

// Root functions: 0..14 the legs (inverter.h), 15 unused, 16 the brake chopper.
constexpr int kBrakeRoot = 16;
constexpr int kRoots = kBrakeRoot + 1;

struct PlantSystem {
  explicit PlantSystem(const PlantConfig& config);

  Machine machine;
  Mechanics mechanics;
  Inverter inverter;
  DcLink dc_link;
  SineSupply sine_supply;
  bool sine = false;         // the sine supply drives the machine (validation), not the inverter
  double t = 0.0;            // [s]
  double y[kStateSize] = {};
  double segment_mid = 0.0;  // midpoint of the integration segment (steps of load and Rs)

  // The stator circuit at state x with conduction pattern c (ignored for averaged legs).
  void electrical(double tt, const double* x, const int* c, StatorCircuit& o) const;
  // Writes all kStateSize derivatives; reads only the core states.
  void rhs(double tt, const double* x, double* dx) const;
  bool any_root_needed() const;
  void roots(double tt, const double* x, double* g) const;
  // At an event (rf[r] != 0 for the roots found): the chopper toggles, or a leg's conduction
  // changes (a current that reached zero is set to exactly zero first).
  void handle_roots(const int* rf);
  // The conduction pattern consistent with the state at tt (inverter.h, Inverter::resolve).
  void resolve_conduction(double tt);
};

}  // namespace afo::plant
