// with the switching inverter and dead time, the fundamental voltage error at low
// speed has the expected sign (opposite to the current) and size ((4/pi) V_dc t_d / T), and the
// firmware's dead-time compensation removes most of it.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <deque>

#include "../common/scenario_file.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

using afo::host::HilSimulation;
using afo::host::load_scenario;

namespace {

// Mean projection of (applied - expected) voltage on the current direction over [t0, t1], in V.
// expected: the modulator's own estimate of what it applies; without compensation it is the
// ideal (duty x V_dc) voltage, so the difference is the inverter's error.
double voltage_error_along_current(bool compensate, double& current_amplitude) {
  const std::string body = std::string(R"(
[inverter]
model = "switching"
dead_time = 1.0e-6
vdc = 537.0
[speed_reference]
times = [0.0, 0.35]
values = [0.0, 5.0]
[[load]]
kind = "step"
torque = 0.75
time = 0.35
[control]
deadtime_compensation = )") + (compensate ? "true" : "false") + "\n";
  auto path = afo::test::write_scenario(compensate ? "dt_on" : "dt_off", "sensored", 1.2, body);
  HilSimulation sim(load_scenario(path));
  const double period = sim.plant().period();
  const int n = static_cast<int>(std::lround(1.2 / period));
  const double v_base = sim.drive().params().base.voltage;
  std::deque<std::complex<double>> expected;  // expected[0] = for the period starting now
  expected.push_back({0, 0});
  double sum = 0, sum_i = 0;
  int count = 0;
  for (int k = 0; k < n; ++k) {
    sim.step();
    const auto& st = sim.drive().state();
    expected.push_back(std::complex<double>(st.v_pending.re, st.v_pending.im) * v_base);  // for [k+1, k+2]
    const double t = sim.plant().time();
    const auto i = std::complex<double>(sim.plant().truth().i_alpha, sim.plant().truth().i_beta);
    sim.hal().advance_plant();  // applies [k, k+1]
    const auto& x = sim.plant().truth();
    const std::complex<double> applied(x.v_alpha, x.v_beta);
    const std::complex<double> e = applied - expected.front();
    expected.pop_front();
    if (t > 0.7 && std::abs(i) > 1e-3) {
      sum += std::real(e * std::conj(i)) / std::abs(i);
      sum_i += std::abs(i);
      ++count;
    }
  }
  current_amplitude = sum_i / count;
  return sum / count;
}

}  // namespace

TEST(DeadTime, FundamentalErrorHasExpectedSignAndSizeAndIsCompensated) {
  double i_amp = 0;
  const double e_off = voltage_error_along_current(false, i_amp);
  const double expected = -(4.0 / M_PI) * 537.0 * 1.0e-6 * 10e3;  // -6.84 V
  const double e_on = voltage_error_along_current(true, i_amp);
  std::printf("dead-time voltage error along the current: uncompensated %.3f V (expected %.3f V), compensated %.3f V, |i| = %.3f A\n",
              e_off, expected, e_on, i_amp);
  RecordProperty("error_uncompensated_V", std::to_string(e_off));
  RecordProperty("error_compensated_V", std::to_string(e_on));
  EXPECT_LT(e_off, 0.0) << "error must oppose the current";
  EXPECT_NEAR(e_off / expected, 1.0, 0.25);
  EXPECT_LT(std::fabs(e_on), 0.25 * std::fabs(e_off)) << "compensation must remove most of the error";
}
