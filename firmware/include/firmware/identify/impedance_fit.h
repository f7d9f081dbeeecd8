#ifndef AFODRIVE_FIRMWARE_IDENTIFY_IMPEDANCE_FIT_H
#define AFODRIVE_FIRMWARE_IDENTIFY_IMPEDANCE_FIT_H
// The transient inductance and the rotor resistance from the AC test's two impedances and the
// DC test's Rs (docs/equations.md 13.2). SI, float; run once, after the last step.
#include <math.h>

#include "firmware/identify/identify_state.h"

namespace afo {
namespace fw {
namespace identify {

enum { kImpedanceFitIterations = 6 };

// The standstill impedance of the inverse-Gamma circuit (exact for the T circuit):
//   Z(j w) = Rs + j w L_sgm + (j w L_M R_R) / (R_R + j w L_M),
// so Y(w) = 1 / (Z - Rs - j w L_sgm) = 1 / R_R + 1 / (j w L_M). The low frequency's Y gives R_R
// and L_M for a given L_sgm; the high frequency's reactance less the rotor branch's gives L_sgm.
// A fixed-point iteration from L_sgm = Im Z_high / w_high (the branch's reactance at the high
// frequency is L_M / (1 + (w T_r)^2) of w L_M, a correction of a few per mille) converges in a
// few steps. Returns false if a value comes out non-positive or non-finite.
inline bool fit_transient_and_rotor(IdentifyResult& r) {
  const float wh = r.ac_omega[kAcHigh], wl = r.ac_omega[kAcLow];
  if (!(wh > 0.0f) || !(wl > 0.0f)) return false;
  float l_sgm = r.z_im[kAcHigh] / wh, r_r = 0.0f, l_m = 0.0f;
  for (int16_t k = 0; k < kImpedanceFitIterations; ++k) {
    const float a = r.z_re[kAcLow] - r.rs, b = r.z_im[kAcLow] - wl * l_sgm;
    const float den = a * a + b * b;
    if (!(den > 0.0f)) return false;
    const float y_re = a / den, y_im = -b / den;
    if (!(y_re > 0.0f) || !(y_im < 0.0f)) return false;
    r_r = 1.0f / y_re;
    l_m = -1.0f / (wl * y_im);
    // The rotor branch at the high frequency: j w L_M R_R / (R_R + j w L_M), imaginary part.
    const float x = wh * l_m;
    const float branch_im = x * r_r * r_r / (r_r * r_r + x * x);
    l_sgm = (r.z_im[kAcHigh] - branch_im) / wh;
  }
  r.l_sigma = l_sgm;
  r.r_referred = r_r;
  r.l_referred = l_m;
  // A T circuit with the same terminals, Lls = Llr: Ls = Lr = L_M + L_sgm, Rr = R_R Ls / L_M.
  r.rr = r_r * (l_m + l_sgm) / l_m;
  return l_sgm > 0.0f && r_r > 0.0f && l_m > 0.0f && r.rr == r.rr;
}

}  // namespace identify
}  // namespace fw
}  // namespace afo

#endif
