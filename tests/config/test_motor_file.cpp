// Motor files: the paper's motor converts as docs/equations.md section 10 says, and each kind of bad input is
// reported with file, line and key.
#include <gtest/gtest.h>

#include "config/config_error.h"
#include "config/motor_params.h"
#include "motor_text.h"

using afo::cfg::ConfigError;
using afo::cfg::MotorParams;

namespace {
const std::string kPaper = std::string(AFO_SOURCE_DIR) + "/motors/paper_250w.toml";

using afo::test::line_of;
using afo::test::replace;

std::string write_temp(const std::string& name, const std::string& text) {
  return afo::test::write_motor(name, text);
}

std::string paper_text() { return afo::test::read_text(kPaper); }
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
  const std::string text = replace(paper_text(), c.from, c.to);
  afo::test::expect_rejected(std::string("bad_motor_") + c.key + ".toml", text, c.key, line_of(text, c.to),
                             c.reason_part);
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

// The files that predate the optional tables read as they always did: the same values, and
// none of the new keys or tables (absent, not defaulted to something the plant would use).
TEST(MotorFile, ExistingFilesReadAsBefore) {
  const MotorParams g = afo::cfg::load_motor_file(std::string(AFO_SOURCE_DIR) + "/motors/generic_2p2kw.toml");
  EXPECT_EQ(g.pole_pairs, 2);
  EXPECT_DOUBLE_EQ(g.rated_power, 2200.0);
  EXPECT_DOUBLE_EQ(g.rated_voltage_ll_rms, 400.0);
  EXPECT_DOUBLE_EQ(g.rated_torque, 14.5);
  EXPECT_DOUBLE_EQ(g.rated_current_rms, 4.8);
  EXPECT_DOUBLE_EQ(g.rs, 2.9);
  EXPECT_DOUBLE_EQ(g.rr, 2.4);
  EXPECT_DOUBLE_EQ(g.ls, 0.292);
  EXPECT_DOUBLE_EQ(g.lm, 0.280);
  EXPECT_DOUBLE_EQ(g.inertia, 0.0062);
  EXPECT_DOUBLE_EQ(g.viscous_friction, 0.001);
  EXPECT_DOUBLE_EQ(g.rated_flux, 0.95);
  EXPECT_DOUBLE_EQ(g.max_current, 13.0);
  for (const MotorParams& m : {g, afo::cfg::load_motor_file(kPaper)}) {
    EXPECT_FALSE(m.rated_speed || m.rated_power_factor || m.rated_efficiency) << m.name;
    EXPECT_EQ(m.connection, afo::cfg::Connection::kUnknown) << m.name;
    EXPECT_FALSE(m.saturation || m.iron_loss || m.friction || m.thermal) << m.name;
    EXPECT_DOUBLE_EQ(m.lm_incremental(3.0), m.lm) << m.name;
    EXPECT_DOUBLE_EQ(m.friction_torque(100.0), m.viscous_friction * 100.0) << m.name;
  }
}
