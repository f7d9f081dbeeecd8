#pragma once
// The winding temperature of the real machine (PlantConfig::temperature, motor file [thermal]):
// a scripted profile, or the motor file's first-order thermal model
//   C d(theta)/dt = P_cu - theta / R_th,  theta = T - T_ambient,
// driven by the copper loss, or a constant. Rs and Rr follow it (Machine::set_winding_temperature).
// The temperature is held over each control period (its time constant is minutes, the period
// 100 us): the model advances by its exact solution for the period's loss, taken at the period's
// end, theta <- theta_ss + (theta - theta_ss) e^{-dt / (R_th C)}, theta_ss = R_th P_cu.
#include <cmath>
#include <stdexcept>

#include "config/motor_params.h"
#include "plant_sim/plant_config.h"

namespace afo::plant {

class WindingTemperature {
 public:
  WindingTemperature(const afo::cfg::MotorParams& motor, const WindingTemperatureConfig& c) : c_(c) {
    if (!motor.thermal) {
      if (!c.profile_time.empty() || c.initial_given)
        throw std::invalid_argument("plant: a winding temperature needs the motor file's [thermal] table");
      return;
    }
    const afo::cfg::Thermal& th = *motor.thermal;
    stator_ = th.stator_reference_temperature;
    rotor_ = th.rotor_reference_temperature;
    ambient_ = th.ambient_temperature;
    if (!c.profile_time.empty()) {
      profile_ = true;
    } else if (th.thermal_resistance && th.thermal_capacitance) {
      model_ = true;
      r_th_ = *th.thermal_resistance;
      tau_ = r_th_ * *th.thermal_capacitance;
      rise_ = (c.initial_given ? c.initial_temperature : ambient_) - ambient_;
      stator_ = rotor_ = ambient_ + rise_;
    } else if (c.initial_given) {
      stator_ = rotor_ = c.initial_temperature;
    }
    active_ = profile_ || model_ || c.initial_given;
  }

  bool active() const { return active_; }
  bool model() const { return model_; }
  // The temperatures for the period starting at t.
  void at(double t) {
    if (profile_) {
      stator_ = interpolate(c_.profile_stator, t);
      rotor_ = c_.profile_rotor.empty() ? stator_ : interpolate(c_.profile_rotor, t);
    } else if (model_) {
      stator_ = rotor_ = ambient_ + rise_;
    }
  }
  // The thermal model over dt with the copper loss p [W].
  void advance(double dt, double p) {
    if (!model_) return;
    const double rise_ss = r_th_ * p;
    rise_ = rise_ss + (rise_ - rise_ss) * std::exp(-dt / tau_);
  }
  double stator() const { return stator_; }  // [deg C]
  double rotor() const { return rotor_; }    // [deg C]

 private:
  double interpolate(const std::vector<double>& v, double t) const {
    const std::vector<double>& x = c_.profile_time;
    if (t <= x.front()) return v.front();
    if (t >= x.back()) return v.back();
    size_t k = 1;
    while (x[k] < t) ++k;
    return v[k - 1] + (v[k] - v[k - 1]) * (t - x[k - 1]) / (x[k] - x[k - 1]);
  }

  WindingTemperatureConfig c_;
  bool active_ = false, profile_ = false, model_ = false;
  double stator_ = 20.0, rotor_ = 20.0, ambient_ = 40.0;  // [deg C]
  double rise_ = 0.0, r_th_ = 0.0, tau_ = 1.0;             // [K], [K/W], [s]
};

}  // namespace afo::plant
