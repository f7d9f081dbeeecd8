// Each paper scenario (both variants) is run in the host closed loop and
//  1. its "must show" column is checked from the trace, with the statistics on 10 ms moving means
//     (hal_host/trace_stats.h, the definitions of the reference script);
//  2. its trace is compared with the committed one in tests/traces/ within the regression bands
//     (hal_host/trace_compare.h). `make update-traces` re-records them after an intended change.
// Where a must-show figure is not reached yet the check is skipped (ctest lists it as skipped)
// and the measured figure is printed: see kKnownShortfalls and docs/results.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "../common/regression_trace.h"
#include "../common/source_path.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "hal_host/trace.h"
#include "hal_host/trace_compare.h"
#include "hal_host/trace_stats.h"
#include "must_show.h"

using namespace afo::host;
using afo::test::must_show;
using afo::test::source_path;

namespace {

// Scenarios whose must-show figures are not met yet (measured figures in docs/results.md).
// Empty since the low-speed speed-loop bandwidth made Fig. 11 meet its column; kept so that a
// future shortfall is reported as one, with its figure, rather than hidden.
const std::set<std::string> kKnownShortfalls = {};

struct Case {
  std::string base;
  bool ideal;
  std::string name() const { return base + (ideal ? "_ideal" : ""); }
};

class PaperScenario : public testing::TestWithParam<Case> {};

TEST_P(PaperScenario, MustShowAndMatchesCommittedTrace) {
  const Case& c = GetParam();
  const Scenario sc = load_scenario(source_path("scenarios/" + c.name() + ".toml"));
  const Trace run = run_scenario_trace(sc);

  // 2. regression against the committed trace (all scenarios, including known shortfalls).
  const CompareResult cmp = afo::test::compare_with_committed(c.name(), run);
  EXPECT_TRUE(cmp.ok) << c.name() << ": " << cmp.message();

  // 1. must show.
  bool all = true;
  const std::string report = afo::test::report(must_show(c.base, c.ideal, run), all);
  std::printf("%s\n%s", c.name().c_str(), report.c_str());
  RecordProperty("must_show", report);
  if (kKnownShortfalls.count(c.name())) {
    if (all) ADD_FAILURE() << c.name() << " now meets its must-show column: remove it from kKnownShortfalls";
    else GTEST_SKIP() << "known shortfall (docs/results.md):\n" << report;
  }
  EXPECT_TRUE(all) << report;
}

std::vector<Case> all_cases() {
  std::vector<Case> v;
  for (const char* b : {"paper_fig11_zero_speed_rs_mismatch", "paper_fig12_reversal_3", "paper_fig13_reversal_1",
                        "paper_fig14_zero_speed_load_step", "paper_fig15_reversal_250_fw"})
    for (bool ideal : {true, false}) v.push_back({b, ideal});
  return v;
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScenario, testing::ValuesIn(all_cases()),
                         [](const testing::TestParamInfo<Case>& i) { return i.param.name(); });

// The comparison has teeth: a 10 % change of an adaptation gain, or a flipped sign, is caught.
struct Mutation {
  const char* name;
  std::function<void(afo::fw::DriveConfig&)> apply;
};

class RegressionTeeth : public testing::TestWithParam<Mutation> {};

TEST_P(RegressionTeeth, MutatedEstimatorLeavesTheBands) {
  Scenario sc = load_scenario(source_path("scenarios/paper_fig12_reversal_3_ideal.toml"));
  GetParam().apply(sc.drive);
  const CompareResult cmp = afo::test::compare_with_committed("paper_fig12_reversal_3_ideal", run_scenario_trace(sc));
  std::printf("%s: %s\n", GetParam().name, cmp.message().c_str());
  EXPECT_FALSE(cmp.ok) << GetParam().name << " was not detected";
}

INSTANTIATE_TEST_SUITE_P(
    Mutations, RegressionTeeth,
    testing::Values(Mutation{"speed_kp_plus_10pct", [](afo::fw::DriveConfig& d) { d.estimator.speed_kp *= 1.1f; }},
                    Mutation{"speed_ki_plus_10pct", [](afo::fw::DriveConfig& d) { d.estimator.speed_ki *= 1.1f; }},
                    Mutation{"rs_ki_plus_10pct", [](afo::fw::DriveConfig& d) { d.estimator.rs_ki *= 1.1f; }},
                    Mutation{"rs_ki_sign_flipped", [](afo::fw::DriveConfig& d) { d.estimator.rs_ki = -d.estimator.rs_ki; }},
                    Mutation{"pole_factor_plus_10pct", [](afo::fw::DriveConfig& d) { d.estimator.pole_factor *= 1.1f; }}),
    [](const testing::TestParamInfo<Mutation>& i) { return std::string(i.param.name); });

}  // namespace
