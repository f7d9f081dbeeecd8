#pragma once
// Fixed-step classical Runge-Kutta on the plant system: the cross-check of the other integrators.
// Equal steps no longer than `step` are fitted to every segment; events are located by bisection
// on the step.
#include "plant_sim/plant.h"
#include "plant_system.h"

namespace afo::plant {

class Rk4Integrator {
 public:
  Rk4Integrator(PlantSystem& system, double step, PlantStats& stats) : system_(system), step_(step), stats_(stats) {}

  // From system.t to tb with the present inputs (no breakpoint inside), handling the events.
  void integrate_segment(double tb);

 private:
  void rk4_step(double t, double h, const double* x, double* out);

  PlantSystem& system_;
  double step_;
  PlantStats& stats_;
  double k1_[kStateSize], k2_[kStateSize], k3_[kStateSize], k4_[kStateSize], ytmp_[kStateSize];
};

}  // namespace afo::plant
