#ifndef AFODRIVE_CONTROL_MAGNETISING_CURVE_H
#define AFODRIVE_CONTROL_MAGNETISING_CURVE_H
// Main-flux saturation as the firmware knows it (docs/equations.md 8.11): the magnetising current
// i_m(lam) for a rotor flux lam, piecewise linear through the origin and a short table of knots
// (lam_k, i_k), k = 0 .. points - 1, increasing in both; beyond the last knot the last segment
// continues. In steady state with the frame on the rotor flux the rotor current is along q, so the
// rotor flux is the magnetising flux's d component and |psi_m| = lam to within (L_lr i_rq / lam)^2 / 2
// (below 0.2 % at rated torque on motors/motulator_2p2kw.toml): i_d = i_m(lam). With no knots the
// machine is linear, i_d = lam / Lm, computed exactly as before the table existed.
#include <stdint.h>

#include "numeric/scalar.h"

namespace afo {
namespace ctl {

enum { kMagnetisingCurvePoints = 12 };  // the most knots a motor configuration carries

template <typename T>
struct MagnetisingCurveParams {
  int16_t points;                         // knots used, 0 = linear (lm_pu)
  T flux[kMagnetisingCurvePoints];        // lam_k [pu], increasing
  T current[kMagnetisingCurvePoints];     // i_k = i_m(lam_k) [pu], increasing
  // Segment k runs from knot k - 1 to knot k (segment 0 from the origin); the last one continues.
  T slope[kMagnetisingCurvePoints];       // (i_k - i_{k-1}) / (lam_k - lam_{k-1}) [pu current per pu flux]
  T inv_span[kMagnetisingCurvePoints];    // 1 / (lam_k - lam_{k-1}) [1/pu]: the fraction along segment k
  T lm_first;                             // lam_0 / i_0: the static inductance below the first knot [pu]
  MagnetisingCurveParams() : points(0), lm_first(T(0.0f)) {
    for (int16_t k = 0; k < kMagnetisingCurvePoints; ++k) {
      flux[k] = T(0.0f);
      current[k] = T(0.0f);
      slope[k] = T(0.0f);
      inv_span[k] = T(0.0f);
    }
  }
};

// The segment that holds lam: the first k with lam <= lam_k, or the last (bounded: points steps).
template <typename T>
inline int16_t curve_segment(const MagnetisingCurveParams<T>& c, T lam) {
  int16_t k = 0;
  while (k < c.points - 1 && lam > c.flux[k]) ++k;
  return k;
}

// i_m(lam) on the table's segment k (lam >= 0; below the first knot the line through the origin).
template <typename T>
inline T curve_current(const MagnetisingCurveParams<T>& c, int16_t k, T lam) {
  return c.current[k] + c.slope[k] * (lam - c.flux[k]);
}

// The d-axis current for the rotor flux lam [pu]: the curve's magnetising current, or lam / Lm
// (lm_pu) for a linear machine. Field weakening, the flux trim and the zero-frequency guard all
// reach the current reference through here (firmware/drive.h).
template <typename T>
inline T magnetising_current(const MagnetisingCurveParams<T>& c, T lm_pu, T lam) {
  if (c.points <= 0) return num::div(lam, lm_pu);
  const T a = num::max_of(lam, T(0.0f));
  return curve_current(c, curve_segment(c, a), a);
}

// The static inductance psi_m / i_m at the rotor flux lam [pu] (lam >= 0): with it, the linear
// model's steady state is the curve's (docs/equations.md 8.11).
template <typename T>
inline T static_inductance(const MagnetisingCurveParams<T>& c, int16_t k, T lam) {
  if (!(lam > c.flux[0])) return c.lm_first;
  return num::div(lam, curve_current(c, k, lam));
}

// Position of lam between knot k - 1 and knot k, in [0, 1] (knot -1 = knot 0: below the first
// knot the coefficients are those of knot 0).
template <typename T>
inline T curve_fraction(const MagnetisingCurveParams<T>& c, int16_t k, T lam) {
  if (k == 0) return T(1.0f);
  return num::clamp((lam - c.flux[k - 1]) * c.inv_span[k], T(0.0f), T(1.0f));
}

}  // namespace ctl
}  // namespace afo

#endif
