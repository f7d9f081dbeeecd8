// The product's observer gain (estimator/observer_gain.h, the stabilised design) against its
// closed form, docs/equations.md sections 7.2 and 7.3, computed here in double from the motor in
// SI: K1, K2, H1 of the pole placement at pole factor k, and the speed term
//   K2 + n H2 = T_r d w_r beta,   d = K1 + n H1 - gamma,   c = gamma - K1 + 1/(sigma T_r),
//   beta = 1 for |w_r| <= S,  clamp(1 - (1 - S/|w_r|) c/(-d), 0, 1) above,  S = m slip_max,
// at speeds below, inside and above the blend, for the product's k = 1 and for k = 1.5.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "estimator/observer_gain.h"
#include "firmware/drive_params.h"
#include "hal_host/scenario.h"

namespace {

TEST(ObserverGain, StabilisedDesignMatchesItsClosedForm) {
  for (float k : {1.0f, 1.5f}) {
    auto sc = afo::host::load_scenario(std::string(AFO_SOURCE_DIR) + "/scenarios/default.toml");
    sc.drive.estimator.pole_factor = k;
    const auto p = afo::fw::make_drive_params<float>(sc.drive);
    const auto& m = sc.drive.motor;
    const double h = 1.0 / sc.drive.board.pwm_frequency;
    // SI coefficients (docs/equations.md section 1).
    const double l_sigma = double(m.ls) - double(m.lm) * m.lm / m.lr, t_r = double(m.lr) / m.rr;
    const double sigma = 1.0 - double(m.lm) * m.lm / (double(m.ls) * m.lr);
    const double n = m.lm / (m.lr * l_sigma), gamma = m.rs / l_sigma, a4 = m.lm / t_r, a5 = -1.0 / t_r;
    const double a1 = -(gamma + n * a4);
    const double k1 = (k - 1.0) * (a1 + a5);
    const double h1 = (k * k - 1.0) * a4 + (k - 1.0) * (k * a1 - a5) / n;
    const double d = k1 + n * h1 - gamma, c = gamma - k1 + 1.0 / (sigma * t_r);
    const double slip_max = m.rr * sc.drive.control.torque_limit / (1.5 * m.pole_pairs * m.rated_flux * m.rated_flux);
    const double s_bound = sc.drive.estimator.slip_margin * slip_max;  // [rad/s electrical]
    const auto plan = afo::est::plan_observer_gain(p.observer.model, p.rs_nominal, p.observer.pole_factor,
                                                   p.observer.slip_margin_step);
    const double n_pu = p.observer.model.n;  // n' = n psi_b / I_b: the per-unit H rows carry 1/n'
    for (double w : {0.0, 10.0, -30.0, 46.0, 60.0, -80.0, 109.0, 200.0, -600.0}) {  // [rad/s electrical]
      const double beta = std::fabs(w) <= s_bound ? 1.0
                          : d >= 0.0             ? 1.0
                                                 : std::clamp(1.0 - (1.0 - s_bound / std::fabs(w)) * c / -d, 0.0, 1.0);
      const double k2 = (k - 1.0) * w;
      const double sum = t_r * d * w * beta;  // K2 + n H2 [1/s]
      const auto g = afo::est::observer_gain(plan, float(w * h));
      // Per step: k_c = (K1 + j K2) h; n' k_f = n (H1 + j H2) h (the per-unit scaling of H cancels).
      EXPECT_NEAR(g.current_row.re / h, k1, 1e-4 * std::fabs(a1) + 1e-3) << "K1, k " << k << ", w " << w;
      EXPECT_NEAR(g.current_row.im / h, k2, 1e-4 * std::fabs(w) + 1e-3) << "K2, k " << k << ", w " << w;
      EXPECT_NEAR(n_pu * g.flux_row.re / h, n * h1, 1e-4 * std::fabs(n * a4) + 1e-3) << "H1, k " << k << ", w " << w;
      EXPECT_NEAR(g.current_row.im / h + n_pu * g.flux_row.im / h, sum, 1e-3 * std::fabs(t_r * d * w) + 1e-2)
          << "K2 + n H2, k " << k << ", w " << w << ", beta " << beta;
    }
  }
}

}  // namespace
