// The plant's scenario tables through the scenario reader and afodrive-hil's runner: a [supply]
// scenario runs the plant alone on its sine source (the firmware's columns stay 0) and lands on
// the equivalent circuit; bad [supply] and [winding_temperature] tables name file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "../common/scenario_file.h"
#include "config/config_error.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "plant_test_util.h"

namespace afo::plant::test {
namespace {

TEST(SupplyScenario, ImposedSlipGivesTheEquivalentCircuit) {
  const double slip = 0.076, omega_m = (1.0 - slip) * kSyncMech;
  const std::string path = afo::test::write_scenario(
      "supply_rated_slip", "sensorless", 1.0,
      "[supply]\nvoltage_ll_rms = 380.0\nfrequency = 50.0\n\n[mechanics]\nimposed_speed = true\ninitial_speed = " +
          std::to_string(omega_m) + "\n");
  const afo::host::Scenario s = afo::host::load_scenario(path);
  EXPECT_TRUE(s.plant.sine_supply.direct_on_line);
  afo::host::RunSummary summary;
  const afo::host::Trace t = afo::host::run_scenario_trace(s, &summary);
  const auto& ia = t.cols.at("i_alpha");
  const auto& ib = t.cols.at("i_beta");
  // The last 0.2 s (ten supply cycles), 24 rotor time constants after the start.
  double i2 = 0.0;
  const size_t n = 2000;
  for (size_t k = ia.size() - n; k < ia.size(); ++k) i2 += ia[k] * ia[k] + ib[k] * ib[k];
  const double i_amp = std::sqrt(i2 / n), i_circuit = std::abs(equivalent_circuit(s.plant.motor, slip).i_s);
  std::printf("[supply] scenario at slip %.3f: |i| %.7f A, circuit %.7f A (%+.1e)\n", slip, i_amp, i_circuit,
              i_amp / i_circuit - 1.0);
  EXPECT_LT(rel(i_amp, i_circuit), 2e-4);
  // The firmware is not in the loop: its columns hold 0, nothing trips.
  for (const char* c : {"omega_hat", "i_sd", "i_sq", "v_sd", "psi_r_hat", "rs_hat", "duty_a", "v_alpha", "state", "fault"})
    for (double v : t.cols.at(c)) ASSERT_EQ(v, 0.0) << c;
  EXPECT_EQ(summary.fault, 0);
  EXPECT_EQ(t.cols.at("omega_m").back(), s.plant.mechanics.initial_speed);  // held
}

TEST(SupplyScenario, StartTimeShortsTheTerminalsBefore) {
  const std::string path = afo::test::write_scenario("supply_start", "sensorless", 0.05,
                                                     "[supply]\nstart = 0.02\n");
  const afo::host::Scenario s = afo::host::load_scenario(path);
  EXPECT_EQ(s.plant.sine_supply.voltage_ll_rms, s.plant.motor.rated_voltage_ll_rms);  // the nameplate's
  const afo::host::Trace t = afo::host::run_scenario_trace(s);
  const auto& tt = t.cols.at("t");
  const auto& ia = t.cols.at("i_a");
  double before = 0.0, after = 0.0;
  for (size_t k = 0; k < tt.size(); ++k) {
    double& peak = tt[k] <= 0.02 ? before : after;
    peak = std::max(peak, std::fabs(ia[k]));
  }
  EXPECT_EQ(before, 0.0);
  EXPECT_GT(after, 1.0);  // the inrush
}

// A [supply] scenario (a zoo motor the fixed-point firmware could not run: the firmware is not in
// the loop) whose motor file has a [thermal] table and no thermal model: a profile applies.
std::string thermal_scenario(const std::string& name, const std::string& body) {
  const std::string path = afo::test::scratch_file("afo_scenarios_", name + ".toml");
  std::ofstream f(path);
  f << "[scenario]\nname = \"" << name << "\"\nmotor = \"" << afo::test::source_path("motors/modelica_18p5kw.toml")
    << "\"\nduration = 0.1\n\n[supply]\n\n" << body << "\n";
  return path;
}

TEST(WindingTemperatureScenario, ProfileIsReadAndChecked) {
  const afo::host::Scenario s = afo::host::load_scenario(
      thermal_scenario("profile_ok", "[winding_temperature]\ntime = [0.0, 10.0]\nstator = [20.0, 90.0]\n"));
  EXPECT_EQ(s.plant.temperature.profile_time, (std::vector<double>{0.0, 10.0}));
  EXPECT_EQ(s.plant.temperature.profile_stator, (std::vector<double>{20.0, 90.0}));
  EXPECT_TRUE(s.plant.temperature.profile_rotor.empty());
  const std::string bad = thermal_scenario("profile_bad", "[winding_temperature]\ntime = [0.0, 10.0, 5.0]\n"
                                                          "stator = [20.0, 90.0, 95.0]\nrotor = [20.0, 90.0]\n");
  try {
    afo::host::load_scenario(bad);
    FAIL() << "accepted a decreasing time";
  } catch (const afo::cfg::ConfigError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_EQ(e.line(), 9);
    EXPECT_EQ(e.key(), "winding_temperature.time") << e.what();
  }
}

struct BadTable {
  const char* body;
  const char* key;
  const char* reason;  // part of the message
};

class BadPlantTable : public ::testing::TestWithParam<BadTable> {};

TEST_P(BadPlantTable, NamesFileLineAndKey) {
  const BadTable& b = GetParam();
  const std::string path = afo::test::write_scenario("bad_plant_table", "sensorless", 0.1, b.body);
  try {
    afo::host::load_scenario(path);
    FAIL() << "accepted: " << b.body;
  } catch (const afo::cfg::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(e.key(), b.key) << e.what();
    EXPECT_NE(e.reason().find(b.reason), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Plant, BadPlantTable,
    ::testing::Values(
        BadTable{"[supply]\nfrequency = -50.0\n", "supply.frequency", "must not be negative"},
        BadTable{"[supply]\nvoltage = 400.0\n", "supply.voltage", "unknown key"},
        BadTable{"[supply]\n\n[[fault]]\nkind = \"open_phase\"\ntime = 0.05\nphase = 0\n", "supply",
                 "[[fault]] tables do not apply"},
        BadTable{"[winding_temperature]\ninitial = 80.0\n", "winding_temperature", "[thermal]"},
        BadTable{"[mechanics]\nfriction_speed_band = 0.0\n", "mechanics.friction_speed_band", "positive"}));

}  // namespace
}  // namespace afo::plant::test
