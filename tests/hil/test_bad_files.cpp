// bad scenario and motor files are reported with file, line and key, and
// nothing runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "../common/run_command.h"
#include "../common/scenario_file.h"
#include "config/config_error.h"
#include "hal_host/drive_config_io.h"
#include "hal_host/fixed_point_check.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

using afo::cfg::ConfigError;

namespace {
struct Bad {
  const char* name;
  const char* body;
  const char* key;
  const char* needle;  // the offending line's text
};
int line_of(const std::string& file, const std::string& needle) {
  std::ifstream f(file);
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    if (line.find(needle) != std::string::npos) return n;
  }
  return -1;
}
// The paper motor's file with one text replaced, and a minimal scenario that uses it; returns the
// scenario's path and sets `motor` to the motor file's.
std::string scenario_with_edited_motor(const std::string& stem, const std::string& from, const std::string& to,
                                       std::string& motor) {
  motor = afo::test::scratch_file("afo_scenarios_", stem + "_motor.toml");
  {
    std::string text = afo::test::read_file(afo::test::source_path("motors/paper_250w.toml"));
    text.replace(text.find(from), from.size(), to);
    std::ofstream(motor) << text;
  }
  const std::string path = afo::test::scratch_file("afo_scenarios_", stem + "_scenario.toml");
  std::ofstream(path) << "[scenario]\nname = \"x\"\nmotor = \"" << motor << "\"\nduration = 1.0\n";
  return path;
}
}  // namespace

// What the fixed-point build does with a file: load it, and refuse it if its coefficients do not
// fit (the float build runs it).
afo::host::Scenario load_for_fixed_point(const std::string& path) {
  afo::host::Scenario s = afo::host::load_scenario(path);
  if (s.fixed_point_error) throw *s.fixed_point_error;
  return s;
}

class BadScenario : public testing::TestWithParam<Bad> {};

TEST_P(BadScenario, NamesFileLineAndKey) {
  const Bad& b = GetParam();
  auto path = afo::test::write_scenario(std::string("bad_") + b.name, "sensored", 1.0, b.body);
  const bool fixed_point_range = std::string(b.name).rfind("q24_", 0) == 0;
  // A fixed-point range never refuses the float build.
  if (fixed_point_range) {
    EXPECT_NO_THROW(afo::host::load_scenario(path)) << b.name;
  }
  try {
    if (fixed_point_range) load_for_fixed_point(path);
    else afo::host::load_scenario(path);
    FAIL() << "accepted " << b.name;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path) << e.what();
    EXPECT_EQ(e.key(), b.key) << e.what();
    EXPECT_EQ(e.line(), line_of(path, b.needle)) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, BadScenario,
    testing::Values(
        Bad{"dead_time_vs_period", "[inverter]\nmodel = \"switching\"\ndead_time = 2e-5\n", "inverter.dead_time", "dead_time ="},
        Bad{"unknown_model", "[inverter]\nmodel = \"ideal\"\n", "inverter.model", "model ="},
        Bad{"negative_dead_time", "[inverter]\ndead_time = -1e-6\n", "inverter.dead_time", "dead_time ="},
        Bad{"misspelt_key", "[inverter]\npwm_freqency = 10000.0\n", "inverter.pwm_freqency", "pwm_freqency"},
        Bad{"bad_load_kind", "[[load]]\nkind = \"magic\"\ntorque = 1.0\n", "load[0].kind", "magic"},
        Bad{"profile_lengths", "[speed_reference]\ntimes = [0.0, 1.0]\nvalues = [1.0]\n", "speed_reference.values", "values"},
        Bad{"profile_order", "[speed_reference]\ntimes = [1.0, 0.5]\nvalues = [1.0, 2.0]\n", "speed_reference.times", "times"},
        Bad{"adc_bits", "[sensors]\nadc_bits = 40\n", "sensors.adc_bits", "adc_bits ="},
        Bad{"vdc_full_scale", "[sensors]\nvdc_full_scale = 300.0\n", "sensors.vdc_full_scale", "vdc_full_scale ="},
        Bad{"text_number", "[inverter]\nvdc = \"537\"\n", "inverter.vdc", "vdc"},
        Bad{"gain_design", "[estimator]\ngain_design = \"magic\"\n", "estimator.gain_design", "gain_design ="},
        Bad{"isr_time_beyond_period", "[timing]\nisr_time = 1.5e-4\n", "timing.isr_time", "isr_time ="},
        Bad{"unknown_clock", "[timing]\nclock = \"sundial\"\n", "timing.clock", "clock ="},
        // Sensors that cannot measure the motor (paper motor: overcurrent trip 3.5 A, link 537 V,
        // its maximum 751.8 V):
        Bad{"current_full_scale_below_trip", "[sensors]\ncurrent_full_scale = 3.4\n", "sensors.current_full_scale",
            "current_full_scale ="},
        Bad{"vdc_full_scale_below_link_max", "[sensors]\nvdc_full_scale = 740.0\n", "sensors.vdc_full_scale",
            "vdc_full_scale ="},
        Bad{"vdc_above_default_full_scale_over_1p4", "[inverter]\nvdc = 600.0\n", "inverter.vdc", "vdc ="},
        // Configurations the Q24 fixed-point firmware cannot hold (hal_host/fixed_point_check.h):
        // the current PI gain a_c L_sigma I_b / V_b with a 1 kA current sensor: about 1000 pu
        Bad{"q24_current_gain", "[sensors]\ncurrent_full_scale = 1000.0\n", "sensors.current_full_scale",
            "current_full_scale ="},
        // encoder speed p_p / (omega_b h) = 159 at 25 kHz (the scenarios run sensored)
        Bad{"q24_encoder_speed_gain", "[inverter]\npwm_frequency = 25000.0\n", "inverter.pwm_frequency",
            "pwm_frequency ="}),
    [](const testing::TestParamInfo<Bad>& i) { return std::string(i.param.name); });

