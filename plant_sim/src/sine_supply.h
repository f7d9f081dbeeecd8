#pragma once
// Ideal balanced three-phase sinusoidal supply (validation mode, Plant::advance_sine):
// v = V_p e^{j omega t}, V_p = sqrt(2/3) V_ll,rms (peak phase voltage).
#include <cmath>
#include <complex>

#include "phases.h"
#include "plant_sim/plant_config.h"

namespace afo::plant {

class SineSupply {
 public:
  explicit SineSupply(const SineSupplyConfig& c)
      : peak_(std::sqrt(2.0 / 3.0) * c.voltage_ll_rms), omega_(2.0 * kPi * c.frequency) {}
  void voltage(double t, double v[2]) const {
    v[0] = peak_ * std::cos(omega_ * t);
    v[1] = peak_ * std::sin(omega_ * t);
  }
  // The same as a space vector: v(t + tau) = voltage_vector(t) e^{j omega tau}.
  std::complex<double> voltage_vector(double t) const {
    double v[2];
    voltage(t, v);
    return {v[0], v[1]};
  }
  double omega() const { return omega_; }

 private:
  double peak_;   // [V]
  double omega_;  // [rad/s electrical]
};

}  // namespace afo::plant
