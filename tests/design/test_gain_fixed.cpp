// The observer gains in the fixed-point build's estimator group (Q27, firmware/scalar_groups.h;
// the firmware's AFO_SCALAR=fixed build) against the same header in float, per unit and per step
// as the firmware holds them (bases of the default board: 5 A, 800 V / sqrt(3), 50 Hz; h = 100 us).
// Fixed<Q> wraps on overflow, so an intermediate that leaves the range (+-16 in Q27) would show
// here as a gross difference.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/scalar_groups.h"
#include "numeric/fixed.h"
#include "estimator/observer_gain.h"
#include "estimator/observer_model.h"
#include "estimator_research/observer_gain_designs.h"

namespace {
using Q24 = afo::fw::EstimatorScalar<afo::num::Fixed<24>>::type;  // the estimator group of the Q24 build

afo::est::ObserverModel<Q24> to_fixed(const afo::est::ObserverModel<float>& m) {
  afo::est::ObserverModel<Q24> o;
  o.step = Q24(m.step);
  o.rs_to_gamma = Q24(m.rs_to_gamma);
  o.rs_nominal = Q24(m.rs_nominal);
  o.r_r = Q24(m.r_r);
  o.a2 = Q24(m.a2);
  o.n = Q24(m.n);
  o.inv_n = Q24(m.inv_n);
  o.a4 = Q24(m.a4);
  o.a5 = Q24(m.a5);
  o.b = Q24(m.b);
  o.tr_over_h = Q24(m.tr_over_h);  // saturates (about 412); not used by the gains
  o.tr_over_h_128 = Q24(m.tr_over_h_128);
  o.inv_sigma_tr = Q24(m.inv_sigma_tr);
  o.speed_to_step = Q24(m.speed_to_step);
  return o;
}
}  // namespace

TEST(GainFixedPoint, EveryDesignMatchesFloatUpToFourTimesRatedFrequency) {
  // Paper motor (motors/paper_250w.toml in SI).
  afo::est::MotorModelParams<float> p;
  p.rs = 38.0061f;
  p.rr = 28.0136f;
  p.ls = 1.153511f;
  p.lr = 1.153511f;
  p.lm = 0.993924f;
  p.current_base = 5.0f;
  p.voltage_base = 800.0f / std::sqrt(3.0f);
  p.speed_base = 2.0f * 3.14159265f * 50.0f;
  p.flux_base = p.voltage_base / p.speed_base;
  const float h = 1e-4f;
  const afo::est::ObserverModel<float> mf = afo::est::make_observer_model(p, h);
  const afo::est::ObserverModel<Q24> mq = to_fixed(mf);
  const float slip_step = 1.2f * 38.77f * h;
  for (int d = 0; d <= 3; ++d)
    for (float k : {1.0f, 1.5f, 3.0f})
      for (float rs_rel : {0.5f, 1.0f, 2.0f}) {
        const auto design = static_cast<afo::est::research::ObserverGainDesign>(d);
        const float rs = mf.rs_nominal * rs_rel;
        const auto gf = afo::est::research::plan_gain(mf, rs, design, k, slip_step);
        const auto gq = afo::est::research::plan_gain(mq, Q24(rs), design, Q24(k), Q24(slip_step));
        for (int i = -200; i <= 200; ++i) {
          const float w = 4.0f * 314.16f * h * static_cast<float>(i) / 200.0f;  // up to 4 x 314 rad/s electrical
          const auto af = afo::est::research::gain(gf, w);
          const auto aq = afo::est::research::gain(gq, Q24(w));
          // Q24 rounding through the divisions gives up to 1.7e-5 (stabilised) and 6e-6 (published);
          // a wrapped intermediate would give O(1e-2) or more.
          const float tol = design == afo::est::research::kGainPublished ? 1e-5f : 5e-5f;
          const float diff[4] = {aq.current_row.re.to_float() - af.current_row.re, aq.current_row.im.to_float() - af.current_row.im,
                                 aq.flux_row.re.to_float() - af.flux_row.re, aq.flux_row.im.to_float() - af.flux_row.im};
          for (float e : diff) EXPECT_LT(std::fabs(e), tol) << "design " << d << " k " << k << " rs " << rs_rel << " w " << w;
        }
      }
}
