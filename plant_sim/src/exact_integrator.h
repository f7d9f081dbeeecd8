#pragma once
// The fast path. Between two discontinuities of the input (switching edges, period boundaries,
// load and Rs breakpoints) the machine's electrical part at a frozen rotor speed is linear with a
// constant input (inverter) or a rotating one (sine supply), so each interval is advanced by its
// exact solution (linear_segment.h) at the mean speed of the interval, predicted from the torque
// and its rate at the interval's start; the speed and angle follow by Simpson's rule on the
// torque of the exact solution. Where the circuit is not linear over an interval (a leg floating
// or a phase open, a finite DC link) or may stop being linear inside it (the
// current of a sign-sensitive leg crossing zero, machine.h / inverter.h), the rest of the segment
// is handed to CVODE, which locates the event with its root functions. The machine's saturated
// and iron-loss forms take the linearised exponential step instead of the Taylor series.
#include "cvode_integrator.h"
#include "plant_sim/plant.h"
#include "plant_system.h"

namespace afo::plant {

// The CVODE settings of the exact method's fallback: the configured ones, tightened to rtol 1e-9
// and atol 1e-10 A / Wb on the saturated and iron-loss forms, whose fast path is accurate to
// about 1e-5 A where the configured rtol 1e-7 lets the few intervals it hands to CVODE (a current
// crossing zero in a dead band) err by 1e-4 A on a 350 A machine (chapman_75kw, switching with
// 1 us dead time: 1.4e-4 A against 3.7e-5 A). The ideal form keeps the configured ones.
IntegratorConfig exact_fallback_settings(const IntegratorConfig& configured, const Machine& machine);

class ExactIntegrator {
 public:
  ExactIntegrator(PlantSystem& system, CvodeIntegrator& fallback, PlantStats& stats)
      : system_(system), fallback_(fallback), stats_(stats) {}

  // From system.t to tb with the present inputs (no breakpoint inside).
  void integrate_segment(double tb, bool reuse_first_step);
  // The same by the exact solution alone: false, with the state untouched, where the circuit is
  // not linear over [t, tb] (then the caller integrates the interval otherwise).
  bool try_segment(double tb);

 private:
  // The stator voltage is v0 - r_series i over the interval (or the sine supply's).
  bool linear_circuit(double v0[2], double& r_series) const;
  // Advances from system.t towards tb by one interval (shorter when ||A|| would exceed the
  // series' range); false, with the state untouched, when a sign-sensitive leg's current may
  // cross zero inside it.
  bool step(double tb, const double v0[2], double r_series);
  // The same for the saturated and iron-loss forms: the exponential of the electrical equations
  // linearised at the interval's start (linearised_step.cpp).
  bool step_linearised(double tb, const double v0[2], double r_series);

  PlantSystem& system_;
  CvodeIntegrator& fallback_;
  PlantStats& stats_;
};

}  // namespace afo::plant
