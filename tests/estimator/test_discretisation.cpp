// The observer's discretisation (estimator/adaptive_flux_observer.h, truncated series of
// the matrix exponential) must be accurate at low and at top speed. Measured here: the steady-state
// bias of the speed estimate at 2 rad/s mechanical and 50 % load against the true speed (the
// continuous-time observer is unbiased at exact parameters), for forward Euler (order 1) and for
// the product's order, in the host closed loop with the speed imposed, the currents controlled
// (build level 2), the averaged inverter and ideal sensors; and the same at the top speed. The
// plant runs at rtol 1e-8 and the current ADC at 16 bits here: at the closed-loop default (1e-4)
// and with 12-bit quantisation (2.4 mA) the plant's integration error and the quantisation bias
// are of the size being measured.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../common/scenario_file.h"
#include "../common/trace_column.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

namespace {

const size_t kT = afo::test::column("t"), kOmegaM = afo::test::column("omega_m"),
             kOmegaHatObs = afo::test::column("omega_hat_obs");

// The plant of both measurements: averaged inverter, ideal 16-bit sensors, tight integration.
const std::string kAccuratePlant = R"(
[inverter]
model = "averaged"
vdc = 537.0
[sensors]
ideal = true
adc_bits = 16
[integrator]
rtol = 1e-8
)";

// Mean of (omega_hat_obs - omega_m) over the last `window` seconds [rad/s mech].
double bias(int order, double speed, double iq, double id, double duration = 4.0, double window = 1.5) {
  const std::string body = kAccuratePlant + R"([mechanics]
imposed_speed = true
initial_speed = )" + std::to_string(speed) + R"(
[current_reference]
id = { times = [0.0], values = [)" + std::to_string(id) + R"(] }
iq = { times = [0.0], values = [)" + std::to_string(iq) + R"(] }
[estimator]
order = )" + std::to_string(order) + "\n";
  auto sc = afo::host::load_scenario(afo::test::write_scenario("disc_" + std::to_string(order), "current", duration, body));
  afo::host::HilSimulation sim(sc);
  double sum = 0.0;
  long n = 0;
  sim.run(nullptr, [&](const std::vector<double>& r) {
    if (r[kT] > duration - window) {
      sum += r[kOmegaHatObs] - r[kOmegaM];
      ++n;
    }
  });
  return sum / static_cast<double>(n);
}

}  // namespace

TEST(Discretisation, SpeedBiasAtTwoRadPerSecondHalfLoad) {
  // 50 % of rated torque at rated flux: i_q = 0.75 / (1.5 p_p (Lm/Lr) 0.85), i_d = 0.85 / Lm.
  const double iq = 0.75 / (1.5 * 2 * (0.993924 / 1.153511) * 0.85), id = 0.85 / 0.993924;
  const double fe = bias(1, 2.0, iq, id);
  const double o3 = bias(3, 2.0, iq, id);
  std::printf("speed bias at 2 rad/s, 50 %% load: forward Euler %+.5f rad/s, order 3 %+.5f rad/s\n", fe, o3);
  RecordProperty("bias_forward_euler", std::to_string(fe));
  RecordProperty("bias_order3", std::to_string(o3));
  EXPECT_GT(std::fabs(fe), 0.005) << "forward Euler is expected to show a visible bias";
  EXPECT_LT(std::fabs(o3), 0.2 * std::fabs(fe));
  EXPECT_LT(std::fabs(o3), 0.005);
}

// At the top speed (250 rad/s mechanical = 500 rad/s electrical, field weakened) the observer runs
// beside the sensored loop, which brings the motor up a ramp so that the estimate can follow.
double bias_top(int order) {
  const std::string body = kAccuratePlant + R"([mechanics]
brake_release = 0.4
[speed_reference]
interpolation = "linear"
times = [0.0, 0.4, 1.4, 3.0]
values = [0.0, 0.0, 250.0, 250.0]
[[load]]
kind = "constant"
torque = 0.3
[estimator]
order = )" + std::to_string(order) + "\n";
  auto sc = afo::host::load_scenario(afo::test::write_scenario("disc_top_" + std::to_string(order), "sensored", 2.5, body));
  afo::host::HilSimulation sim(sc);
  double sum = 0.0;
  long n = 0;
  sim.run(nullptr, [&](const std::vector<double>& r) {
    if (r[kT] > 2.0) {
      sum += r[kOmegaHatObs] - r[kOmegaM];
      ++n;
    }
  });
  return sum / static_cast<double>(n);
}

TEST(Discretisation, SpeedBiasAtTopSpeed) {
  const double fe = bias_top(1);
  const double o3 = bias_top(3);
  std::printf("speed bias at 250 rad/s, field weakened: forward Euler %+.4f rad/s, order 3 %+.4f rad/s\n", fe, o3);
  RecordProperty("bias_top_forward_euler", std::to_string(fe));
  RecordProperty("bias_top_order3", std::to_string(o3));
  EXPECT_LT(std::fabs(o3), 0.05);
  EXPECT_LT(std::fabs(o3), std::fabs(fe));
}
