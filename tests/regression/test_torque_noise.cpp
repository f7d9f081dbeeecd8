// Torque noise on the realistic steady parts (full-rate traces): the speed PI sees the speed
// estimate through a low-pass with its corner 8 x the loop's bandwidth (firmware/drive_params.h,
// kSpeedFeedbackFilterRatio); without it the PI's proportional gain passed the estimate's
// ISR-rate noise into the torque (standard deviation of torque_e 0.0206 N m on Fig. 12's steady
// segments, 0.0084 with it). The limit is the measured level with margin, not the 0.005 N m target,
// which the filter alone does not reach (docs/results.md, "Torque noise").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "../common/source_path.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "hal_host/trace.h"

using namespace afo::host;

namespace {
double torque_std(const Trace& t, double t0, double t1) {
  const std::vector<double>& time = t.col("t");
  const std::vector<double>& q = t.col("torque_e");
  double n = 0, s = 0, s2 = 0;
  for (size_t i = 0; i < time.size(); ++i) {
    if (time[i] < t0 || time[i] > t1) continue;
    n += 1;
    s += q[i];
    s2 += q[i] * q[i];
  }
  const double m = s / n;
  return std::sqrt(std::fmax(s2 / n - m * m, 0.0));
}

TEST(TorqueNoise, Fig12RealisticSteadySegments) {
  Scenario sc = load_scenario(afo::test::source_path("scenarios/paper_fig12_reversal_3.toml"));
  sc.log_decimation = 1;
  const Trace t = run_scenario_trace(sc);
  for (const std::pair<double, double>& w : {std::make_pair(1.0, 3.0), std::make_pair(4.0, 6.0), std::make_pair(7.0, 9.0)}) {
    const double sd = torque_std(t, w.first, w.second);
    std::printf("paper_fig12_reversal_3 [%g, %g] s: std torque_e %.4f N m (limit 0.012)\n", w.first, w.second, sd);
    EXPECT_LE(sd, 0.012);
  }
}
}  // namespace
