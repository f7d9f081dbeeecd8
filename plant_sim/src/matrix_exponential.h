#pragma once
// e^A of a small real matrix by the (6,6) Pade approximant with scaling and squaring: A / 2^s
// with ||A / 2^s||_1 <= 1/2, where the approximant's relative error is below 1e-17 (its
// truncation term c A^13, c = 6!^2 / (12! 13!) = 1.7e-13, times 0.5^13), then squared s times.
// Used by the linearised exponential step (linearised_step.cpp) on the stiff iron-loss form,
// where ||A h|| reaches 1e2 and a Taylor series does not converge in double precision.
#include <Eigen/Dense>
#include <cmath>

namespace afo::plant {

// Fixed-capacity matrices (no heap): the augmented electrical system has at most 18 rows.
constexpr int kMaxAugmented = 18;
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxAugmented, kMaxAugmented>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAugmented, 1>;

inline SmallMatrix matrix_exponential(const SmallMatrix& a) {
  // c_k = (2p - k)! p! / ((2p)! k! (p - k)!), p = 6.
  constexpr double c[7] = {1.0, 0.5, 5.0 / 44.0, 1.0 / 66.0, 1.0 / 792.0, 1.0 / 15840.0, 1.0 / 665280.0};
  const double norm = a.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const SmallMatrix x = a * std::ldexp(1.0, -squarings);
  const int n = static_cast<int>(a.rows());
  const SmallMatrix id = SmallMatrix::Identity(n, n);
  const SmallMatrix x2 = x * x;
  const SmallMatrix x4 = x2 * x2;
  const SmallMatrix x6 = x4 * x2;
  const SmallMatrix u = x * (c[1] * id + c[3] * x2 + c[5] * x4);
  const SmallMatrix v = c[0] * id + c[2] * x2 + c[4] * x4 + c[6] * x6;
  SmallMatrix r = (v - u).partialPivLu().solve(v + u);
  for (int k = 0; k < squarings; ++k) r = r * r;
  return r;
}

}  // namespace afo::plant
