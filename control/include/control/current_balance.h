#ifndef AFODRIVE_CONTROL_CURRENT_BALANCE_H
#define AFODRIVE_CONTROL_CURRENT_BALANCE_H
// Online estimate of the current sensors' gain mismatch from the three-wire constraint.
//
// With measured phase currents i_k^m = (1 + g_k) i_k (offsets calibrated at standstill) the
// amplitude-invariant Clarke transform of the three measurements is
//   i_s^m = (1 + g_mean) i_s + (c / 3) conj(i_s),       c = sum_k g_k a^-k,  a = e^{j 2 pi / 3},
// i.e. a negative-sequence error that a low-speed estimator sees as a ripple at twice the stator
// frequency. Because the true phase currents of a three-wire machine sum to zero, the sum of
// the measurements carries c directly:
//   z = i_a^m + i_b^m + i_c^m = sum_k g_k i_k = Re(c i_s) = c_re i_alpha - c_im i_beta,
// plus what is left of the offsets (a constant z_0) and noise. A normalised LMS on z identifies c
// and z_0 while the current vector rotates, and the correction i_s = i_s^m - (c / 3) conj(i_s^m)
// removes the negative-sequence error to first order. The common gain g_mean (a scale error of
// all three channels) is not observable from the sum and stays.
//
// c and z_0 are held multiplied by kCurrentBalanceScale (64): an NLMS increment of c is a few
// 1e-6, a few tens of LSB in Q24, and the multiply's truncation towards minus infinity would bias
// it by half an LSB per ISR (measured in Q24 before the scaling: c drifting to 1e-3 in ideal
// runs, 0.3 of the true mismatch); scaled, the increments are thousands of LSB.
#include "numeric/complex.h"

namespace afo {
namespace ctl {

enum { kCurrentBalanceScale = 64 };

template <typename T>
struct CurrentBalanceParams {
  bool enabled;
  T step;            // kCurrentBalanceScale x the NLMS step mu (mu about 2 h / tau, time constant tau)
  T offset_step;     // kCurrentBalanceScale x h / tau, for z_0
  T min_current_sq;  // |i_s|^2 below which c is not adapted [pu^2]
  T limit;           // bound on |c_re|, |c_im| (a few per cent: beyond that a sensor is broken), scaled
  T significant;     // the correction is applied once |c_re| or |c_im| exceeds this, scaled
};

template <typename T>
struct CurrentBalanceState {
  num::Complex<T> c;  // kCurrentBalanceScale x the estimate of sum_k g_k a^-k
  T z0;               // kCurrentBalanceScale x the zero-sequence constant (offset residual) [pu]
  bool significant;   // c stands out of its noise: the correction applies (derived from c by the update)
  CurrentBalanceState() : z0(T(0.0f)), significant(false) {}
};

// One NLMS step on the measured phase currents i (pu) and their Clarke transform i_ab.
template <typename T>
inline void current_balance_update(const CurrentBalanceParams<T>& p, CurrentBalanceState<T>& s, const T i[3],
                                   const num::Complex<T>& i_ab) {
  if (!p.enabled) return;
  const T z = i[0] + i[1] + i[2];
  const T r = z - (s.c.re * i_ab.re - s.c.im * i_ab.im + s.z0) * T(1.0f / kCurrentBalanceScale);
  s.z0 = s.z0 + p.offset_step * r;
  const T n2 = num::norm2(i_ab);
  if (n2 < p.min_current_sq) return;
  const T g = num::div(p.step, n2) * r;
  s.c.re = num::clamp(s.c.re + g * i_ab.re, -p.limit, p.limit);
  s.c.im = num::clamp(s.c.im - g * i_ab.im, -p.limit, p.limit);
  // Decided here, where c moves (a slow task in the drive), not in every correction.
  s.significant = num::max_of(num::abs(s.c.re), num::abs(s.c.im)) > p.significant;
}

// i_ab - (c / 3) conj(i_ab), once the estimate stands out of its own noise (with matched
// sensors the estimate wanders by about 1e-4 and a correction would only add that noise).
template <typename T>
inline num::Complex<T> current_balance_correct(const CurrentBalanceParams<T>& p, const CurrentBalanceState<T>& s,
                                               const num::Complex<T>& i_ab) {
  if (!p.enabled || !s.significant) return i_ab;
  const T third = T(1.0f / (3.0f * kCurrentBalanceScale));  // c / 3 with c held scaled
  return num::Complex<T>(i_ab.re - third * (s.c.re * i_ab.re + s.c.im * i_ab.im),
                         i_ab.im - third * (s.c.im * i_ab.re - s.c.re * i_ab.im));
}

}  // namespace ctl
}  // namespace afo

#endif
