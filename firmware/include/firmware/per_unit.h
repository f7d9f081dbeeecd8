#ifndef AFODRIVE_FIRMWARE_PER_UNIT_H
#define AFODRIVE_FIRMWARE_PER_UNIT_H
// The per-unit system of the firmware (docs/firmware.md). Chosen so that every signal is O(1),
// which the Q-format fixed-point build needs:
//   I_b     = current ADC full scale            (measured currents lie in [-1, 1])
//   V_b     = V_dc ADC full scale / sqrt(3)     (the largest linear phase-voltage amplitude)
//   omega_b = 2 pi f_rated  [rad/s electrical]; mechanical speeds use omega_b / p_p
//   psi_b   = V_b / omega_b,  Z_b = V_b / I_b,  T_b = 1.5 p_p psi_b I_b
// Time stays in seconds; every rate is stored multiplied by the step h.
#include "firmware/drive_config.h"

namespace afo {
namespace fw {

struct PerUnitBase {
  float current;    // I_b [A]
  float voltage;    // V_b [V]
  float speed;      // omega_b [rad/s electrical]
  float flux;       // psi_b [Wb]
  float impedance;  // Z_b [ohm]
  float torque;     // T_b [N m]
  float mech_speed; // omega_b / p_p [rad/s mechanical]
};

inline PerUnitBase make_per_unit_base(const DriveConfig& c) {
  PerUnitBase b;
  b.current = c.board.current_full_scale;
  b.voltage = c.board.vdc_full_scale * 0.577350269f;
  b.speed = 6.28318531f * c.motor.rated_frequency;
  b.flux = b.voltage / b.speed;
  b.impedance = b.voltage / b.current;
  b.torque = 1.5f * static_cast<float>(c.motor.pole_pairs) * b.flux * b.current;
  b.mech_speed = b.speed / static_cast<float>(c.motor.pole_pairs);
  return b;
}

}  // namespace fw
}  // namespace afo

#endif
