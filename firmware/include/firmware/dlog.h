#ifndef AFODRIVE_FIRMWARE_DLOG_H
#define AFODRIVE_FIRMWARE_DLOG_H
// Data-log channels (TI DLOG style): the firmware's view of the drive in SI units, one record per
// DLOG prescaler period. The host writes them as trace columns (docs/trace-columns.md); a board's
// logger records the same channels.
#include "firmware/drive.h"
#include "hal/hal_types.h"

namespace afo {
namespace fw {

enum DlogChannel {
  kDlogSpeedRef = 0,      // omega_ref [rad/s mech]
  kDlogSpeed = 1,         // speed used by the control (encoder or estimate) [rad/s mech]
  kDlogThetaE = 2,        // field angle [rad]
  kDlogIsd = 3,           // [A]
  kDlogIsq = 4,           // [A]
  kDlogVsd = 5,           // commanded [V]
  kDlogVsq = 6,           // commanded [V]
  kDlogPsiHat = 7,        // |rotor flux| of the observer [Wb]
  kDlogRsHat = 8,         // [ohm]
  kDlogVdc = 9,           // measured [V]
  kDlogFault = 10,        // FaultCode
  kDlogState = 11,        // DriveStateId
  kDlogTorqueRef = 12,    // [N m]
  kDlogSpeedObserver = 13,// observer's speed estimate [rad/s mech]
  kDlogValpha = 14,       // voltage the modulator expects to apply next period [V]
  kDlogVbeta = 15,
  kDlogFluxModel = 16,    // IFOC current-model rotor flux [Wb]
  kDlogFluxRef = 17,      // [Wb]
  kDlogRsActive = 18,     // 1 while Rs adaptation integrates
  kDlogEpsN = 19,         // normalised speed-adaptation signal [pu]
  kDlogInnovation = 20,   // filtered |i - i_hat| / |i| of the observer
  kDlogIdentifyStep = 21, // identification run: identify::IdentifyStep (0 = none)
  kDlogIdentifyPercent = 22 // identification run: progress [%]
};

template <typename T>
inline hal::DlogRecord make_dlog_record(const DriveParams<T>& p, const DriveState<T>& s, const DriveCommand& cmd) {
  hal::DlogRecord r;
  const PerUnitBase& b = p.base;
  r.channel[kDlogSpeedRef] = cmd.speed_ref;
  r.channel[kDlogSpeed] = num::to_float(s.omega_r) * b.mech_speed;
  r.channel[kDlogThetaE] = num::to_float(s.theta_e);
  r.channel[kDlogIsd] = num::to_float(s.i_dq.re) * b.current;
  r.channel[kDlogIsq] = num::to_float(s.i_dq.im) * b.current;
  r.channel[kDlogVsd] = num::to_float(s.v_dq.re) * b.voltage;
  r.channel[kDlogVsq] = num::to_float(s.v_dq.im) * b.voltage;
  // The two magnitudes in float (the record is float): in the fixed-point build a Q-format root
  // costs about 200 instructions, VSQRT one.
  r.channel[kDlogPsiHat] = num::sqrt(num::to_float(num::norm2(s.observer.lam_hat))) * b.flux;
  r.channel[kDlogRsHat] = num::to_float(s.observer.rs.estimate) * b.impedance;
  r.channel[kDlogVdc] = num::to_float(s.vdc) * b.voltage;
  r.channel[kDlogFault] = static_cast<float>(s.fault);
  r.channel[kDlogState] = static_cast<float>(s.id);
  r.channel[kDlogTorqueRef] = num::to_float(s.torque_ref) * b.torque;
  r.channel[kDlogSpeedObserver] = num::to_float(s.observer.speed.estimate) * b.mech_speed;
  r.channel[kDlogValpha] = num::to_float(s.v_pending.re) * b.voltage;
  r.channel[kDlogVbeta] = num::to_float(s.v_pending.im) * b.voltage;
  r.channel[kDlogFluxModel] = num::to_float(s.flux_model.lam_r) * b.flux;
  r.channel[kDlogFluxRef] = num::to_float(s.flux_ref) * b.flux;
  r.channel[kDlogRsActive] = s.observer.rs.active ? 1.0f : 0.0f;
  r.channel[kDlogEpsN] = num::to_float(s.observer.speed.eps_n);
  r.channel[kDlogInnovation] = num::sqrt(num::to_float(s.observer.innovation_ratio_sq));
  r.channel[kDlogIdentifyStep] = static_cast<float>(s.identify.step);
  r.channel[kDlogIdentifyPercent] = s.identify.percent;
  return r;
}

}  // namespace fw
}  // namespace afo

#endif
