#pragma once
// The estimator headers are templates over the scalar T and call num::div, num::sqrt, ... The
// numeric core only declares the float overloads, and a qualified call inside a template is
// resolved against the declarations visible at the template's definition. So the double
// overloads must be declared before estimator/observer_gain.h is included, or T = double would
// silently divide in float. Include the estimator through this header in the design tool.
#include <cmath>

#include "numeric/scalar.h"

namespace afo {
namespace num {
inline double sqrt(double x) { return std::sqrt(x); }
inline double sin(double x) { return std::sin(x); }
inline double cos(double x) { return std::cos(x); }
inline void sin_cos(double x, double& s, double& c) {
  s = std::sin(x);
  c = std::cos(x);
}
inline double times_int(double step, int32_t n) { return step * static_cast<double>(n); }
inline double atan2(double y, double x) { return std::atan2(y, x); }
inline double abs(double x) { return x < 0.0 ? -x : x; }
inline double div(double a, double b) { return a / b; }
inline bool is_finite(double x) { return std::isfinite(x); }
}  // namespace num
}  // namespace afo

#include "estimator/observer_gain.h"
#include "estimator/observer_model.h"
