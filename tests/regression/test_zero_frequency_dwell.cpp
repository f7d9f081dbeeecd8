// Zero stator frequency for a long time (scenarios/zero_frequency_dwell_rated*.toml): rated
// regenerating load, the speed reference at the point where the stator frequency is zero at rated
// flux, held for 60 s after a 2 s approach. Must show, both variants, on 10 ms means of the
// full-rate trace over the whole 60 s: no trip, |omega_hat - omega_m| <= 0.5 and
// |omega_m - omega_ref| <= 0.5 rad/s mech. The zero-frequency guard (control/zero_frequency_guard.h,
// docs/equations.md 8.10) keeps the drive off the unobservable point; without it
// (control.zero_frequency_margin = 0) the estimate drifts away (5.7 ideal, 31.6 rad/s realistic).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "../common/source_path.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "hal_host/trace_stats.h"

using namespace afo::host;

namespace {
class ZeroFrequencyDwell : public testing::TestWithParam<const char*> {};

TEST_P(ZeroFrequencyDwell, MustShow) {
  const std::string name = GetParam();
  const Scenario sc = load_scenario(afo::test::source_path("scenarios/" + name + ".toml"));
  const Trace raw = run_scenario_trace(sc);
  const double fault = first_fault_time(raw);
  const Trace c = smooth_trace(raw, 0.01);
  const double t0 = 2.4, t1 = 62.4;  // the 60 s at the reference, after the brake release and the ramp
  const double err = window_stat(c, t0, t1, WindowExpr::abs_err_hat, WindowOp::max);
  const double track = window_stat(c, t0, t1, WindowExpr::abs_track, WindowOp::max);
  std::printf("%s: over [%g, %g] s max |omega_hat - omega_m| %.4f, max |omega_m - omega_ref| %.4f rad/s (limits 0.5), fault at %g\n",
              name.c_str(), t0, t1, err, track, fault);
  EXPECT_LT(fault, 0.0);
  EXPECT_LE(err, 0.5);
  EXPECT_LE(track, 0.5);
}

INSTANTIATE_TEST_SUITE_P(Variants, ZeroFrequencyDwell,
                         testing::Values("zero_frequency_dwell_rated_ideal", "zero_frequency_dwell_rated"),
                         [](const testing::TestParamInfo<const char*>& i) { return std::string(i.param); });
}  // namespace
