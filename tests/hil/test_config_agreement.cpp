// One product configuration: the rules of firmware/default_config.h (target code) are what the
// scenario reader, the PIL format, afodrive-design --emit-config and the C2000 build all use, and
// the one field list (firmware/config_fields.h) covers every member of DriveConfig. Each test
// fails if one of those views disagrees with the others.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../common/run_command.h"
#include "../common/scenario_file.h"
#include "config/config_error.h"
#include "firmware/config_fields.h"
#include "firmware/default_config.h"
#include "hal_c2000/c2000_drive_config.h"
#include "hal_cortex_m/pil_format.h"
#include "hal_host/drive_config_io.h"
#include "hal_host/scenario.h"
#include "hal_host/hil_simulation.h"

namespace {

using afo::fw::ConfigField;
using afo::fw::DriveConfig;

// Number of members of an aggregate (brace-initialisable from N convertible values; an array
// member counts its elements, by brace elision). The probe leaves members out and elides the
// arrays' braces on purpose: clang warns about both even in the unevaluated context.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wmissing-braces"
struct AnyValue {
  template <typename X>
  operator X() const;
};
template <typename T, typename... A>
constexpr auto brace_init(int) -> decltype(T{std::declval<A>()...}, true) {
  return true;
}
template <typename T, typename... A>
constexpr bool brace_init(...) {
  return false;
}
template <typename T, typename... A>
constexpr size_t member_count() {
  if constexpr (brace_init<T, A..., AnyValue>(0)) return member_count<T, A..., AnyValue>();
  else return sizeof...(A);
}
#pragma GCC diagnostic pop

struct CountByTable {
  std::vector<std::pair<std::string, int>> counts;
  template <typename X>
  void operator()(const ConfigField& f, X&) {
    if (counts.empty() || counts.back().first != f.table) counts.push_back({f.table, 0});
    ++counts.back().second;
  }
};

// Every field as text, by table.key (floats as their bits), for comparisons that name the field.
struct Fields {
  std::vector<std::pair<std::string, std::string>> v;
  void operator()(const ConfigField& f, float& x) {
    uint32_t u;
    std::memcpy(&u, &x, 4);
    std::ostringstream s;
    s << x << " (0x" << std::hex << u << ")";
    v.push_back({std::string(f.table) + "." + f.key, s.str()});
  }
  template <typename X>
  void operator()(const ConfigField& f, X& x) {
    v.push_back({std::string(f.table) + "." + f.key, std::to_string(+x)});
  }
};
Fields fields(DriveConfig c) {
  Fields f;
  afo::fw::visit_config_fields(f, c);
  return f;
}
void expect_same(const DriveConfig& a, const DriveConfig& b, const std::string& what) {
  const Fields fa = fields(a), fb = fields(b);
  ASSERT_EQ(fa.v.size(), fb.v.size());
  for (size_t k = 0; k < fa.v.size(); ++k) EXPECT_EQ(fa.v[k].second, fb.v[k].second) << what << ": " << fa.v[k].first;
}

afo::cfg::MotorParams paper() { return afo::cfg::load_motor_file(afo::test::source_path("motors/paper_250w.toml")); }

}  // namespace

TEST(ConfigAgreement, FieldListCoversEveryMember) {
  CountByTable c;
  DriveConfig d{};
  afo::fw::visit_config_fields(c, d);
  const std::vector<std::pair<std::string, int>> expected = {
      {"scenario", 1},
      {"motor", static_cast<int>(member_count<afo::fw::MotorConfig>())},
      {"board", static_cast<int>(member_count<afo::fw::BoardConfig>())},
      {"control", static_cast<int>(member_count<afo::fw::ControlDesign>())},
      {"estimator", static_cast<int>(member_count<afo::fw::EstimatorDesign>())},
      {"protection", static_cast<int>(member_count<afo::fw::ProtectionConfig>())}};
  EXPECT_EQ(c.counts, expected);
  EXPECT_EQ(member_count<DriveConfig>(), 6u) << "a new group of DriveConfig needs its table in the field list";
}

