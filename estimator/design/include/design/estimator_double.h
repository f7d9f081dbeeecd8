#pragma once
// The estimator headers are templates over the scalar T and call num::div, num::sqrt, ... through
// num::ScalarOps<T> (numeric/scalar.h). The design tool evaluates them in double: this header
// provides ScalarOps<double> (host only; target code has no double). Without it an instantiation
// over double fails to compile, whatever the include order.
#include <cmath>

#include "numeric/scalar.h"

namespace afo {
namespace num {
template <>
struct ScalarOps<double> {
  static double sqrt(double x) { return std::sqrt(x); }
  static double abs(double x) { return std::fabs(x); }
  static void sin_cos(double x, double& s, double& c) {
    s = std::sin(x);
    c = std::cos(x);
  }
  static double atan2(double y, double x) { return std::atan2(y, x); }
  static float to_float(double x) { return static_cast<float>(x); }
  static double times_int(double step, int32_t n) { return step * static_cast<double>(n); }
  static double div(double a, double b) { return a / b; }
  static bool is_finite(double x) { return std::isfinite(x); }
};
}  // namespace num
}  // namespace afo

#include "estimator/observer_gain.h"
#include "estimator/observer_model.h"
#include "estimator_research/observer_gain_designs.h"
