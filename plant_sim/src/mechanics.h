#pragma once
// Mechanics and load: J_m d omega_m/dt = T_e - T_L - T_f(omega_m) (docs/equations.md section 2,
// eq. (3)), the load torque as the sum of its terms, the motor's own friction and windage
// T_f = B omega_m + T_c tanh(omega_m / band) + T_w (omega_m / omega_n) |omega_m / omega_n|
// (motor file [friction]: Coulomb smoothed like a passive load, viscous, fan law), the holding
// brake and the imposed-speed mode.
#include <cmath>
#include <vector>

#include "config/motor_params.h"

#include "plant_sim/plant_config.h"

namespace afo::plant {

class Mechanics {
 public:
  Mechanics(const MechanicsConfig& config, const afo::cfg::MotorParams& motor);

  // T_L [N m], positive opposing positive rotation. A step acts from the integration segment
  // whose midpoint `segment_mid` is past its time (steps are segment breakpoints).
  double load_torque(double t, double omega_m, double segment_mid) const;
  // d omega_m / dt [rad/s^2]; zero while the speed is held.
  double speed_derivative(double torque_e, double torque_load, double omega_m) const {
    return held_ ? 0.0 : (torque_e - torque_load - friction_torque(omega_m)) / inertia_;
  }
  // T_f [N m], opposing positive rotation.
  double friction_torque(double omega_m) const {
    if (!coulomb_and_windage_) return viscous_friction_ * omega_m;
    const double x = omega_m / windage_speed_;
    return viscous_friction_ * omega_m + coulomb_ * std::tanh(omega_m / config_.friction_speed_band) +
           windage_ * x * std::fabs(x);
  }
  double friction_loss(double omega_m) const { return held_ ? 0.0 : friction_torque(omega_m) * omega_m; }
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
  bool coulomb_and_windage_ = false;
  double coulomb_ = 0.0, windage_ = 0.0, windage_speed_ = 1.0;  // [N m], [N m], [rad/s mech]
  bool imposed_ = false;
  bool held_ = false;
};

}  // namespace afo::plant
