#pragma once
// 2x2 complex algebra for the gain-design tests: the observer matrix F = A_hat + [k_c; k_f] C in
// the stationary frame (docs/equations.md section 3), its eigenvalues, and the synchronous-frame
// error matrix M = F - j w_e I of section 7.3. Continuous model (h = 1 s, unit bases), so every
// rate is in 1/s and every speed in rad/s electrical.
#include <algorithm>
#include <array>
#include <complex>

#include "../common/observer_fixture.h"
#include "estimator/observer_gain.h"

namespace afo::test {

using cd = std::complex<double>;
struct Matrix2 {
  cd f11, f12, f21, f22;
};

inline cd to_cd(const num::Complex<float>& z) { return cd(z.re, z.im); }

// The motor's own matrix A at rotor speed w_r (gain zero) and rs [pu of the unit base = ohm].
inline Matrix2 motor_matrix(const est::ObserverModel<float>& m, double rs, double w_r) {
  const cd j(0, 1);
  return {cd(-(rs * m.rs_to_gamma + m.r_r)), cd(m.a2) - j * (m.n * w_r), cd(m.a4), cd(m.a5) + j * w_r};
}

inline Matrix2 observer_matrix(const est::ObserverModel<float>& m, double rs, double w_r,
                               const est::ObserverGain<float>& g) {
  Matrix2 f = motor_matrix(m, rs, w_r);
  f.f11 += to_cd(g.current_row);
  f.f21 += to_cd(g.flux_row);
  return f;
}

// The product's (stabilised) gain at pole factor k, slip margin S and rotor speed w_r.
inline est::ObserverGain<float> product_gain(const est::ObserverModel<float>& m, double k, double slip_margin, double w_r) {
  const est::ObserverGainPlan<float> plan =
      est::plan_observer_gain(m, m.rs_nominal, static_cast<float>(k), static_cast<float>(slip_margin));
  return est::observer_gain(plan, static_cast<float>(w_r));
}

inline std::array<cd, 2> eigenvalues(const Matrix2& a) {
  const cd mean = 0.5 * (a.f11 + a.f22), half = 0.5 * (a.f11 - a.f22);
  const cd root = std::sqrt(half * half + a.f12 * a.f21);
  return {mean + root, mean - root};
}

// Largest distance between two eigenvalue pairs, matched either way round.
inline double eigen_distance(const std::array<cd, 2>& a, const std::array<cd, 2>& b) {
  return std::min(std::max(std::abs(a[0] - b[0]), std::abs(a[1] - b[1])),
                  std::max(std::abs(a[0] - b[1]), std::abs(a[1] - b[0])));
}

inline cd det_sync(const Matrix2& f, double w_e) {
  const cd jw(0, w_e);
  return (f.f11 - jw) * (f.f22 - jw) - f.f12 * f.f21;
}

}  // namespace afo::test
