#ifndef AFODRIVE_FIRMWARE_PROTECTION_OPEN_PHASE_H
#define AFODRIVE_FIRMWARE_PROTECTION_OPEN_PHASE_H
//  12  open phase   for each phase k, the current reference projected on k against the measured
//                   phase current (docs/reliability.md, section 1). The reference is the one the
//                   current loop delivers, i_ref through the loop's designed first-order response
//                   (DriveState::i_ref_delivered): the speed PI's output carries the speed
//                   estimate's noise times its gain, which the 250 Hz current loop cannot follow
//                   sample by sample, and the raw reference's swings once counted a healthy phase
//                   near its zero crossing as open (motors/krause_2p2kw.toml, Fig. 12 profile,
//                   realistic sensors). Samples after a period at the voltage limit with the
//                   back-EMF above half of it change nothing (generic_2p2kw accelerating at its
//                   torque limit into field weakening tripped so). A sample with
//                   |i_ref,k| above
//                   protection.open_phase_current and |i_k| < 0.2 |i_ref,k| counts one,
//                   |i_k| > 0.5 |i_ref,k| resets the count; samples with a small reference do not
//                   change it (a phase current crosses zero twice per electrical period, and a
//                   standing current vector may leave one phase at zero forever). The phase is
//                   latched in DriveState::fault_channel. Runs while the gates are on.
#include "control/transforms.h"
#include "firmware/protection/trip.h"
#include "numeric/complex.h"

namespace afo {
namespace fw {

template <typename T>
struct DriveParams;

namespace protection {

// unit: e^{j theta_e} of this sample (the frame of s.i_ref). loop_limited: the current loop
// was at its voltage limit in the last period with more than half of it taken by the back-EMF,
// where the current cannot follow its reference at the designed response: the counts hold.
// Returns true if it tripped.
template <typename T>
inline bool open_phase_check(const DriveParams<T>& p, DriveState<T>& s, const num::Complex<T>& unit, bool loop_limited) {
  s.i_ref_delivered = s.i_ref_delivered + (s.i_ref - s.i_ref_delivered) * p.open_phase_filter;
  if (p.open_phase_steps <= 0) return false;
  T ref[3];
  ctl::inverse_clarke(ctl::inverse_park(s.i_ref_delivered, unit), ref[0], ref[1], ref[2]);
  for (int16_t k = 0; k < 3; ++k) {
    const T r = num::abs(ref[k]);
    const T m = num::abs(s.i_phase[k]);
    if (r > p.open_phase_current && !loop_limited) {
      if (m < T(0.2f) * r) ++s.open_phase_count[k];
      else if (m > T(0.5f) * r) s.open_phase_count[k] = 0;
    }
    if (s.open_phase_count[k] >= p.open_phase_steps) {
      trip_channel(s, kFaultOpenPhase, k);
      return true;
    }
  }
  return false;
}

template <typename T>
inline void reset_open_phase(DriveState<T>& s) {
  for (int k = 0; k < 3; ++k) s.open_phase_count[k] = 0;
}

}  // namespace protection
}  // namespace fw
}  // namespace afo

#endif
