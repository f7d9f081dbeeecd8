// control/transforms.h: amplitude-invariant Clarke and Park (docs/equations.md section 0): known
// values, balanced sets, zero-sequence rejection and the round trips.
#include <gtest/gtest.h>

#include <cmath>

#include "control/transforms.h"

namespace {
using afo::num::Complex;
const float kPi = 3.14159265f;
const float kTol = 2e-6f;

// A balanced set of peak amplitude a at angle theta: (a cos th, a cos(th - 2pi/3), a cos(th + 2pi/3)).
void balanced(float a, float theta, float x[3]) {
  x[0] = a * std::cos(theta);
  x[1] = a * std::cos(theta - 2.0f * kPi / 3.0f);
  x[2] = a * std::cos(theta + 2.0f * kPi / 3.0f);
}

struct ClarkeCase {
  float a, b, c;
  float alpha, beta;
};
class ClarkeKnownValues : public testing::TestWithParam<ClarkeCase> {};
TEST_P(ClarkeKnownValues, Match) {
  const ClarkeCase k = GetParam();
  const Complex<float> x = afo::ctl::clarke(k.a, k.b, k.c);
  EXPECT_NEAR(x.re, k.alpha, kTol);
  EXPECT_NEAR(x.im, k.beta, kTol);
}
// (1, -1/2, -1/2) is the unit vector on phase a; (0, sqrt3/2, -sqrt3/2) on beta; a common offset
// (1, 1, 1) is zero sequence and vanishes.
INSTANTIATE_TEST_SUITE_P(Table, ClarkeKnownValues,
                         testing::Values(ClarkeCase{1.0f, -0.5f, -0.5f, 1.0f, 0.0f},
                                         ClarkeCase{0.0f, 0.866025404f, -0.866025404f, 0.0f, 1.0f},
                                         ClarkeCase{1.0f, 1.0f, 1.0f, 0.0f, 0.0f},
                                         ClarkeCase{2.0f, -1.0f, -1.0f, 2.0f, 0.0f},
                                         ClarkeCase{-0.5f, 1.0f, -0.5f, -0.5f, 0.866025404f}));

class Angles : public testing::TestWithParam<float> {};

// Amplitude invariance: a balanced set of amplitude a is the vector a e^{j theta}.
TEST_P(Angles, BalancedSetIsItsSpaceVector) {
  const float th = GetParam();
  float x[3];
  balanced(1.7f, th, x);
  const Complex<float> v = afo::ctl::clarke(x[0], x[1], x[2]);
  EXPECT_NEAR(v.re, 1.7f * std::cos(th), 4e-6f);
  EXPECT_NEAR(v.im, 1.7f * std::sin(th), 4e-6f);
}

// A zero-sequence offset on all three phases does not change the vector.
TEST_P(Angles, ZeroSequenceIsRejected) {
  float x[3];
  balanced(1.0f, GetParam(), x);
  const Complex<float> v = afo::ctl::clarke(x[0], x[1], x[2]);
  const Complex<float> w = afo::ctl::clarke(x[0] + 0.3f, x[1] + 0.3f, x[2] + 0.3f);
  EXPECT_NEAR(w.re, v.re, kTol);
  EXPECT_NEAR(w.im, v.im, kTol);
}

// inverse_clarke gives the balanced set (no zero sequence), and clarke inverts it.
TEST_P(Angles, InverseClarkeRoundTrip) {
  const float th = GetParam();
  const Complex<float> v(0.8f * std::cos(th), 0.8f * std::sin(th));
  float a, b, c;
  afo::ctl::inverse_clarke(v, a, b, c);
  float x[3];
  balanced(0.8f, th, x);
  EXPECT_NEAR(a, x[0], 4e-6f);
  EXPECT_NEAR(b, x[1], 4e-6f);
  EXPECT_NEAR(c, x[2], 4e-6f);
  EXPECT_NEAR(a + b + c, 0.0f, kTol);
  const Complex<float> back = afo::ctl::clarke(a, b, c);
  EXPECT_NEAR(back.re, v.re, kTol);
  EXPECT_NEAR(back.im, v.im, kTol);
}

// Park at the vector's own angle gives (|x|, 0); at theta + pi/2 it gives (0, -|x|); the inverse
// Park restores the stationary vector.
TEST_P(Angles, ParkKnownValuesAndRoundTrip) {
  const float th = GetParam();
  const Complex<float> x(1.3f * std::cos(th), 1.3f * std::sin(th));
  const Complex<float> on = afo::ctl::park(x, Complex<float>(std::cos(th), std::sin(th)));
  EXPECT_NEAR(on.re, 1.3f, 4e-6f);
  EXPECT_NEAR(on.im, 0.0f, 4e-6f);
  const Complex<float> ahead = afo::ctl::park(x, Complex<float>(std::cos(th + kPi / 2), std::sin(th + kPi / 2)));
  EXPECT_NEAR(ahead.re, 0.0f, 4e-6f);
  EXPECT_NEAR(ahead.im, -1.3f, 4e-6f);
  const Complex<float> u(std::cos(0.4f + th), std::sin(0.4f + th));
  const Complex<float> back = afo::ctl::inverse_park(afo::ctl::park(x, u), u);
  EXPECT_NEAR(back.re, x.re, 4e-6f);
  EXPECT_NEAR(back.im, x.im, 4e-6f);
}

INSTANTIATE_TEST_SUITE_P(Table, Angles, testing::Values(0.0f, 0.3f, 1.0f, 2.0944f, -2.5f, 3.1f));

}  // namespace
