#pragma once
// Mechanics and load: J_m d omega_m/dt = T_e - T_L - B omega_m (docs/equations.md section 2,
// eq. (3)), the load torque as the sum of its terms, the holding brake and the imposed-speed mode.
#include <vector>

#include "plant_sim/plant_config.h"

namespace afo::plant {

class Mechanics {
 public:
  Mechanics(const MechanicsConfig& config, double inertia, double viscous_friction);

  // T_L [N m], positive opposing positive rotation. A step acts from the integration segment
  // whose midpoint `segment_mid` is past its time (steps are segment breakpoints).
  double load_torque(double t, double omega_m, double segment_mid) const;
  // d omega_m / dt [rad/s^2]; zero while the speed is held.
  double speed_derivative(double torque_e, double torque_load, double omega_m) const {
    return held_ ? 0.0 : (torque_e - torque_load - viscous_friction_ * omega_m) / inertia_;
  }
  double friction_loss(double omega_m) const { return held_ ? 0.0 : viscous_friction_ * omega_m * omega_m; }
  double load_power(double torque_load, double omega_m) const { return held_ ? 0.0 : torque_load * omega_m; }
  double kinetic_energy(double omega_m) const { return 0.5 * inertia_ * omega_m * omega_m; }
  // Times at which the load changes discontinuously (step times, ramp corners).
  std::vector<double> breakpoints() const;

  // Speed held this period: the imposed-speed mode, or the holding brake until brake_release
  // (checked per period; every period starts a new integration segment).
  void begin_period(double t) { held_ = imposed_ || t < config_.brake_release - 1e-12; }
  bool held() const { return held_; }
  void impose_speed() { imposed_ = held_ = true; }

 private:
  MechanicsConfig config_;
  double inertia_, viscous_friction_;
  bool imposed_ = false;
  bool held_ = false;
};

}  // namespace afo::plant
