#ifndef AFODRIVE_NUMERIC_SCALAR_H
#define AFODRIVE_NUMERIC_SCALAR_H
// Scalar operations used by the firmware math, and their float backend.
//
// All target-side math (estimator/, control/, firmware/) is written over a scalar type T and calls
// only these functions (and +, -, *, / and comparisons), so a Q-format fixed-point type that
// specialises ScalarOps (numeric/fixed.h) replaces float without rewriting the math.
// Literals are written T(0.5f): identity for float, a conversion for fixed point.
#include <math.h>
#include <stdint.h>

namespace afo {
namespace num {

// The operations every scalar type of the firmware math provides, as a traits class: the math
// calls num::sqrt(x), num::sin_cos(theta, s, c), ... below, which forward to ScalarOps<T>. A
// class template is looked up where the math is instantiated, not where it is defined, so the
// order of the includes does not matter (fixed.h may come before or after the firmware headers),
// and a type without a specialisation (double, say) fails to compile instead of silently
// converting to float. numeric/fixed.h specialises it for Fixed<Q>.
template <typename T>
struct ScalarOps;

template <>
struct ScalarOps<float> {
  // sqrtf and fabsf are C99, not C++03: in a strict C++03 build GCC does not know them as
  // builtins and calls newlib's sqrtf (errno handling, about 25 instructions) instead of emitting
  // VSQRT. The builtins give the same correctly rounded results as the library functions.
#if defined(__GNUC__) && !defined(__TI_COMPILER_VERSION__)
  static float sqrt(float x) { return __builtin_sqrtf(x); }
  static float abs(float x) { return __builtin_fabsf(x); }
#else
  static float sqrt(float x) { return ::sqrtf(x); }
  static float abs(float x) { return ::fabsf(x); }
#endif
  // sin and cos of one angle [rad], together: the ISR needs both for every rotation.
  // Our own polynomial, not libm's sinf/cosf, for two reasons:
  //  - every target computes the same bits: the float build on the Cortex-M4F (newlib) and on
  //    the PC (glibc) is then bit-identical, so the processor-in-the-loop replay can be compared
  //    number for number (tests/pil); with libm it left the recorded trajectory after a few
  //    thousand ISRs;
  //  - it costs a fraction of two libm calls (one range reduction, no argument checks).
  // Method: nearest quadrant k = round(theta 2/pi), r = theta - k pi/2 by a two-part
  // (Cody-Waite) pi/2, so r is exact to about 1e-9 rad for |theta| up to a few turns; then
  // Cephes' single precision minimax polynomials on |r| <= pi/4 (sin: degree 7 odd, cos: degree 8
  // even). Error below 1.2e-7 for |theta| <= 64 rad (tests/numeric/test_sin_cos.cpp). The ISR's
  // angles are wrapped to [-pi, pi); a non-finite or huge angle (|theta| >= 1e6) gives sin 0,
  // cos 1 instead of an undefined float-to-integer conversion.
  static void sin_cos(float theta, float& s, float& c) {
    if (!(theta < 1.0e6f && theta > -1.0e6f)) theta = 0.0f;
    const float two_over_pi = 0.636619772f;
    const int32_t k = static_cast<int32_t>(theta * two_over_pi + (theta < 0.0f ? -0.5f : 0.5f));
    const float kf = static_cast<float>(k);
    const float pi_2_hi = 1.5703125f;               // 8 significant bits: kf * pi_2_hi is exact
    const float pi_2_lo = 4.83826794897e-4f;        // pi/2 - pi_2_hi
    const float r = (theta - kf * pi_2_hi) - kf * pi_2_lo;
    const float z = r * r;
    const float sin_r = r + r * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
    const float cos_r = 1.0f - 0.5f * z + z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
    switch (k & 3) {
      case 0: s = sin_r; c = cos_r; break;
      case 1: s = cos_r; c = -sin_r; break;
      case 2: s = -sin_r; c = -cos_r; break;
      default: s = -cos_r; c = sin_r; break;
    }
  }
  static float atan2(float y, float x) { return ::atan2f(y, x); }
  static float to_float(float x) { return x; }
  static float times_int(float step, int32_t n) { return step * static_cast<float>(n); }
  static float div(float num, float den) { return num / den; }
  // Non-finite check without <cmath> classification (not available in C++03 on every target):
  // x - x is 0 for a finite x and NaN for a NaN or an infinity (inf - inf), and NaN == 0 is false:
  // one compare. Valid because no fast-math is used.
  static bool is_finite(float x) { return (x - x) == 0.0f; }
  // x - 2 pi round(x / 2 pi) for any x, in a fixed number of operations (wrap_pi below): within
  // 2e-4 rad of [-pi, pi] for |x| < 1e6 rad (two-part 2 pi: 6.25 has 5 significant bits, so
  // k * 6.25 is exact for the k < 2^19 of that range). A NaN, an infinity or |x| >= 1e6 rad (no
  // meaningful angle in float: its resolution there is 0.06 rad) gives 0.
  static float reduce_angle(float x) {
    if (!(x < 1.0e6f && x > -1.0e6f)) return 0.0f;
    const float inv_two_pi = 0.159154943f;
    const int32_t k = static_cast<int32_t>(x * inv_two_pi + (x < 0.0f ? -0.5f : 0.5f));
    const float kf = static_cast<float>(k);
    const float two_pi_hi = 6.25f;
    const float two_pi_lo = 3.31853071796e-2f;  // 2 pi - two_pi_hi
    return (x - kf * two_pi_hi) - kf * two_pi_lo;
  }
};

template <typename T>
inline T sqrt(T x) {
  return ScalarOps<T>::sqrt(x);
}
// |x|; for fixed point saturating (abs(min) = max).
template <typename T>
inline T abs(T x) {
  return ScalarOps<T>::abs(x);
}
template <typename T>
inline void sin_cos(T theta, T& s, T& c) {
  ScalarOps<T>::sin_cos(theta, s, c);
}
template <typename T>
inline T sin(T x) {
  T s, c;
  sin_cos(x, s, c);
  return s;
}
template <typename T>
inline T cos(T x) {
  T s, c;
  sin_cos(x, s, c);
  return c;
}
template <typename T>
inline T atan2(T y, T x) {
  return ScalarOps<T>::atan2(y, x);
}
template <typename T>
inline float to_float(T x) {
  return ScalarOps<T>::to_float(x);
}
// step * n for an integer n (ADC codes): exact in fixed point (an integer multiply of the raw
// value), where converting n itself would saturate.
template <typename T>
inline T times_int(T step, int32_t n) {
  return ScalarOps<T>::times_int(step, n);
}
// Division that the fixed-point backend implements as a Q-format divide.
template <typename T>
inline T div(T num, T den) {
  return ScalarOps<T>::div(num, den);
}
template <typename T>
inline bool is_finite(T x) {
  return ScalarOps<T>::is_finite(x);
}

// x limited to [lo, hi]; lo <= hi is the caller's contract.
template <typename T>
inline T clamp(T x, T lo, T hi) {
  return x < lo ? lo : (hi < x ? hi : x);
}
template <typename T>
inline T min_of(T a, T b) {
  return b < a ? b : a;
}
template <typename T>
inline T max_of(T a, T b) {
  return a < b ? b : a;
}

// Angle wrapped to [-pi, pi), in a bounded number of operations for any input (the ISR must
// return for any input, NaN included: docs/reliability.md). One step of 2 pi covers the ISR's
// per-period increments; anything further out (an encoder glitch, a corrupted state) goes through
// ScalarOps<T>::reduce_angle, a range reduction with a fixed number of operations, and one more
// step. A non-finite float angle gives 0.
template <typename T>
inline T wrap_pi(T angle) {
  const T pi = T(3.14159265358979f);
  const T two_pi = T(6.28318530717959f);
  // Inside the range nothing changes: two compares on the common path.
  if (angle < pi && !(angle < -pi)) return angle;
  if (!(angle < pi)) angle = angle - two_pi;
  else if (angle < -pi) angle = angle + two_pi;
  if (angle < pi && !(angle < -pi)) return angle;
  angle = ScalarOps<T>::reduce_angle(angle);
  if (!(angle < pi)) angle = angle - two_pi;
  else if (angle < -pi) angle = angle + two_pi;
  return angle;
}

}  // namespace num
}  // namespace afo

#endif
