// sensored IFOC settles after speed steps and a rated-load step without trip;
// the current loop's measured bandwidth is within 20 % of its design; the flux stays within 5 % of
// its reference below base speed; above base speed the voltage stays within the inverter limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "../common/scenario_file.h"
#include "../common/trace_column.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

using afo::host::HilSimulation;
using afo::host::load_scenario;

namespace {

struct Rows {
  std::vector<std::vector<double>> rows;
  void operator()(const std::vector<double>& r) { rows.push_back(r); }
};

// Trace columns of the rows (docs/trace-columns.md).
const size_t kT = afo::test::column("t"), kOmega = afo::test::column("omega_m"), kState = afo::test::column("state"),
             kPsiTrue = afo::test::column("psi_r_true"), kPsiRef = afo::test::column("psi_r_ref"),
             kIsq = afo::test::column("i_sq"), kVsd = afo::test::column("v_sd"), kVsq = afo::test::column("v_sq");

}  // namespace

TEST(SensoredIfoc, SpeedStepsAndRatedLoadStepSettle) {
  auto path = afo::test::write_scenario("sensored_steps_test", "sensored", 3.5, R"(
[speed_reference]
times = [0.0, 0.5, 2.5]
values = [0.0, 100.0, 0.0]
[[load]]
kind = "step"
torque = 1.5
time = 1.5
[sensors]
current_noise_counts = 0.5
)");
  HilSimulation sim(load_scenario(path));
  Rows rec;
  auto s = sim.run(nullptr, std::ref(rec));
  EXPECT_EQ(s.fault, 0);
  // Settled at the end of each segment: mean |omega - ref| over the last 0.2 s of each.
  for (auto [t_end, ref] : std::vector<std::pair<double, double>>{{1.5, 100.0}, {2.5, 100.0}, {3.5, 0.0}}) {
    double sum = 0;
    int n = 0;
    double max_err = 0;
    for (auto& r : rec.rows)
      if (r[kT] > t_end - 0.2 && r[kT] < t_end) {
        sum += std::fabs(r[kOmega] - ref);
        max_err = std::max(max_err, std::fabs(r[kOmega] - ref));
        ++n;
      }
    ASSERT_GT(n, 10);
    EXPECT_LT(sum / n, 0.2) << "segment ending at " << t_end;
    EXPECT_LT(max_err, 0.5) << "segment ending at " << t_end;
  }
}

TEST(SensoredIfoc, FluxWithinFivePercentBelowBaseSpeed) {
  auto path = afo::test::write_scenario("sensored_flux_test", "sensored", 2.0, R"(
[speed_reference]
times = [0.0, 0.4, 1.2]
values = [0.0, 80.0, -80.0]
[[load]]
kind = "step"
torque = 0.75
time = 0.4
)");
  HilSimulation sim(load_scenario(path));
  Rows rec;
  auto s = sim.run(nullptr, std::ref(rec));
  EXPECT_EQ(s.fault, 0);
  double worst = 0;
  for (auto& r : rec.rows)
    if (r[kT] > 0.35 && r[kState] == 3)  // running, after magnetising
      worst = std::max(worst, std::fabs(r[kPsiTrue] - r[kPsiRef]) / r[kPsiRef]);
  RecordProperty("worst_flux_error_rel", std::to_string(worst));
  EXPECT_LT(worst, 0.05);
}

TEST(SensoredIfoc, VoltageWithinInverterLimitAboveBaseSpeed) {
  auto path = afo::test::write_scenario("sensored_fw_test", "sensored", 2.0, R"(
[speed_reference]
times = [0.0, 0.4]
values = [0.0, 250.0]
[[load]]
kind = "step"
torque = 0.5
time = 0.4
)");
  HilSimulation sim(load_scenario(path));
  const double vdc = 537.0;
  const double v_limit = vdc / std::sqrt(3.0);
  double worst_v = 0, flux_at_top = 0, speed_at_top = 0;
  Rows rec;
  auto s = sim.run(nullptr, std::ref(rec));
  EXPECT_EQ(s.fault, 0);
  for (auto& r : rec.rows) {
    if (r[kT] > 1.5) {
      worst_v = std::max(worst_v, std::hypot(r[kVsd], r[kVsq]));
      flux_at_top = r[kPsiTrue];
      speed_at_top = r[kOmega];
    }
  }
  EXPECT_NEAR(speed_at_top, 250.0, 2.0);
  EXPECT_LT(worst_v, v_limit) << "commanded voltage above the linear modulation limit";
  EXPECT_LT(flux_at_top, 0.8 * 0.85) << "flux was not weakened";
}

// Current-loop bandwidth: IMC design makes i/i* = alpha_c/(s + alpha_c). Step the torque current
// at an imposed speed and measure the time constant of the response. The step is small (60 mA)
// so the voltage stays off its limit: a large step is slew-rate limited, not bandwidth limited.
TEST(SensoredIfoc, CurrentLoopBandwidthWithinTwentyPercentOfDesign) {
  auto path = afo::test::write_scenario("current_bw_test", "current", 0.5, R"(
[mechanics]
imposed_speed = true
initial_speed = 50.0
[current_reference]
id = { times = [0.0], values = [0.855] }
iq = { times = [0.0, 0.4], values = [0.2, 0.26] }
[log]
decimation = 1
)");
  auto sc = load_scenario(path);
  HilSimulation sim(sc);
  Rows rec;
  sim.run(nullptr, std::ref(rec));
  const double design = sc.drive.control.current_bandwidth;
  // i_sq measured by the firmware; 63.2 % crossing after the step at 0.4 s. The
  // reference changes in ISR k; the response is counted from that sample.
  double base = 0, t63 = -1;
  int nb = 0;
  for (auto& r : rec.rows)
    if (r[kT] > 0.38 && r[kT] < 0.3999) base += r[kIsq], ++nb;
  base /= nb;
  const double level = base + 0.632 * (0.26 - base);
  for (size_t k = 1; k < rec.rows.size(); ++k) {
    const auto& a = rec.rows[k - 1];
    const auto& b = rec.rows[k];
    if (b[kT] >= 0.4 && b[kIsq] >= level) {  // linear interpolation between the two samples
      t63 = a[kT] + (level - a[kIsq]) / (b[kIsq] - a[kIsq]) * (b[kT] - a[kT]) - 0.4;
      break;
    }
  }
  ASSERT_GT(t63, 0);
  const double measured = 1.0 / t63;
  RecordProperty("current_bandwidth_measured", std::to_string(measured));
  RecordProperty("current_bandwidth_design", std::to_string(design));
  std::printf("current loop: design %.0f rad/s, measured %.0f rad/s (tau = %.3f ms)\n", design, measured, t63 * 1e3);
  EXPECT_NEAR(measured / design, 1.0, 0.2);
}
