#pragma once
// SUNDIALS CVODE (Adams-Moulton with the fixed-point nonlinear solver, no Jacobian) on the plant
// system, restarted at every input discontinuity, with the event roots of plant_system.h.
// Why this method: plant_sim/README.md, "Integrator".
#include <sundials/sundials_nonlinearsolver.h>
#include <sundials/sundials_nvector.h>
#include <sundials/sundials_types.h>

#include "plant_sim/plant.h"
#include "plant_sim/plant_config.h"
#include "plant_system.h"

namespace afo::plant {

class CvodeIntegrator {
 public:
  // Integrates the first n_states components of system.y (state.h: the core states, plus the
  // period averages and the ledger when they are integrated, plus psi_m for the machine with iron
  // loss: then n_states = kStateSize).
  CvodeIntegrator(PlantSystem& system, const IntegratorConfig& config, int n_states, PlantStats& stats);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // From system.t to tb with the present inputs (no breakpoint inside), handling the events.
  // reuse_first_step: start with the first step CVODE chose at the previous restart (the
  // inverter's period-by-period restarts are alike); otherwise CVODE's own estimate.
  void integrate_segment(double tb, bool reuse_first_step);

 private:
  static int rhs(sunrealtype t, N_Vector y, N_Vector dy, void* user);
  static int root(sunrealtype t, N_Vector y, sunrealtype* g, void* user);
  void set_roots_active();

  PlantSystem& system_;
  PlantStats& stats_;
  int n_states_;
  SUNContext ctx_ = nullptr;
  void* cv_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  N_Vector y_ = nullptr;     // wraps system.y[0 .. n_states)
  N_Vector atol_ = nullptr;
  int roots_active_ = 0;
  double h_first_ = 0.0;     // CVODE's first step after the previous restart
};

}  // namespace afo::plant
