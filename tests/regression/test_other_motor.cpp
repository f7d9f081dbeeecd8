// A motor other than the paper's (motors/generic_2p2kw.toml, 2.2 kW), from its file
// alone (every gain designed at init), runs the profile of paper_fig12_reversal_3 scaled to its
// ratings (50 % of its rated torque) without retuning.
#include <gtest/gtest.h>

#include <cstdio>

#include "../common/source_path.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "hal_host/trace_stats.h"

using namespace afo::host;

namespace {
SegmentStats run(const std::string& name, double& fault_time) {
  const Trace t = run_scenario_trace(load_scenario(afo::test::source_path("scenarios/" + name + ".toml")));
  fault_time = first_fault_time(t);
  const SegmentStats s = segment_stats(smooth_trace(t, 0.01), 1.0);
  std::printf("%s: %d segments, worst mean |omega_hat - omega_m| %.4f, worst |mean omega_m - ref| %.4f, fault at %g\n",
              name.c_str(), s.segments, s.worst_mean_err_hat, s.worst_track, fault_time);
  return s;
}
}  // namespace

TEST(OtherMotor, IdealVariantMeetsTheFig12Figures) {
  double fault = 0;
  const SegmentStats s = run("generic_2p2kw_reversal_3_ideal", fault);
  EXPECT_LT(fault, 0.0);
  EXPECT_GE(s.segments, 3);
  EXPECT_LE(s.worst_mean_err_hat, 0.3);
  EXPECT_LE(s.worst_track, 0.3);
}

// The realistic variant completes without trip; its figures (0.69 / 0.44 rad/s at this commit)
// do not reach the paper motor's 0.3 / 0.3: the dead-time compensation band scales with the
// current rating, but nothing else of the inverter model was re-examined for this motor.
TEST(OtherMotor, RealisticVariantRunsWithoutTrip) {
  double fault = 0;
  const SegmentStats s = run("generic_2p2kw_reversal_3", fault);
  EXPECT_LT(fault, 0.0);
  EXPECT_GE(s.segments, 3);
  RecordProperty("worst_mean_err_hat", std::to_string(s.worst_mean_err_hat));
  RecordProperty("worst_track", std::to_string(s.worst_track));
}
