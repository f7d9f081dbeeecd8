#ifndef AFODRIVE_NUMERIC_SCALAR_H
#define AFODRIVE_NUMERIC_SCALAR_H
// Scalar operations used by the firmware math, for the float backend.
//
// All target-side math (estimator/, control/, firmware/) is written over a scalar type T and calls
// only these functions (and +, -, *, / and comparisons), so a Q-format fixed-point type that
// provides the same overloads (numeric/fixed.h) replaces float without rewriting the math.
// Literals are written T(0.5f): identity for float, a conversion for fixed point.
#include <math.h>
#include <stdint.h>

namespace afo {
namespace num {

inline float sqrt(float x) { return ::sqrtf(x); }
inline float sin(float x) { return ::sinf(x); }
inline float cos(float x) { return ::cosf(x); }
inline float atan2(float y, float x) { return ::atan2f(y, x); }
inline float abs(float x) { return x < 0.0f ? -x : x; }
inline float to_float(float x) { return x; }

// step * n for an integer n (ADC codes): exact in fixed point (an integer multiply of the raw
// value), where converting n itself would saturate.
inline float times_int(float step, int32_t n) { return step * static_cast<float>(n); }

// Division that the fixed-point backend implements as a Q-format divide.
inline float div(float num, float den) { return num / den; }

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

// Non-finite check without <cmath> classification (not available in C++03 on every target):
// NaN fails x == x, and +-inf fails (x - x) == 0. Valid because no fast-math is used.
inline bool is_finite(float x) { return x == x && (x - x) == 0.0f; }

// Angle wrapped to [-pi, pi). One subtraction suffices for the per-period increments of the ISR,
// the loop covers any input.
template <typename T>
inline T wrap_pi(T angle) {
  const T pi = T(3.14159265358979f);
  const T two_pi = T(6.28318530717959f);
  while (!(angle < pi)) angle = angle - two_pi;
  while (angle < -pi) angle = angle + two_pi;
  return angle;
}

}  // namespace num
}  // namespace afo

#endif
