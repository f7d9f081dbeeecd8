// The plant's exact method against a tight CVODE reference (rtol 1e-9) on the afodrive-bench
// cases (tools/bench/bench_cases.h): the closed loop runs once with the exact method and its
// compare values and gate enables are recorded period by period; the plant alone then replays the
// recording with the exact method and with CVODE, and the stator current and the speed are
// compared at every period end. Limits: 1e-4 A, 1e-3 rad/s. Replaying the same inputs measures
// the integrators; two closed loops would part at the first ADC code that rounds differently.
// The full bench durations (3.5 s averaged, 1 s switching) run with AFO_SLOW_TESTS=1 (make test);
// otherwise (the sanitizer preset) the first 0.7 s: start, magnetising and the step to 100 rad/s
// at full torque, where the speed changes fastest within a period.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_cases.h"
#include "exact_replay.h"
#include "hal_host/scenario.h"

namespace {

using afo::plant::Integrator;
using afo::plant::test::record;
using afo::plant::test::Recording;
using afo::plant::test::replay;
using afo::plant::test::Deviation;

class ExactAccuracy : public ::testing::TestWithParam<int> {};

TEST_P(ExactAccuracy, WithinLimitsOfTightCvode) {
  const auto base = afo::host::load_scenario(std::string(AFO_SOURCE_DIR) + "/scenarios/default.toml");
  afo::bench::BenchCase c = afo::bench::bench_cases(base).at(static_cast<size_t>(GetParam()));
  if (!std::getenv("AFO_SLOW_TESTS")) c.scenario.duration = std::min(c.scenario.duration, 0.7);
  ASSERT_EQ(c.scenario.plant.integrator.method, Integrator::exact);
  const Recording r = record(c.scenario);
  const Deviation d = replay(c.scenario.plant, r);
  std::printf("%s, %.1f s: exact vs CVODE rtol 1e-9: max |di| %.2e A (peak %.2f A), max |domega| %.2e rad/s "
              "(peak %.1f rad/s); %.4f CVODE segments per period\n",
              c.name.c_str(), c.scenario.duration, d.current, d.peak_current, d.speed, d.peak_speed,
              d.cvode_segments_per_period);
  RecordProperty("max_current_deviation", std::to_string(d.current));
  RecordProperty("max_speed_deviation", std::to_string(d.speed));
  EXPECT_GT(d.peak_speed, 50.0);  // the run reached speed: the comparison covers the acceleration
  EXPECT_LT(d.current, 1e-4);
  EXPECT_LT(d.speed, 1e-3);
}

std::string case_name(const ::testing::TestParamInfo<int>& info) {
  static const char* const kNames[] = {"averaged", "switching", "switching_dead_time"};
  return kNames[info.param];
}

INSTANTIATE_TEST_SUITE_P(BenchCases, ExactAccuracy, ::testing::Values(0, 1, 2), case_name);

}  // namespace
