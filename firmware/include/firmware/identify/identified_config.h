#ifndef AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFIED_CONFIG_H
#define AFODRIVE_FIRMWARE_IDENTIFY_IDENTIFIED_CONFIG_H
// On a board there is no host: the identified values become the drive's configuration through
// the product's design rules (firmware/default_config.h), exactly as the host tools derive theirs.
#include <math.h>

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

// The leakage and rotor resistance of the AC test (docs/equations.md 13.2) put into a T circuit
// on the believed Lm (not identified at standstill: the test's L_M is incremental at its bias):
// equal leakages L_l = Ls_inc - sqrt(L_M Ls_inc), Ls_inc = L_M + L_sgm; Rr = R_R Ls_inc / L_M.
inline void apply_ac_result(MotorConfig& m, const IdentifyResult& r) {
  const float ls_inc = r.l_referred + r.l_sigma;
  const float l_l = ls_inc - sqrtf(r.l_referred * ls_inc);
  if (!(l_l > 0.0f) || !(r.rr > 0.0f)) return;
  m.ls = m.lm + l_l;
  m.lr = m.lm + l_l;
  m.rr = r.rr;
}

// The configuration the identified motor and inverter give: the motor the drive believed (the
// nameplate rule, identify/nameplate.h) with the identified values in it (Rs; Lm at the rated
// flux and the inertia when the no-load test ran, else the believed ones; the leakage and Rr on that Lm),
// designed by default_drive_config. A record that is not valid changes nothing.
inline DriveConfig identified_drive_config(const DriveConfig& before, const IdentifyResult& r) {
  if (r.status != kStatusValid) return before;
  MotorConfig m = before.motor;
  m.rs = r.rs;
  if (r.no_load_levels > 0 && r.lm > 0.0f) m.lm = r.lm;
  if (r.inertia > 0.0f) m.inertia = r.inertia;
  apply_ac_result(m, r);
  DriveConfig c = default_drive_config(m, identified_board(before.board, r));
  c.mode = before.mode;
  return c;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
