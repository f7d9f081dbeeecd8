#ifndef AFODRIVE_FIRMWARE_IDENTIFY_MAGNETISING_FIT_H
#define AFODRIVE_FIRMWARE_IDENTIFY_MAGNETISING_FIT_H
// The magnetising curve and Lm at the rated flux from the no-load test's points (docs/equations.md
// 13.3). SI, float; run once, after the last step.
#include <math.h>

#include "firmware/identify/identify_state.h"

namespace afo {
namespace fw {
namespace identify {

// The T circuit's leakage with equal leakages Lls = Llr = L_l from the AC test's terminal values
// (docs/equations.md 13.2): Ls = L_M + L_sgm, L_l = Ls - sqrt(L_M Ls). 0 if they are not valid.
inline float equal_leakage(const IdentifyResult& r) {
  const float ls = r.l_referred + r.l_sigma;
  const float l_l = ls - sqrtf(r.l_referred * ls);
  return l_l > 0.0f && r.l_referred > 0.0f ? l_l : 0.0f;
}

// The current at stator flux `psi_s` on the polynomial through the m points (psi_s_j, i_j),
// j = j0 .. j0 + m - 1, of the no-load test (Lagrange's form).
inline float curve_current_at(const IdentifyResult& r, int16_t j0, int16_t m, float psi_s) {
  float i = 0.0f;
  for (int16_t a = j0; a < j0 + m; ++a) {
    float w = 1.0f;
    for (int16_t b = j0; b < j0 + m; ++b)
      if (b != a) w *= (psi_s - r.sat_stator_flux[b]) / (r.sat_stator_flux[a] - r.sat_stator_flux[b]);
    i += w * r.sat_current[a];
  }
  return i;
}

// The first of the (up to) three of n increasing points nearest to psi_s (the end ones beyond
// the range), and their count m.
inline int16_t curve_nearest(const IdentifyResult& r, int16_t n, float psi_s, int16_t& m) {
  m = n >= 3 ? 3 : n;
  if (m < 3) return 0;
  int16_t k = 1;  // the first point above psi_s, or the last
  while (k < n - 1 && r.sat_stator_flux[k] < psi_s) ++k;
  const bool lower = k + 1 >= n || (k >= 2 && psi_s - r.sat_stator_flux[k - 2] < r.sat_stator_flux[k + 1] - psi_s);
  return static_cast<int16_t>(lower ? k - 2 : k - 1);
}

// The points in the order of their current (the rated level is measured last).
inline void sort_curve(IdentifyResult& r) {
  for (int16_t a = 1; a < r.no_load_levels; ++a) {
    for (int16_t b = a; b > 0 && r.sat_current[b] < r.sat_current[b - 1]; --b) {
      const float i = r.sat_current[b], ps = r.sat_stator_flux[b], pm = r.sat_flux[b];
      r.sat_current[b] = r.sat_current[b - 1];
      r.sat_stator_flux[b] = r.sat_stator_flux[b - 1];
      r.sat_flux[b] = r.sat_flux[b - 1];
      r.sat_current[b - 1] = i;
      r.sat_stator_flux[b - 1] = ps;
      r.sat_flux[b - 1] = pm;
    }
  }
}

// The rated point: where the measured stator flux (increasing with the current) equals the
// nameplate's no-load stator flux. The current there is the quadratic i(psi_s) through the three
// points nearest to it (the rated level was aimed at it, so this corrects only its small miss).
// psi_m = psi_s - L_l i and Lm = psi_m / i_m there. Sorts the points; returns kStatusBadNoLoad if
// they do not increase in current and in both fluxes, or Lm is not positive and finite;
// kStatusFluxNotReached if the highest point, at the rated current, stays below
// kNoLoadRatedReach x the rated flux (the nameplate's current or voltage is wrong: Lm is not
// extrapolated there); else kStatusValid.
const float kNoLoadRatedReach = 0.98f;
inline int16_t fit_magnetising_curve(IdentifyResult& r, float stator_flux_rated) {
  const int16_t n = r.no_load_levels;
  if (n < 2 || !(stator_flux_rated > 0.0f)) return static_cast<int16_t>(kStatusBadNoLoad);
  sort_curve(r);
  for (int16_t k = 1; k < n; ++k) {
    if (!(r.sat_current[k] > r.sat_current[k - 1]) || !(r.sat_flux[k] > r.sat_flux[k - 1]) ||
        !(r.sat_stator_flux[k] > r.sat_stator_flux[k - 1]))
      return static_cast<int16_t>(kStatusBadNoLoad);
  }
  if (!(r.sat_current[0] > 0.0f) || !(r.sat_flux[0] > 0.0f)) return static_cast<int16_t>(kStatusBadNoLoad);
  if (!(r.sat_stator_flux[n - 1] >= kNoLoadRatedReach * stator_flux_rated))
    return static_cast<int16_t>(kStatusFluxNotReached);
  int16_t m = 0;
  const int16_t j0 = curve_nearest(r, n, stator_flux_rated, m);
  const float i_rated = curve_current_at(r, j0, m, stator_flux_rated);
  r.rated_current = i_rated;
  r.rated_flux = stator_flux_rated - r.leakage * i_rated;
  r.lm = i_rated > 0.0f ? r.rated_flux / i_rated : 0.0f;
  return r.lm > 0.0f && r.lm < 1.0e6f ? static_cast<int16_t>(kStatusValid) : static_cast<int16_t>(kStatusBadNoLoad);
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
