#pragma once
// Shared by the tests of the exact method against tight CVODE: the closed loop runs once with the
// exact method and its compare values and gate enables are recorded period by period; the plant
// alone then replays the recording with the exact method and with CVODE (rtol 1e-9), and the
// stator current and the speed are compared at every period end. Replaying the same inputs
// measures the integrators; two closed loops would part at the first ADC code that rounds
// differently.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "plant_sim/plant.h"

namespace afo::plant::test {

struct Recording {
  std::vector<std::array<double, 3>> duty;
  std::vector<bool> enable;
};

inline Recording record(const afo::host::Scenario& s) {
  afo::host::HilSimulation sim(s);
  const auto n = static_cast<size_t>(std::llround(s.duration / sim.plant().period()));
  Recording r;
  for (size_t k = 0; k < n; ++k) {
    sim.step();
    r.duty.push_back(sim.hal().active_duty());
    r.enable.push_back(sim.hal().active_command().enable);
    sim.hal().advance_plant();
  }
  return r;
}

struct Deviation {
  double current = 0.0, speed = 0.0;  // max |i - i_ref| [A], max |omega_m - omega_ref| [rad/s mech]
  double peak_current = 0.0, peak_speed = 0.0;
  double cvode_segments_per_period = 0.0;
};

inline Deviation replay(const PlantConfig& config, const Recording& r) {
  PlantConfig reference = config;
  reference.integrator.method = Integrator::cvode;
  reference.integrator.rtol = 1e-9;
  reference.integrator.atol_current = reference.integrator.atol_flux = 1e-10;
  reference.integrator.atol_speed = 1e-9;
  Plant exact(config), ref(reference);
  Deviation d;
  for (size_t k = 0; k < r.duty.size(); ++k) {
    exact.advance(r.duty[k], r.enable[k]);
    ref.advance(r.duty[k], r.enable[k]);
    const auto &x = exact.truth(), &y = ref.truth();
    d.current = std::max({d.current, std::fabs(x.i_alpha - y.i_alpha), std::fabs(x.i_beta - y.i_beta)});
    d.speed = std::max(d.speed, std::fabs(x.omega_m - y.omega_m));
    d.peak_current = std::max(d.peak_current, std::hypot(y.i_alpha, y.i_beta));
    d.peak_speed = std::max(d.peak_speed, std::fabs(y.omega_m));
  }
  d.cvode_segments_per_period =
      static_cast<double>(exact.stats().cvode_segments) / static_cast<double>(exact.stats().periods);
  return d;
}

}  // namespace afo::plant::test