TEST(BadScenario, FixedPointRejectionSaysWhat) {
  // An Rs-adaptation acceleration gate of 1e-3 rad/s^2 is 6e-10 pu per step: 0 in the estimator
  // group's Q. Sensorless, the fixed-point build is refused, the float build runs it.
  const char* gate = "[estimator]\nrs_max_accel = 0.001\n";
  auto path = afo::test::write_scenario("q_rs_gate", "sensorless", 1.0, gate);
  EXPECT_NO_THROW(afo::host::load_scenario(path));
  try {
    load_for_fixed_point(path);
    FAIL();
  } catch (const ConfigError& e) {
    const std::string why = e.reason();
    EXPECT_EQ(e.key(), "estimator.rs_max_accel") << e.what();
    EXPECT_EQ(e.line(), line_of(path, "rs_max_accel =")) << e.what();
    EXPECT_NE(why.find("Rs adaptation speed-change gate"), std::string::npos) << why;
    EXPECT_NE(why.find("estimator group"), std::string::npos) << why;
    EXPECT_NE(why.find("becomes 0"), std::string::npos) << why;
  }
  // The same file sensored or V/f: the estimate is not used (V/f: no observer at all), so the
  // estimator group's range does not refuse the fixed-point build.
  EXPECT_NO_THROW(load_for_fixed_point(afo::test::write_scenario("q_rs_gate_sensored", "sensored", 1.0, gate)));
  EXPECT_NO_THROW(load_for_fixed_point(afo::test::write_scenario("q_rs_gate_vf", "vf", 1.0, gate)));
  // 20 kHz sensored (encoder coefficient 127.3) fits.
  EXPECT_NO_THROW(load_for_fixed_point(
      afo::test::write_scenario("q24_encoder_ok", "sensored", 1.0, "[inverter]\npwm_frequency = 20000.0\n")));
  // Sensorless, the encoder's coefficient is not used: 25 kHz is fine.
  EXPECT_NO_THROW(load_for_fixed_point(
      afo::test::write_scenario("q24_sensorless_25k", "sensorless", 1.0, "[inverter]\npwm_frequency = 25000.0\n")));
}

TEST(BadScenario, FixedPointRejectionNamesTheMotorFileKey) {
  std::string motor;
  const std::string path = scenario_with_edited_motor("fast", "max_speed = 300.0", "max_speed = 20000.0", motor);
  try {
    load_for_fixed_point(path);
    FAIL();
  } catch (const ConfigError& e) {
    // 1.5 x 20000 rad/s x 2 pole pairs / (2 pi 50 Hz) = 191 pu: the estimator's speed clamp
    EXPECT_EQ(e.file(), motor);
    EXPECT_EQ(e.key(), "operating_limits.max_speed");
    EXPECT_EQ(e.line(), line_of(motor, "max_speed = 20000.0"));
    EXPECT_NE(e.reason().find("speed clamp"), std::string::npos) << e.reason();
  }
}

