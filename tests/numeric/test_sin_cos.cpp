// Float sin/cos of the firmware math (numeric/scalar.h num::sin_cos) against long-double libm.
// The ISR's angles lie in [-pi, pi); the test covers a few turns either side, the quadrant
// boundaries, and the guard for non-finite and huge inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "numeric/complex.h"
#include "numeric/scalar.h"

namespace {
using afo::num::sin_cos;

// Largest error of sin and cos over [lo, hi] on an n-point grid.
double max_error(double lo, double hi, int n) {
  double worst = 0.0;
  for (int i = 0; i <= n; ++i) {
    const float theta = static_cast<float>(lo + (hi - lo) * i / n);
    float s = 0.0f, c = 0.0f;
    sin_cos(theta, s, c);
    const long double t = theta;  // the exact value of the float argument
    worst = std::max(worst, static_cast<double>(std::fabs(s - std::sin(t))));
    worst = std::max(worst, static_cast<double>(std::fabs(c - std::cos(t))));
  }
  return worst;
}

TEST(FloatSinCos, AccurateOverTheIsrRange) {
  const double e = max_error(-M_PI, M_PI, 400000);
  RecordProperty("max_error_pi", std::to_string(e));
  EXPECT_LT(e, 1.2e-7);
}

TEST(FloatSinCos, AccurateOverSeveralTurns) { EXPECT_LT(max_error(-64.0, 64.0, 400000), 1.2e-7); }

TEST(FloatSinCos, QuadrantBoundariesAndSigns) {
  const float pi = 3.14159265358979f;
  const float cases[] = {0.0f, pi / 4, pi / 2, 3 * pi / 4, pi, -pi / 4, -pi / 2, -3 * pi / 4, -pi};
  for (float theta : cases) {
    for (float d : {-1e-6f, 0.0f, 1e-6f}) {
      const float t = theta + d;
      float s = 0.0f, c = 0.0f;
      sin_cos(t, s, c);
      EXPECT_NEAR(s, std::sin(static_cast<double>(t)), 1.2e-7) << "theta " << t;
      EXPECT_NEAR(c, std::cos(static_cast<double>(t)), 1.2e-7) << "theta " << t;
      EXPECT_LE(std::fabs(s), 1.0f);
      EXPECT_LE(std::fabs(c), 1.0f);
    }
  }
  // sin and cos agree with the single-function forms and with unit_vector.
  const afo::num::Complex<float> u = afo::num::unit_vector(0.7f);
  EXPECT_EQ(u.re, afo::num::cos(0.7f));
  EXPECT_EQ(u.im, afo::num::sin(0.7f));
}

TEST(FloatSinCos, NonFiniteAndHugeAnglesGiveTheZeroAngle) {
  for (float t : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                  -std::numeric_limits<float>::infinity(), 3.0e9f, -1.0e7f}) {
    float s = 5.0f, c = 5.0f;
    sin_cos(t, s, c);
    EXPECT_EQ(s, 0.0f);
    EXPECT_EQ(c, 1.0f);
  }
}
}  // namespace
