#pragma once
// Ideal balanced three-phase sinusoidal supply (validation mode, Plant::advance_sine):
// v = V_p e^{j omega t}, V_p = sqrt(2/3) V_ll,rms (peak phase voltage).
#include <algorithm>
#include <cmath>
#include <complex>

#include "phases.h"
#include "plant_sim/plant_config.h"

namespace afo::plant {

class SineSupply {
 public:
  explicit SineSupply(const SineSupplyConfig& c)
      : peak_(std::sqrt(2.0 / 3.0) * c.voltage_ll_rms), omega_(2.0 * kPi * c.frequency), start_(c.start) {}
  // The supply is on in the integration segments whose midpoint is at or after the start (the
  // start is a segment breakpoint); before it the terminals are shorted.
  bool on(double segment_mid) const { return segment_mid >= start_; }
  void voltage(double t, double segment_mid, double v[2]) const {
    if (!on(segment_mid)) {
      v[0] = v[1] = 0.0;
      return;
    }
    v[0] = peak_ * std::cos(omega_ * (t - start_));
    v[1] = peak_ * std::sin(omega_ * (t - start_));
  }
  // The same as a space vector: v(t + tau) = voltage_vector(t) e^{j omega tau}.
  std::complex<double> voltage_vector(double t, double segment_mid) const {
    double v[2];
    voltage(t, segment_mid, v);
    return {v[0], v[1]};
  }
  double omega() const { return omega_; }
  double start() const { return start_; }
  // int_t0^t1 v [V s], across the start if it lies inside.
  std::complex<double> voltage_integral_between(double t0, double t1) const {
    if (t1 <= start_) return 0.0;
    const double a = std::max(t0, start_);
    return voltage_integral(a, t1 - a, a);
  }
  // int_t^{t+dt} v [V s] (within one segment).
  std::complex<double> voltage_integral(double t, double dt, double segment_mid) const {
    if (omega_ == 0.0) return voltage_vector(t, segment_mid) * dt;
    return voltage_vector(t, segment_mid) * (std::exp(std::complex<double>(0.0, omega_ * dt)) - 1.0) /
           std::complex<double>(0.0, omega_);
  }

 private:
  double peak_;   // [V]
  double omega_;  // [rad/s electrical]
  double start_;  // [s]
};

}  // namespace afo::plant