// Every committed scenario passes the check (it runs in load_scenario); the quantities closest
// to Q24's limits are printed (docs/reliability.md quotes them).
TEST(FixedPointRange, EveryCommittedScenarioFits) {
  std::map<std::string, std::pair<double, std::string>> largest, smallest;
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(afo::test::source_path("scenarios"))) {
    if (e.path().extension() != ".toml") continue;
    ++n;
    afo::host::Scenario sc;
    ASSERT_NO_THROW(sc = afo::host::load_scenario(e.path().string())) << e.path();
    for (const auto& q : afo::host::fixed_point_quantities(sc.drive)) {
      ASSERT_TRUE(q.fits()) << e.path() << ": " << q.reason();
      const double a = std::fabs(q.value);
      auto& big = largest[q.quantity];
      if (a > big.first) big = {a, e.path().filename().string()};
      auto& small = smallest[q.quantity];
      if (a > 0.0 && (small.first == 0.0 || a < small.first)) small = {a, e.path().filename().string()};
    }
  }
  EXPECT_GT(n, 30);
  std::vector<std::pair<double, std::string>> top, bottom;
  for (const auto& [k, v] : largest) top.push_back({v.first, k + " (" + v.second + ")"});
  for (const auto& [k, v] : smallest) if (v.first > 0.0) bottom.push_back({v.first, k + " (" + v.second + ")"});
  std::sort(top.rbegin(), top.rend());
  std::sort(bottom.begin(), bottom.end());
  std::printf("%d scenarios; largest quantities (Q24 limit 128):\n", n);
  for (size_t k = 0; k < 6 && k < top.size(); ++k) std::printf("  %10.4g  %s\n", top[k].first, top[k].second.c_str());
  std::printf("smallest non-zero quantities in Q24 LSB (2^-24):\n");
  for (size_t k = 0; k < 6 && k < bottom.size(); ++k)
    std::printf("  %10.4g  %s\n", bottom[k].first / afo::host::kQ24Lsb, bottom[k].second.c_str());
}

// Why the rule: the configuration rejected above (sensored at 25 kHz, encoder coefficient 159 pu),
// built in code past the check, runs fine in float but the Q24 firmware's saturated coefficient
// (128) reads the speed 20 % low, so the rotor runs about 25 % fast; at 20 kHz (127.3) both agree.
TEST(FixedPointRange, RejectedEncoderGainRunsTheQ24RotorFast) {
  for (double f : {20000.0, 25000.0}) {
    afo::host::Scenario s = afo::host::load_scenario(afo::test::source_path("scenarios/sensored_steps.toml"));
    s.plant.inverter.pwm_frequency = f;
    const int16_t mode = s.drive.mode;
    s.drive = afo::host::product_drive_config(s.plant.motor, s.plant);
    s.drive.mode = mode;
    s.isr_time = 0.25 / f;
    const bool fits = afo::host::fixed_point_issues(s.drive).empty();
    EXPECT_EQ(fits, f < 22000.0);
    double worst[2] = {0.0, 0.0};
    for (int fixed = 0; fixed < 2; ++fixed) {
      afo::host::Trace t = afo::host::run_scenario_trace(s, nullptr, fixed == 1);
      const auto& time = t.cols["t"];
      const auto& wm = t.cols["omega_m"];
      const auto& wr = t.cols["omega_ref"];
      for (size_t k = 0; k < time.size(); ++k)  // the settled end of each reference segment
        if (std::fabs(wr[k]) > 1.0 && std::fmod(time[k], 0.5) > 0.4) worst[fixed] = std::max(worst[fixed], std::fabs(wm[k] / wr[k] - 1.0));
    }
    std::printf("%.0f Hz sensored: max |omega_m / omega_ref - 1| float %.3f, Q24 %.3f\n", f, worst[0], worst[1]);
    EXPECT_LT(worst[0], 0.01);
    if (fits) EXPECT_LT(worst[1], 0.01);
    else EXPECT_GT(worst[1], 0.2);
  }
}

TEST(BadScenario, BadModeNamed) {
  auto path = afo::test::write_scenario("bad_mode", "turbo", 1.0, "");
  try {
    afo::host::load_scenario(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "scenario.mode");
    EXPECT_EQ(e.line(), line_of(path, "mode ="));
  }
}

TEST(BadScenario, BadMotorFileReportsTheMotorFile) {
  std::string motor;
  const std::string path = scenario_with_edited_motor("bad_lm", "lm = 0.5406", "lm = 0.9000", motor);
  try {
    afo::host::load_scenario(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), motor);
    EXPECT_EQ(e.key(), "equivalent_circuit.lm");
    EXPECT_EQ(e.line(), line_of(motor, "lm = 0.9000"));
  }
}

TEST(BadScenario, HilProgramWritesNothingForABadFile) {
  auto path = afo::test::write_scenario("bad_for_cli", "sensored", 1.0, "[inverter]\nmodel = \"ideal\"\n");
  const std::string out = afo::test::scratch_file("afo_scenarios_", "cli_out_bad");
  EXPECT_NE(afo::test::run_command(std::string(AFO_HIL_BIN) + " " + path + " --out " + out + " --no-plot 2> " + out + ".err"), 0);
  const std::string msg = afo::test::read_file(out + ".err");
  EXPECT_NE(msg.find(path + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("inverter.model"), std::string::npos) << msg;
  EXPECT_FALSE(std::ifstream(out + "/bad_for_cli.csv").good());
}
