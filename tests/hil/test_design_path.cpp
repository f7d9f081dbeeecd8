// the gains `afodrive-design --emit-config` writes are what the host closed loop
// runs with when a scenario names them ([estimator] gains_file): the product design file emits
// exactly the firmware's default estimator configuration.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "../common/run_command.h"
#include "../common/scenario_file.h"
#include "../common/scratch_dir.h"
#include "config/config_error.h"
#include "hal_host/scenario.h"

TEST(DesignPath, EmittedGainsAreTheFirmwareDefaults) {
  const std::string gains = afo::test::scratch_file("afo_scenarios_", "emitted_gains.toml");
  const std::string cmd = std::string(AFO_DESIGN_BIN) + " --design " + afo::test::source_path("designs/product_250w.toml") +
                          " --out " + afo::test::scratch_file("afo_scenarios_", "design_out") +
                          " --no-plots --quick --emit-config " + gains + " > /dev/null 2>&1";
  ASSERT_EQ(afo::test::run_command(cmd), 0) << cmd;
  const auto with_file = afo::host::load_scenario(
      afo::test::write_scenario("with_gains_file", "sensorless", 1.0, "[estimator]\ngains_file = \"" + gains + "\"\n"));
  const auto defaults = afo::host::load_scenario(afo::test::write_scenario("defaults", "sensorless", 1.0, ""));
  const auto& a = with_file.drive.estimator;
  const auto& b = defaults.drive.estimator;
  EXPECT_EQ(a.gain_design, b.gain_design);
  EXPECT_FLOAT_EQ(a.pole_factor, b.pole_factor);
  EXPECT_NEAR(a.slip_margin, b.slip_margin, 1e-5f);
  EXPECT_FLOAT_EQ(a.speed_kp, b.speed_kp);
  EXPECT_FLOAT_EQ(a.speed_ki, b.speed_ki);
}

TEST(DesignPath, BadGainsFileNamesFileAndKey) {
  const std::string gains = afo::test::scratch_file("afo_scenarios_", "bad_gains_emitted.toml");
  std::ofstream(gains) << "[observer]\ngain = \"stabilised\"\nk = 1.0\nslip_margin = 46.5\n[speed_adaptation]\nkp = -3.0\nki = 3.0\n";
  try {
    afo::host::load_scenario(afo::test::write_scenario("bad_gains", "sensorless", 1.0, "[estimator]\ngains_file = \"" + gains + "\"\n"));
    FAIL();
  } catch (const afo::cfg::ConfigError& e) {
    EXPECT_EQ(e.file(), gains);
    EXPECT_EQ(e.key(), "speed_adaptation.kp");
    EXPECT_EQ(e.line(), 6);
  }
}
