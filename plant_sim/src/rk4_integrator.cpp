#include "rk4_integrator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace afo::plant {

void Rk4Integrator::rk4_step(double tt, double h, const double* x, double* out) {
  system_.rhs(tt, x, k1_);
  for (int k = 0; k < kStateSize; ++k) ytmp_[k] = x[k] + 0.5 * h * k1_[k];
  system_.rhs(tt + 0.5 * h, ytmp_, k2_);
  for (int k = 0; k < kStateSize; ++k) ytmp_[k] = x[k] + 0.5 * h * k2_[k];
  system_.rhs(tt + 0.5 * h, ytmp_, k3_);
  for (int k = 0; k < kStateSize; ++k) ytmp_[k] = x[k] + h * k3_[k];
  system_.rhs(tt + h, ytmp_, k4_);
  for (int k = 0; k < kStateSize; ++k) out[k] = x[k] + h / 6.0 * (k1_[k] + 2.0 * k2_[k] + 2.0 * k3_[k] + k4_[k]);
  stats_.rhs_evals += 4;
}

void Rk4Integrator::integrate_segment(double tb) {
  double& t = system_.t;
  double* y = system_.y;
  const bool use_roots = system_.any_root_needed();
  double g0[kRoots], g1[kRoots];
  double ysave[kStateSize], ynew[kStateSize];
  int events = 0;
  while (tb - t > 1e-13) {
    const double rem = tb - t;
    const double nsteps = std::ceil(rem / step_ - 1e-9);
    const double h = rem / std::max(1.0, nsteps);
    if (use_roots) system_.roots(t, y, g0);
    std::copy(y, y + kStateSize, ysave);
    rk4_step(t, h, ysave, ynew);
    ++stats_.solver_steps;
    bool crossed = false;
    if (use_roots) {
      system_.roots(t + h, ynew, g1);
      for (int r = 0; r < kRoots; ++r) crossed = crossed || (g0[r] * g1[r] < 0.0) || (g1[r] == 0.0 && g0[r] != 0.0);
    }
    if (!crossed) {
      std::copy(ynew, ynew + kStateSize, y);
      t = (nsteps <= 1.0) ? tb : t + h;
      continue;
    }
    // bisection for the first crossing
    double lo = 0.0, hi = h;
    int rf[kRoots] = {0};
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      rk4_step(t, mid, ysave, ynew);
      system_.roots(t + mid, ynew, g1);
      bool c = false;
      for (int r = 0; r < kRoots; ++r) c = c || (g0[r] * g1[r] <= 0.0 && g0[r] != 0.0);
      if (c) hi = mid; else lo = mid;
    }
    rk4_step(t, hi, ysave, ynew);
    system_.roots(t + hi, ynew, g1);
    for (int r = 0; r < kRoots; ++r) rf[r] = (g0[r] * g1[r] <= 0.0 && g0[r] != 0.0) ? 1 : 0;
    std::copy(ynew, ynew + kStateSize, y);
    t += hi;
    system_.handle_roots(rf);
    if (++events > 100000) throw std::runtime_error("plant: too many switching events (chattering)");
  }
  t = tb;
}

}  // namespace afo::plant
