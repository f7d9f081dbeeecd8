#include "mechanics.h"

#include <cmath>

namespace afo::plant {

Mechanics::Mechanics(const MechanicsConfig& config, const afo::cfg::MotorParams& motor)
    : config_(config), inertia_(motor.inertia), viscous_friction_(motor.viscous_friction) {
  if (motor.friction && (motor.friction->coulomb > 0.0 || motor.friction->windage > 0.0)) {
    coulomb_and_windage_ = true;
    coulomb_ = motor.friction->coulomb;
    windage_ = motor.friction->windage;
    if (windage_ > 0.0) windage_speed_ = motor.friction->windage_speed;
  }
  imposed_ = config.imposed_speed;
  held_ = imposed_ || config.brake_release > 0.0;
}

double Mechanics::load_torque(double t, double omega_m, double segment_mid) const {
  double tl = 0.0;
  for (const auto& l : config_.load) {
    switch (l.kind) {
      case LoadTerm::Kind::constant: tl += l.torque; break;
      case LoadTerm::Kind::passive: tl += l.torque * std::tanh(omega_m / l.speed_band); break;
      case LoadTerm::Kind::step: if (segment_mid >= l.t_start) tl += l.torque; break;
      case LoadTerm::Kind::ramp:
        if (t >= l.t_end) tl += l.torque;
        else if (t > l.t_start) tl += l.torque * (t - l.t_start) / (l.t_end - l.t_start);
        break;
      case LoadTerm::Kind::viscous: tl += l.coefficient * omega_m; break;
    }
  }
  return tl;
}

std::vector<double> Mechanics::breakpoints() const {
  std::vector<double> b;
  for (const auto& l : config_.load) {
    if (l.kind == LoadTerm::Kind::step || l.kind == LoadTerm::Kind::ramp) b.push_back(l.t_start);
    if (l.kind == LoadTerm::Kind::ramp) b.push_back(l.t_end);
  }
  return b;
}

}  // namespace afo::plant
