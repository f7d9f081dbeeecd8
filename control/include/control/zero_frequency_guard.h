#ifndef AFODRIVE_CONTROL_ZERO_FREQUENCY_GUARD_H
#define AFODRIVE_CONTROL_ZERO_FREQUENCY_GUARD_H
// Keeps a regenerating drive off zero stator frequency, where the speed is unobservable
// (docs/equations.md 8.10).
//
// In steady state omega_e = omega_r + omega_s0 / x, with omega_s0 = c T* the slip of the torque
// reference at rated flux and x = (lam / lam_rated)^2: at a given torque and speed the slip moves
// with the flux. Regenerating (omega_s0 and omega_r of opposite sign) the stator frequency is zero
// at |omega_r| = |omega_s0|. Near that point the guard lowers the flux so that the stator
// frequency stays a fraction k of the slip away from zero on the slip's side (the slip branch):
//   x = |omega_s0| / (|omega_r| + k |omega_s0|)      ->  omega_e = sign(omega_s0) k |omega_s0|
// Above |omega_r| = (1 + 3k/2) |omega_s0| rated flux puts the stator frequency more than k of the
// slip away on the rotor's side, and the guard hands over to it (rated flux) until |omega_r| falls
// below (1 + k) |omega_s0| (hysteresis; the lowest flux, at the hand-over, is
// 1 / sqrt(1 + 5k/2) of rated). A continuous flux rule cannot do this: omega_e would then be
// continuous in the speed and pass through zero somewhere. The torque and the speed enter through
// a first-order low-pass with the rotor time constant (the flux cannot follow faster): with the
// ISR-rate noise of the estimate (realistic: +-0.8 rad/s mech at 0.9 N m) the unfiltered rule
// switched between its branches inside the hysteresis and its mean flux put omega_e back at zero.
#include "numeric/scalar.h"

namespace afo {
namespace ctl {

template <typename T>
struct ZeroFrequencyParams {
  T slip_per_torque;  // c: slip at rated flux per torque, electrical [pu per pu]
  T margin;           // k: the stator frequency kept on the slip side, fraction of the slip; 0 = off
  T hand_over;        // 1 + 3k/2: to the rotor's side above this |omega_r| / |omega_s0|
  T release;          // 1 + k: back to the slip branch below it
  T band_start;       // 1 - k: below this |omega_r| / |omega_s0| the slip branch keeps rated flux
  T min_slip;         // the guard acts only above this |omega_s0| [pu]: at light load the zero point
                      // is near standstill, where the zero-speed hold needs rated flux
  T filter;           // 1 - exp(-h / T_r): the inputs' low-pass per step
};

template <typename T>
struct ZeroFrequencyState {
  bool rotor_side;  // past the hand-over: rated flux, omega_e on the rotor's side
  T torque;         // low-passed torque reference [pu]
  T omega_r;        // low-passed speed estimate, electrical [pu]
  ZeroFrequencyState() : rotor_side(false), torque(T(0.0f)), omega_r(T(0.0f)) {}
};

// torque_ref: torque reference [pu]; omega_r: rotor speed estimate, electrical [pu]. Returns the
// largest flux the guard allows, relative to rated (1 = no limit).
template <typename T>
inline T zero_frequency_flux(const ZeroFrequencyParams<T>& p, ZeroFrequencyState<T>& s, T torque_ref, T omega_r) {
  const T one = T(1.0f);
  if (!(p.margin > T(0.0f))) return one;
  // A non-finite input is not integrated (it would stay in the filter for ever).
  if (num::abs(torque_ref) < T(100.0f) && num::abs(omega_r) < T(100.0f)) {
    s.torque = s.torque + p.filter * (torque_ref - s.torque);
    s.omega_r = s.omega_r + p.filter * (omega_r - s.omega_r);
  }
  const T slip = p.slip_per_torque * s.torque;
  const T a_slip = num::abs(slip);
  const T a_speed = num::abs(s.omega_r);
  const bool regenerating = slip * s.omega_r < T(0.0f) && a_slip > p.min_slip;
  if (!regenerating || a_speed < p.release * a_slip) s.rotor_side = false;
  else if (a_speed > p.hand_over * a_slip) s.rotor_side = true;
  if (!regenerating || s.rotor_side) return one;
  const T x = num::div(a_slip, a_speed + p.margin * a_slip);  // regenerating: both are non-zero
  if (!(x < one)) return one;
  return num::sqrt(x);
}

// True while the drive regenerates in the guard's band, (1 - k) |omega_s0| < |omega_r| <
// (1 + 3k/2) |omega_s0| with the slip above min_slip against the rotation, from the unfiltered
// torque reference and speed estimate (the guard's own inputs lag by T_r). There the flux
// reference is a function of the speed estimate, and the stator frequency is at most (3k/2)
// |omega_s0| from zero, where the estimator's slowest mode decays over seconds: the Rs law's
// quasi-steady, fixed-flux linearisation (estimator/rs_adaptation.h) does not hold, and it takes
// the decaying speed error for an Rs error (docs/equations.md 8.10). The Rs law freezes there.
template <typename T>
inline bool zero_frequency_band(const ZeroFrequencyParams<T>& p, T torque_ref, T omega_r) {
  if (!(p.margin > T(0.0f))) return false;
  const T slip = p.slip_per_torque * torque_ref;
  const T a_slip = num::abs(slip);
  const T a_speed = num::abs(omega_r);
  return slip * omega_r < T(0.0f) && a_slip > p.min_slip && a_speed > p.band_start * a_slip &&
         a_speed < p.hand_over * a_slip;
}

}  // namespace ctl
}  // namespace afo

#endif
