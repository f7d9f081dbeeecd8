#ifndef AFODRIVE_FIRMWARE_IDENTIFY_NAMEPLATE_H
#define AFODRIVE_FIRMWARE_IDENTIFY_NAMEPLATE_H
// What a user knows before the identification run: the nameplate. The run needs a configuration
// to start from (current-loop gains, protection levels); this rule makes a motor of typical
// proportions from the nameplate alone. Its equivalent circuit is a guess (stator copper loss
// 3 % of the rated power, magnetising current 40 % of the rated current, leakage 5 % of Lm): it
// sets the DC test's current levels from the nameplate current and the current loop's gains
// within a factor of a few of the motor's, which the loop's phase margin absorbs; every value
// the run identifies replaces its guess (identify/identified_config.h).
#include <stdint.h>

#include "firmware/drive_config.h"

namespace afo {
namespace fw {
namespace identify {

struct Nameplate {
  float power;            // [W]
  float voltage_ll_rms;   // [V]
  float current_rms;      // [A]
  float frequency;        // [Hz]
  float speed_rpm;        // [rpm mech], 0 = unknown (then 97 % of synchronous)
  int16_t pole_pairs;
};

const float kGuessCopperLossFraction = 0.03f;
const float kGuessMagnetisingFraction = 0.4f;
const float kGuessLeakageFraction = 0.05f;
const float kGuessFluxOfVoltage = 0.9f;      // rated rotor flux / (peak phase voltage / omega)
const float kGuessInertiaConstant = 0.08f;   // [s] H = J omega_m^2 / (2 P)

inline MotorConfig nameplate_motor(const Nameplate& n) {
  MotorConfig m = MotorConfig();
  const float i_peak = 1.41421356f * n.current_rms;
  const float omega = 6.28318531f * n.frequency;
  const float pp = static_cast<float>(n.pole_pairs);
  const float omega_sync = omega / pp;  // [rad/s mech]
  const float omega_rated = n.speed_rpm > 0.0f ? n.speed_rpm * 0.104719755f : 0.97f * omega_sync;
  m.pole_pairs = n.pole_pairs;
  m.rated_frequency = n.frequency;
  m.rated_voltage_ll_rms = n.voltage_ll_rms;
  m.rated_flux = kGuessFluxOfVoltage * n.voltage_ll_rms * 0.816496581f / omega;
  m.lm = m.rated_flux / (kGuessMagnetisingFraction * i_peak);
  m.ls = m.lm * (1.0f + kGuessLeakageFraction);
  m.lr = m.ls;
  m.rs = kGuessCopperLossFraction * n.power / (3.0f * n.current_rms * n.current_rms);
  m.rr = m.rs;
  m.rated_torque = n.power / omega_rated;
  m.inertia = 2.0f * kGuessInertiaConstant * n.power / (omega_sync * omega_sync);
  m.max_current = 2.0f * i_peak;
  m.max_speed = 2.0f * omega_sync;
  return m;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
