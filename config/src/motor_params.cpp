// The derived quantities of MotorParams that depend on the optional tables.
#include <cmath>

#include "config/motor_params.h"

namespace afo::cfg {

namespace {
// R(T) / R(T_ref) for a conductor whose coefficient at 20 C is alpha20 (docs/file-formats.md,
// [thermal]): both resistances are R_20 (1 + alpha20 (T - 20)).
double resistance_ratio(double alpha20, double t, double t_ref) {
  return (1.0 + alpha20 * (t - 20.0)) / (1.0 + alpha20 * (t_ref - 20.0));
}
double sign_of(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }
}  // namespace

double MotorParams::rs_at(double temperature) const {
  if (!thermal) return rs;
  return rs * resistance_ratio(thermal->stator_temperature_coefficient, temperature,
                               thermal->stator_reference_temperature);
}

double MotorParams::rr_at(double temperature) const {
  if (!thermal) return rr;
  return rr * resistance_ratio(thermal->rotor_temperature_coefficient, temperature,
                               thermal->rotor_reference_temperature);
}

double MotorParams::friction_torque(double omega_m) const {
  double t = viscous_friction * omega_m;
  if (friction) {
    t += friction->coulomb * sign_of(omega_m);
    if (friction->windage > 0.0) {
      const double x = omega_m / friction->windage_speed;
      t += friction->windage * x * std::abs(x);
    }
  }
  return t;
}

}  // namespace afo::cfg
