// The same firmware source in fixed point (numeric/fixed.h, IQmath semantics; control
// group Q24, estimator group Q26, firmware/scalar_groups.h) runs the paper scenarios in the host
// closed loop, meets the same must-show figures, and its speed estimate (10 ms means) stays within
// a stated bound of the float build's over each scenario.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "../common/source_path.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "hal_host/trace_stats.h"
#include "must_show.h"

using namespace afo::host;

namespace {

struct Case {
  std::string base;
  bool ideal;
  std::string name() const { return base + (ideal ? "_ideal" : ""); }
};

// Bounds on max |omega_hat_fixed - omega_hat_float| (10 ms means, from 1 s on) [rad/s], in two
// parts of each run:
//  - steady: outside the second after each change of the speed reference or the load: 1 rad/s
//    for the ideal variants, 2 rad/s for the realistic ones. The two builds round differently and
//    the low-speed estimator turns a rounding difference into a slowly drifting one; the realistic
//    runs are chaotic (noise, switching), so two runs that differ by any rounding separate by
//    about the estimator's own noise.
//  - whole run, transients included (brake release, load steps, reversals): 3 rad/s. (A constant
//    written T(64.0f), outside Q27's range, once saturated to 16 and showed here as 8 rad/s in
//    the Fig. 15 reversals; constants above the range go through num::times_int.)
// They say that the fixed-point build follows the same trajectory and has not lost the machine;
// they are not an accuracy claim (the must-show checks are). Measured: docs/results.md.
double steady_bound(const Case& c) { return c.ideal ? 1.0 : 2.0; }
double whole_bound(const Case&) { return 3.0; }

// Must-show figures the fixed-point build does not reach yet (docs/results.md): none. (Fig. 12
// realistic, 0.370 > 0.3 in the single-Q24 build before the low-speed error budget work, meets it.)
const std::set<std::string> kFixedShortfalls = {};

class FixedPoint : public testing::TestWithParam<Case> {};

TEST_P(FixedPoint, MeetsMustShowAndStaysCloseToFloat) {
  const Case& c = GetParam();
  const Scenario sc = load_scenario(afo::test::source_path("scenarios/" + c.name() + ".toml"));
  const Trace fx = run_scenario_trace(sc, nullptr, true);
  const Trace fl = run_scenario_trace(sc, nullptr, false);
  const Trace sfx = smooth_trace(fx, 0.01), sfl = smooth_trace(fl, 0.01);
  const auto& t = sfx.col("t");
  const auto& a = sfx.col("omega_hat");
  const auto& b = sfl.col("omega_hat");
  ASSERT_EQ(a.size(), b.size());
  // Changes of the reference or the load (from the fixed-point trace; both runs share them).
  const auto& raw_t = fx.col("t");
  const auto& raw_ref = fx.col("omega_ref");
  const auto& raw_load = fx.col("torque_load");
  std::vector<double> changes;
  for (size_t k = 1; k < raw_t.size(); ++k)
    if (std::fabs(raw_ref[k] - raw_ref[k - 1]) > 1e-6 || std::fabs(raw_load[k] - raw_load[k - 1]) > 0.01)
      changes.push_back(raw_t[k]);
  double worst = 0.0, worst_steady = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < 1.0) continue;
    const double d = std::fabs(a[k] - b[k]);
    worst = std::max(worst, d);
    bool steady = true;
    for (double tc : changes) steady = steady && !(t[k] >= tc && t[k] < tc + 1.0);
    if (steady) worst_steady = std::max(worst_steady, d);
  }
  bool all = true;
  const std::string report = afo::test::report(afo::test::must_show(c.base, c.ideal, fx), all);
  std::printf("%s (fixed point): max |omega_hat fixed - float| = %.4f rad/s steady (bound %g), %.4f rad/s whole run "
              "(bound %g)\n%s",
              c.name().c_str(), worst_steady, steady_bound(c), worst, whole_bound(c), report.c_str());
  RecordProperty("fixed_vs_float_steady", std::to_string(worst_steady));
  RecordProperty("fixed_vs_float", std::to_string(worst));
  EXPECT_LE(worst_steady, steady_bound(c));
  EXPECT_LE(worst, whole_bound(c));
  if (kFixedShortfalls.count(c.name())) {
    if (all) ADD_FAILURE() << c.name() << " now meets its must-show in fixed point: remove it from kFixedShortfalls";
    else GTEST_SKIP() << "known shortfall of the fixed-point build (docs/results.md):\n" << report;
  }
  EXPECT_TRUE(all) << report;
}

std::vector<Case> cases() {
  std::vector<Case> v;
  for (const char* b : {"paper_fig12_reversal_3", "paper_fig13_reversal_1", "paper_fig14_zero_speed_load_step",
                        "paper_fig15_reversal_250_fw"})
    for (bool ideal : {true, false}) v.push_back({b, ideal});
  return v;
}

INSTANTIATE_TEST_SUITE_P(Paper, FixedPoint, testing::ValuesIn(cases()),
                         [](const testing::TestParamInfo<Case>& i) { return i.param.name(); });

}  // namespace
