// Motor files: the paper's motor converts as docs/equations.md section 10 says, and each kind of bad input is
// reported with file, line and key.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "config/config_error.h"
#include "config/motor_params.h"

using afo::cfg::ConfigError;
using afo::cfg::MotorParams;

namespace {
const std::string kPaper = std::string(AFO_SOURCE_DIR) + "/motors/paper_250w.toml";

std::string write_temp(const std::string& name, const std::string& text) {
  std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string paper_text() {
  std::ifstream f(kPaper);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

int line_of(const std::string& text, const std::string& needle) {
  auto pos = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}
}  // namespace

TEST(MotorFile, PaperMotorMatchesMathNote) {
  MotorParams m = afo::cfg::load_motor_file(kPaper);
  EXPECT_NEAR(m.rs, 38.0061, 1e-4);
  EXPECT_NEAR(m.rr, 28.0136, 1e-4);
  EXPECT_NEAR(m.ls, 1.153511, 1e-6);
  EXPECT_NEAR(m.lr, 1.153511, 1e-6);
  EXPECT_NEAR(m.lm, 0.993924, 1e-6);
  EXPECT_NEAR(m.sigma(), 0.257557, 1e-6);
  EXPECT_NEAR(m.t_r(), 0.041177, 1e-6);
  EXPECT_NEAR(m.l_sigma(), 0.297095, 1e-6);
  EXPECT_NEAR(m.n(), 2.90025, 1e-5);
  EXPECT_EQ(m.pole_pairs, 2);
}

TEST(MotorFile, BuiltInPaperMotorEqualsFile) {
  MotorParams f = afo::cfg::load_motor_file(kPaper);
  MotorParams b = afo::cfg::paper_motor();
  EXPECT_DOUBLE_EQ(f.rs, b.rs);
  EXPECT_DOUBLE_EQ(f.rr, b.rr);
  EXPECT_DOUBLE_EQ(f.ls, b.ls);
  EXPECT_DOUBLE_EQ(f.lm, b.lm);
  EXPECT_DOUBLE_EQ(f.inertia, b.inertia);
  EXPECT_DOUBLE_EQ(f.rated_flux, b.rated_flux);
  EXPECT_DOUBLE_EQ(f.max_current, b.max_current);
}

struct BadCase {
  const char* what;
  const char* from;
  const char* to;
  const char* key;
  const char* reason_part;
};

class BadMotorFile : public testing::TestWithParam<BadCase> {};

TEST_P(BadMotorFile, ReportsFileLineAndKey) {
  const BadCase& c = GetParam();
  std::string text = replace(paper_text(), c.from, c.to);
  std::string path = write_temp(std::string("bad_motor_") + c.key + ".toml", text);
  try {
    afo::cfg::load_motor_file(path);
    FAIL() << "accepted a motor file with " << c.what;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_EQ(e.line(), line_of(text, c.to)) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.reason_part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path + ":"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, BadMotorFile,
    testing::Values(
        BadCase{"negative resistance", "rs = 0.0658", "rs = -0.0658", "equivalent_circuit.rs", "positive"},
        BadCase{"Lm >= Ls", "lm = 0.5406", "lm = 0.7", "equivalent_circuit.lm", "Lm < Ls"},
        BadCase{"zero inertia", "inertia = 0.0007", "inertia = 0.0", "mechanics.inertia", "positive"},
        BadCase{"text for a number", "torque = 1.5", "torque = \"1.5\"", "nameplate.torque", "number"},
        BadCase{"a misspelt key", "viscous_friction = 0.0", "viscous_fricton = 0.0",
                "mechanics.viscous_fricton", "unknown key"},
        BadCase{"unknown units", "units = \"pu\"", "units = \"percent\"", "equivalent_circuit.units", "must be"},
        BadCase{"fractional pole pairs", "pole_pairs = 2", "pole_pairs = 2.5", "motor.pole_pairs", "integer"}),
    [](const testing::TestParamInfo<BadCase>& param_info) {
      std::string name = param_info.param.key;
      for (char& ch : name) if (ch == '.') ch = '_';
      return name;
    });

TEST(MotorFile, SyntaxErrorHasLine) {
  std::string text = paper_text() + "\n[broken\n";
  std::string path = write_temp("syntax.toml", text);
  try {
    afo::cfg::load_motor_file(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), line_of(text, "[broken"));
    EXPECT_NE(std::string(e.what()).find("syntax"), std::string::npos);
  }
}

TEST(MotorFile, MissingTableNamed) {
  std::string text = replace(paper_text(), "[mechanics]", "[mechanix]");
  std::string path = write_temp("missing.toml", text);
  try {
    afo::cfg::load_motor_file(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "mechanics");
  }
}
