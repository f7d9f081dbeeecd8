// The committed regression traces (tests/traces/NAME.csv.gz, docs/trace-columns.md): one for
// every paper_*, regen_* and slow_* scenario and nothing else, each with the regression columns
// at 1 ms rows, 5 MB in total at most; and paper_sensitivity_rs, which has no must-show test of its
// own, re-run and compared. (The paper scenarios are compared in test_paper_scenarios.cpp, the
// regeneration and slow-reversal ones in tests/sweep.)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "../common/regression_trace.h"
#include "../common/source_path.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

namespace fs = std::filesystem;

namespace {

constexpr double kBudgetBytes = 5.0e6;

bool has_regression_trace(const std::string& scenario) {
  for (const char* prefix : {"paper_", "regen_", "slow_"})
    if (scenario.rfind(prefix, 0) == 0) return true;
  return false;
}

TEST(RegressionTraces, OnePerScenarioInTheBudget) {
  std::set<std::string> scenarios, traces;
  for (const auto& e : fs::directory_iterator(afo::test::source_path("scenarios"))) {
    const std::string stem = e.path().stem().string();
    if (e.path().extension() == ".toml" && has_regression_trace(stem)) scenarios.insert(stem);
  }
  double bytes = 0.0;
  for (const auto& e : fs::directory_iterator(afo::test::source_path("tests/traces"))) {
    const std::string file = e.path().filename().string();
    ASSERT_TRUE(file.size() > 7 && file.compare(file.size() - 7, 7, ".csv.gz") == 0) << "not a regression trace: " << file;
    const std::string name = file.substr(0, file.size() - 7);
    traces.insert(name);
    bytes += static_cast<double>(fs::file_size(e.path()));
    const afo::host::Trace t = afo::host::read_trace(e.path().string());
    EXPECT_EQ(t.names, afo::host::regression_trace_columns()) << file;
    const auto& time = t.col("t");
    ASSERT_GT(time.size(), 1000u) << file;
    EXPECT_NEAR(time[1] - time[0], 1e-3, 1e-9) << file;
    const afo::host::Scenario sc = afo::host::load_scenario(afo::test::source_path("scenarios/" + name + ".toml"));
    EXPECT_NEAR(time.back(), sc.duration - 1e-3, 1.5e-3) << file << ": the whole run";
  }
  EXPECT_EQ(traces, scenarios);
  std::printf("%zu regression traces, %.2f MB (budget %.1f MB)\n", traces.size(), bytes / 1e6, kBudgetBytes / 1e6);
  RecordProperty("regression_trace_bytes", std::to_string(bytes));
  EXPECT_LE(bytes, kBudgetBytes);
}

TEST(RegressionTraces, PaperSensitivityRsMatchesItsTrace) {
  const afo::host::Scenario sc = afo::host::load_scenario(afo::test::source_path("scenarios/paper_sensitivity_rs.toml"));
  const afo::host::CompareResult cmp = afo::test::compare_with_committed("paper_sensitivity_rs", afo::host::run_scenario_trace(sc));
  EXPECT_TRUE(cmp.ok) << cmp.message();
}

}  // namespace
