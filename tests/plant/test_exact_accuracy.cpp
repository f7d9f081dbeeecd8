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
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "plant_sim/plant.h"

namespace {

using afo::plant::Integrator;
using afo::plant::Plant;
using afo::plant::PlantConfig;

struct Recording {
  std::vector<std::array<double, 3>> duty;
  std::vector<bool> enable;
};

Recording record(const afo::host::Scenario& s) {
  afo::host::HilSimulation sim(s);
  const auto n = static_cast<size_t>(std::llround(s.duration / sim.plant().period()));
  Recording r;
  for (size_t k = 0; k < n; ++k) {
    sim.step();
    r.duty.push_back(sim.hal().active_duty());
    r.enable.push_back(sim.hal().active_command().enable);
    sim.hal().advance_plant();
  }
  return r;
}

struct Deviation {
  double current = 0.0, speed = 0.0;  // max |i - i_ref| [A], max |omega_m - omega_ref| [rad/s mech]
  double peak_current = 0.0, peak_speed = 0.0;
  double cvode_segments_per_period = 0.0;
};

Deviation replay(const PlantConfig& config, const Recording& r) {
  PlantConfig reference = config;
  reference.integrator.method = Integrator::cvode;
  reference.integrator.rtol = 1e-9;
  reference.integrator.atol_current = reference.integrator.atol_flux = 1e-10;
  reference.integrator.atol_speed = 1e-9;
  Plant exact(config), ref(reference);
  Deviation d;
  for (size_t k = 0; k < r.duty.size(); ++k) {
    exact.advance(r.duty[k], r.enable[k]);
    ref.advance(r.duty[k], r.enable[k]);
    const auto &x = exact.truth(), &y = ref.truth();
    d.current = std::max({d.current, std::fabs(x.i_alpha - y.i_alpha), std::fabs(x.i_beta - y.i_beta)});
    d.speed = std::max(d.speed, std::fabs(x.omega_m - y.omega_m));
    d.peak_current = std::max(d.peak_current, std::hypot(y.i_alpha, y.i_beta));
    d.peak_speed = std::max(d.peak_speed, std::fabs(y.omega_m));
  }
  d.cvode_segments_per_period =
      static_cast<double>(exact.stats().cvode_segments) / static_cast<double>(exact.stats().periods);
  return d;
}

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
