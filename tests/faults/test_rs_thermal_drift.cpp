// The paper's promise under a temperature rise (docs/reliability.md section 4):
// rs_thermal_drift at 5 rad/s and 50 % load, the motor's Rs +50 % over 60 s, Rs adaptation on
// from 1 s. The ideal variant runs in every preset (2 s wall); the realistic one (switching
// inverter, about 25 s wall) carries the label "slow", which the sanitizer preset excludes. Both
// trace at full rate (610k rows).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "hal_host/trace_stats.h"

namespace {

struct DriftFigures {
  // The drift statistic with the definitions of the issues' reference script (trace_stats.h, as
  // in tests/regression/must_show.h): max after 1 s of |10 ms trailing mean of omega_hat - omega_m|.
  double max_mean_error = 0.0;  // [rad/s]
  // Printed for comparison only: max over 10 ms blocks of the mean of |omega_hat_obs - omega_m|
  // (the absolute value inside the mean), which this test used before. With about 0.38 rad/s of
  // ISR-rate noise on the realistic estimate that figure is ~0.3 rad/s even for an unbiased
  // estimate and measures the noise, not the error (docs/reliability.md, section 4).
  double max_mean_abs_error = 0.0;
  double max_rs_error = 0.0;    // max |rs_hat / rs_true - 1| after 5 s
  int fault = 0;
};

DriftFigures run_drift(const std::string& rel) {
  const auto sc = afo::host::load_scenario(std::string(AFO_SOURCE_DIR) + "/" + rel);
  afo::host::RunSummary sum;
  const afo::host::Trace tr = afo::host::run_scenario_trace(sc, &sum);
  const auto& t = tr.col("t");
  const auto& wm = tr.col("omega_m");
  const auto& wh = tr.col("omega_hat_obs");
  const auto& rs = tr.col("rs_true");
  const auto& rh = tr.col("rs_hat");
  const double dt = t[1] - t[0];
  const size_t window = static_cast<size_t>(std::lround(10e-3 / dt));
  DriftFigures f;
  f.fault = sum.fault;
  for (size_t k = 0; k + window <= t.size(); k += window) {
    if (t[k] < 1.0) continue;
    double m = 0.0;
    for (size_t j = k; j < k + window; ++j) m += std::fabs(wh[j] - wm[j]);
    f.max_mean_abs_error = std::max(f.max_mean_abs_error, m / static_cast<double>(window));
  }
  f.max_mean_error = afo::host::window_stat(afo::host::smooth_trace(tr, 0.01), 1.0, t.back(),
                                            afo::host::WindowExpr::abs_err_hat, afo::host::WindowOp::max);
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= 5.0) f.max_rs_error = std::max(f.max_rs_error, std::fabs(rh[k] / rs[k] - 1.0));
  std::printf("%s: max |10 ms mean of omega_hat - omega_m| after 1 s %.3f rad/s (mean of |.| over 10 ms blocks %.3f), "
              "max |rs_hat/rs_true - 1| after 5 s %.2f %%, fault %d\n", rel.c_str(), f.max_mean_error,
              f.max_mean_abs_error, 100.0 * f.max_rs_error, f.fault);
  return f;
}

TEST(RsThermalDrift, IdealTracksSpeedAndRs) {
  const DriftFigures f = run_drift("scenarios/rs_thermal_drift_ideal.toml");
  EXPECT_EQ(f.fault, 0);
  EXPECT_LE(f.max_mean_error, 0.5);  // the documented limit (docs/reliability.md section 4)
  EXPECT_LE(f.max_rs_error, 0.05);
}

TEST(RsThermalDrift, RealisticTracksRs) {
  // 60 s of the switching inverter: about 30 s wall in Release (label "slow": not in the sanitizer
  // preset, where it takes several minutes; tests/faults/CMakeLists.txt).
  const DriftFigures f = run_drift("scenarios/rs_thermal_drift.toml");
  EXPECT_EQ(f.fault, 0);
  EXPECT_LE(f.max_rs_error, 0.05);  // the documented limit (docs/reliability.md section 4)
  // The limit is 0.5 rad/s. The scenario traces at full rate ([log] decimation = 1): on 1 ms
  // rows the 10 ms mean is a mean of 10 samples and keeps about 0.12 rad/s (one sigma) of the
  // estimate's ISR-rate noise, so its maximum over 6000 windows measured the noise (0.481 and, after
  // a change of float rounding only, 0.508 rad/s) rather than the error (docs/reliability.md).
  std::printf("rs_thermal_drift (realistic): worst 10 ms mean |omega_hat - omega_m| after 1 s = %.3f rad/s\n",
              f.max_mean_error);
  EXPECT_LE(f.max_mean_error, 0.5);
}

}  // namespace