// Each field reaches its own member: set one field at a time through the list and check that the
// PIL words and a TOML round trip carry exactly that change.
TEST(ConfigAgreement, PilFormatAndTomlCarryEveryFieldSeparately) {
  afo::plant::PlantConfig plant;
  const DriveConfig base = afo::host::product_drive_config(paper(), plant);
  const int n = afo::pil::config_words();
  struct SetNth {
    int target, k = 0;
    void operator()(const ConfigField& f, float& x) {
      if (k++ != target) return;  // another value inside the field's range
      if (f.max > 1e29f) x = x * 1.25f + 0.5f;
      else x = x < f.max ? 0.5f * (x + f.max) : 0.5f * (x + f.min);
    }
    void operator()(const ConfigField&, int16_t& x) {
      if (k++ == target) x = static_cast<int16_t>(x == 2 ? 3 : 2);
    }
    void operator()(const ConfigField&, uint16_t& x) {
      if (k++ == target) x = static_cast<uint16_t>(x + 1);
    }
    void operator()(const ConfigField&, bool& x) {
      if (k++ == target) x = !x;
    }
  };
  for (int i = 0; i < n; ++i) {
    DriveConfig changed = base;
    SetNth set{i};
    afo::fw::visit_config_fields(set, changed);
    ASSERT_EQ(set.k, n);
    std::vector<uint32_t> words(static_cast<size_t>(n));
    afo::pil::WordWriter w(words.data());
    afo::pil::visit_config(w, changed);
    DriveConfig back = base;
    afo::pil::WordReader r(words.data());
    afo::pil::visit_config(r, back);
    expect_same(back, changed, "PIL field " + std::to_string(i));
    // The TOML file of the change, applied to the unchanged configuration, gives the change
    // (design tables), or is rejected as made for another motor or board.
    std::ostringstream toml;
    afo::host::write_drive_config(toml, changed);
    const std::string path = afo::test::scratch_file("afo_scenarios_", "one_field.toml");
    std::ofstream(path) << toml.str();
    DriveConfig applied = base;
    const std::string name = fields(changed).v[static_cast<size_t>(i)].first;
    const bool board_or_motor = name.rfind("motor.", 0) == 0 || name.rfind("board.", 0) == 0;
    if (board_or_motor) {
      EXPECT_THROW(afo::host::apply_drive_config_file(path, applied), afo::cfg::ConfigError) << name;
    } else {
      afo::host::apply_drive_config_file(path, applied);
      expect_same(applied, changed, "TOML " + name);
    }
  }
}

// The scenario reader's configuration is the target rule applied to the motor file and the
// simulated power stage, bit for bit.
TEST(ConfigAgreement, ScenarioDefaultIsTheTargetRule) {
  const auto s = afo::host::load_scenario(afo::test::write_scenario("defaults_only", "sensorless", 1.0, ""));
  const DriveConfig target = afo::fw::default_drive_config(afo::host::motor_config(s.plant.motor),
                                                           afo::host::board_config(s.plant));
  expect_same(s.drive, target, "scenario vs default_drive_config");
}

