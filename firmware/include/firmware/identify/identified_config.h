#ifndef AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFIED_CONFIG_H
#define AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFIED_CONFIG_H
// On a board there is no host: the identified values become the drive's configuration through
// the product's design rules (firmware/default_config.h), exactly as the host tools derive theirs.
#include "firmware/default_config.h"
#include "firmware/identify/identify_state.h"

namespace afo {
namespace fw {
namespace identify {

// The board's inverter data with the identified error amplitude A = V_dc t_d / T + v_0: with a
// known dead time the rest is the device drop (not below zero); without one the whole error is
// taken as an equivalent dead time, which scales with the DC link as a dead time does.
inline BoardConfig identified_board(const BoardConfig& board, const IdentifyResult& r) {
  BoardConfig b = board;
  if (!(r.vdc > 0.0f) || !(r.inverter_amplitude > 0.0f)) return b;
  const float dead_time_part = r.vdc * board.dead_time * board.pwm_frequency;
  if (board.dead_time > 0.0f) {
    const float drop = r.inverter_amplitude - dead_time_part;
    b.device_drop = drop > 0.0f ? drop : 0.0f;
    if (!(drop > 0.0f)) b.dead_time = r.inverter_amplitude / (r.vdc * board.pwm_frequency);
  } else {
    b.dead_time = r.inverter_amplitude / (r.vdc * board.pwm_frequency);
    b.device_drop = 0.0f;
  }
  return b;
}

// The configuration the identified motor and inverter give: the motor the drive believed (the
// nameplate rule, identify/nameplate.h) with the identified values in it, designed by
// default_drive_config. A record that is not valid changes nothing.
inline DriveConfig identified_drive_config(const DriveConfig& before, const IdentifyResult& r) {
  if (r.status != kStatusValid) return before;
  MotorConfig m = before.motor;
  m.rs = r.rs;
  DriveConfig c = default_drive_config(m, identified_board(before.board, r));
  c.mode = before.mode;
  return c;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