// afodrive-design --emit-config writes the whole configuration the firmware runs with; a scenario
// naming it ([scenario] drive_config) runs exactly that. The product design file designs the
// product configuration, so the emitted file equals the defaults.
TEST(ConfigAgreement, EmittedConfigIsWhatTheFirmwareRuns) {
  const std::string emitted = afo::test::scratch_file("afo_scenarios_", "emitted_config.toml");
  const std::string cmd = std::string(AFO_DESIGN_BIN) + " --design " + afo::test::source_path("designs/product_250w.toml") +
                          " --out " + afo::test::scratch_file("afo_scenarios_", "design_out") +
                          " --no-plots --quick --emit-config " + emitted + " > /dev/null 2>&1";
  ASSERT_EQ(afo::test::run_command(cmd), 0) << cmd;
  const auto defaults = afo::host::load_scenario(afo::test::write_scenario("defaults_for_emit", "sensorless", 1.0, ""));
  // A configuration file applied to a configuration whose design tables are all different.
  const auto applied = [&](const std::string& path) {
    DriveConfig c = defaults.drive;
    c.control = afo::fw::ControlDesign{};
    c.estimator = afo::fw::EstimatorDesign{};
    c.protection = afo::fw::ProtectionConfig{};
    afo::host::apply_drive_config_file(path, c);
    return c;
  };
  expect_same(applied(emitted), defaults.drive, "emitted file vs defaults");
  // The committed example of docs/file-formats.md is that file: regenerate it with the command in
  // designs/product_250w.toml when the configuration changes.
  expect_same(applied(afo::test::source_path("designs/product_250w_config.toml")), defaults.drive,
              "designs/product_250w_config.toml vs defaults");
  // And through a scenario, where the scenario's own tables still win.
  const std::string sc = afo::test::write_scenario("names_drive_config", "sensorless", 1.0,
                                                   "[control]\nspeed_bandwidth = 25.0\n");
  {
    std::string text = afo::test::read_file(sc);
    text.replace(text.find("[scenario]\n"), 11, "[scenario]\ndrive_config = \"" + emitted + "\"\n");
    std::ofstream(sc) << text;
  }
  const auto named = afo::host::load_scenario(sc);
  DriveConfig expected = defaults.drive;
  expected.control.speed_bandwidth = 25.0f;
  expect_same(named.drive, expected, "scenario naming the emitted file");
}

TEST(ConfigAgreement, ConfigFileForAnotherMotorIsRejected) {
  afo::plant::PlantConfig plant;
  const DriveConfig other = afo::host::product_drive_config(
      afo::cfg::load_motor_file(afo::test::source_path("motors/generic_2p2kw.toml")), plant);
  const std::string path = afo::test::scratch_file("afo_scenarios_", "other_motor_config.toml");
  {
    std::ofstream f(path);
    afo::host::write_drive_config(f, other);
  }
  DriveConfig mine = afo::host::product_drive_config(paper(), plant);
  try {
    afo::host::apply_drive_config_file(path, mine);
    FAIL() << "a configuration of another motor was accepted";
  } catch (const afo::cfg::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "motor.rs") << e.what();
  }
}

TEST(ConfigAgreement, BadValueInConfigFileNamesFileLineAndKey) {
  const std::string path = afo::test::scratch_file("afo_scenarios_", "bad_config.toml");
  std::ofstream(path) << "[control]\nspeed_bandwidth = 20.0\nvoltage_margin = 1.5\n";
  afo::plant::PlantConfig plant;
  DriveConfig c = afo::host::product_drive_config(paper(), plant);
  try {
    afo::host::apply_drive_config_file(path, c);
    FAIL();
  } catch (const afo::cfg::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "control.voltage_margin");
    EXPECT_EQ(e.line(), 3);
  }
}

// The C2000 build computes its configuration on the target from a generated motor header and the
// board's data: the header is what the motor file says (regenerated here and compared byte for
// byte), and the result is the host's rule for that motor and board.
TEST(ConfigAgreement, C2000ConfigIsTheRuleForTheMotorFile) {
  const std::string header = afo::test::scratch_file("afo_scenarios_", "motor_config.h");
  const std::string cmd = std::string(AFO_DESIGN_BIN) + " --design " + afo::test::source_path("designs/product_250w.toml") +
                          " --motor-header " + header + " > /dev/null 2>&1";
  ASSERT_EQ(afo::test::run_command(cmd), 0) << cmd;
  EXPECT_EQ(afo::test::read_file(header), afo::test::read_file(afo::test::source_path("hal/c2000/include/hal_c2000/motor_config.h")))
      << "hal/c2000/include/hal_c2000/motor_config.h is out of date: regenerate it (docs/target-c2000.md)";
  const DriveConfig c2000 = afo::c2000::c2000_drive_config(afo::fw::kModeSensorless);
  const DriveConfig host = afo::fw::default_drive_config(afo::host::motor_config(paper()), afo::c2000::c2000_board());
  expect_same(c2000, host, "C2000 vs host rule");
  // The documented rule for the low-speed speed loop (docs/equations.md 8.8): Kp n / 7.2.
  EXPECT_NEAR(c2000.control.speed_bandwidth_low_speed, 870.075867 / 7.2, 1e-3);
}
