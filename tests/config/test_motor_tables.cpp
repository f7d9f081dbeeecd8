// The motor file's optional tables and nameplate keys (docs/file-formats.md, section 1): a good
// file of each kind reads to the right SI values (so a reader that ignored the table fails),
// and each kind of bad value is rejected with file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

#include "config/config_error.h"
#include "config/motor_params.h"
#include "motor_text.h"

using afo::cfg::MotorParams;
using afo::test::line_of;
using afo::test::replace;

namespace {
constexpr double kPi = 3.14159265358979323846;

// The generic 2.2 kW machine with every optional key and table.
const char* const kFull = R"([motor]
name = "test motor"
pole_pairs = 2

[nameplate]
power = 2200.0
voltage_ll_rms = 400.0
frequency = 50.0
torque = 14.5
current_rms = 4.8
speed_rpm = 1440.0
power_factor = 0.81
efficiency = 0.85
connection = "delta"

[equivalent_circuit]
units = "si"
rs = 2.9
rr = 2.4
ls = 0.292
lr = 0.292
lm = 0.280

[mechanics]
inertia = 0.0062

[operating_limits]
rated_flux = 0.95
max_current = 13.0
max_speed = 300.0

[iron_loss]
r_fe = 1500.0

[friction]
coulomb = 0.05
viscous = 0.001
windage = 0.2

[thermal]
reference_temperature = 75.0
rotor_reference_temperature = 80.0
stator_temperature_coefficient = 0.0039
rotor_temperature_coefficient = 0.0041
ambient_temperature = 25.0
thermal_resistance = 0.25
thermal_capacitance = 4000.0

[saturation]
kind = "table"
current = [1.0, 2.0, 3.0, 4.0]
flux = [0.28, 0.55, 0.78, 0.95]
)";

// The [saturation] table of kFull, for replacing it by other forms.
const char* const kSaturation = R"([saturation]
kind = "table"
current = [1.0, 2.0, 3.0, 4.0]
flux = [0.28, 0.55, 0.78, 0.95]
)";

MotorParams load_text(const std::string& name, const std::string& text) {
  return afo::cfg::load_motor_file(afo::test::write_motor(name + ".toml", text));
}

std::string with_saturation(const std::string& table) { return replace(kFull, kSaturation, table); }
}  // namespace

// --- good files -----------------------------------------------------------------------------

TEST(MotorTables, NameplateKeys) {
  const MotorParams m = load_text("nameplate", kFull);
  ASSERT_TRUE(m.rated_speed.has_value());
  EXPECT_NEAR(*m.rated_speed, 1440.0 * 2.0 * kPi / 60.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.rated_power_factor.value(), 0.81);
  EXPECT_DOUBLE_EQ(m.rated_efficiency.value(), 0.85);
  EXPECT_EQ(m.connection, afo::cfg::Connection::kDelta);
  EXPECT_DOUBLE_EQ(m.rated_power, 2200.0);
  EXPECT_DOUBLE_EQ(m.rated_current_rms, 4.8);
}

TEST(MotorTables, IronLossResistance) {
  const MotorParams m = load_text("iron_r", kFull);
  ASSERT_TRUE(m.iron_loss.has_value());
  EXPECT_DOUBLE_EQ(m.iron_loss->r_fe, 1500.0);
}

TEST(MotorTables, IronLossFromLossAtMagnetisingVoltage) {
  // 3 phases of E_ll / sqrt(3) each: R_fe = E_ll^2 / P.
  const MotorParams m = load_text("iron_emf", replace(kFull, "r_fe = 1500.0", "loss = 120.0\nemf_ll_rms = 380.0"));
  EXPECT_NEAR(m.iron_loss->r_fe, 380.0 * 380.0 / 120.0, 1e-9);
  const double e_phase = 380.0 / std::sqrt(3.0);
  EXPECT_NEAR(3.0 * e_phase * e_phase / m.iron_loss->r_fe, 120.0, 1e-9);  // gives back the loss
}

TEST(MotorTables, IronLossFromLossAtTerminalVoltage) {
  // No load, rotor branch open: E = V X_m / |Rs + j X_s| at the stated frequency.
  const MotorParams m =
      load_text("iron_v", replace(kFull, "r_fe = 1500.0", "loss = 120.0\nvoltage_ll_rms = 400.0\nfrequency = 40.0"));
  const double w = 2.0 * kPi * 40.0;
  const double e_ll = 400.0 * w * 0.280 / std::hypot(2.9, w * 0.292);
  EXPECT_NEAR(m.iron_loss->r_fe, e_ll * e_ll / 120.0, 1e-9);
  // Without `frequency` the nameplate frequency holds.
  const MotorParams n = load_text("iron_v50", replace(kFull, "r_fe = 1500.0", "loss = 120.0\nvoltage_ll_rms = 400.0"));
  const double w50 = 2.0 * kPi * 50.0;
  const double e50 = 400.0 * w50 * 0.280 / std::hypot(2.9, w50 * 0.292);
  EXPECT_NEAR(n.iron_loss->r_fe, e50 * e50 / 120.0, 1e-9);
}

TEST(MotorTables, Friction) {
  const MotorParams m = load_text("friction", kFull);
  ASSERT_TRUE(m.friction.has_value());
  const double w_n = 1440.0 * 2.0 * kPi / 60.0;
  EXPECT_DOUBLE_EQ(m.friction->coulomb, 0.05);
  EXPECT_DOUBLE_EQ(m.viscous_friction, 0.001);
  EXPECT_DOUBLE_EQ(m.friction->windage, 0.2);
  EXPECT_NEAR(m.friction->windage_speed, w_n, 1e-12);
  // Coulomb + viscous + fan law, opposing the rotation either way.
  EXPECT_NEAR(m.friction_torque(w_n), 0.05 + 0.001 * w_n + 0.2, 1e-12);
  EXPECT_NEAR(m.friction_torque(-0.5 * w_n), -(0.05 + 0.001 * 0.5 * w_n + 0.2 * 0.25), 1e-12);
  EXPECT_DOUBLE_EQ(m.friction_torque(0.0), 0.0);
}

TEST(MotorTables, WindageFromLossAtRatedSpeed) {
  const MotorParams m = load_text("windage_loss", replace(kFull, "windage = 0.2", "windage_loss = 30.0"));
  const double w_n = 1440.0 * 2.0 * kPi / 60.0;
  EXPECT_NEAR(m.friction->windage, 30.0 / w_n, 1e-12);
  EXPECT_NEAR(m.friction_torque(w_n) * w_n, (0.05 + 0.001 * w_n) * w_n + 30.0, 1e-9);
}

TEST(MotorTables, ThermalResistancesAgainstTemperature) {
  const MotorParams m = load_text("thermal", kFull);
  ASSERT_TRUE(m.thermal.has_value());
  EXPECT_DOUBLE_EQ(m.thermal->stator_reference_temperature, 75.0);
  EXPECT_DOUBLE_EQ(m.thermal->rotor_reference_temperature, 80.0);
  EXPECT_DOUBLE_EQ(m.thermal->ambient_temperature, 25.0);
  EXPECT_DOUBLE_EQ(m.thermal->thermal_resistance.value(), 0.25);
  EXPECT_DOUBLE_EQ(m.thermal->thermal_capacitance.value(), 4000.0);
  // R(T) = R_ref (1 + a (T - 20)) / (1 + a (T_ref - 20)), a at 20 C.
  EXPECT_DOUBLE_EQ(m.rs_at(75.0), 2.9);
  EXPECT_NEAR(m.rs_at(20.0), 2.9 / (1.0 + 0.0039 * 55.0), 1e-12);
  EXPECT_NEAR(m.rs_at(120.0), 2.9 * (1.0 + 0.0039 * 100.0) / (1.0 + 0.0039 * 55.0), 1e-12);
  EXPECT_NEAR(m.rr_at(20.0), 2.4 / (1.0 + 0.0041 * 60.0), 1e-12);
}

TEST(MotorTables, ThermalDefaultsAreCopperAndAluminium) {
  std::string text = replace(kFull, "rotor_reference_temperature = 80.0\n", "");
  text = replace(text, "stator_temperature_coefficient = 0.0039\n", "");
  text = replace(text, "rotor_temperature_coefficient = 0.0041\n", "");
  text = replace(text, "ambient_temperature = 25.0\n", "");
  const MotorParams m = load_text("thermal_defaults", text);
  EXPECT_DOUBLE_EQ(m.thermal->rotor_reference_temperature, 75.0);
  EXPECT_DOUBLE_EQ(m.thermal->stator_temperature_coefficient, 0.00393);
  EXPECT_DOUBLE_EQ(m.thermal->rotor_temperature_coefficient, 0.00403);
  EXPECT_DOUBLE_EQ(m.thermal->ambient_temperature, 40.0);
}

TEST(MotorTables, ThermalModelFromTimeConstantAndRatedRise) {
  const MotorParams m = load_text(
      "thermal_tau", replace(kFull, "thermal_resistance = 0.25\nthermal_capacitance = 4000.0",
                             "time_constant = 1800.0\nrated_temperature_rise = 80.0"));
  const double losses = 2200.0 * (1.0 / 0.85 - 1.0);
  EXPECT_NEAR(m.thermal->thermal_resistance.value(), 80.0 / losses, 1e-12);
  EXPECT_NEAR(m.thermal->thermal_capacitance.value(), 1800.0 / (80.0 / losses), 1e-9);
}

TEST(MotorTables, SaturationCurrentFluxTable) {
  const MotorParams m = load_text("sat_psi", kFull);
  ASSERT_TRUE(m.saturation.has_value());
  const double i[] = {1.0, 2.0, 3.0, 4.0}, psi[] = {0.28, 0.55, 0.78, 0.95};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(m.psi_m(i[k]), psi[k], 1e-12);
    EXPECT_NEAR(m.lm_static(i[k]), psi[k] / i[k], 1e-12);
  }
  EXPECT_LT(m.lm_incremental(3.5), m.lm_incremental(0.5));  // it saturates
}

TEST(MotorTables, SaturationCurrentLmTable) {
  const MotorParams m = load_text("sat_i_lm", with_saturation("[saturation]\nkind = \"table\"\n"
                                                              "current = [0.0, 1.0, 2.0, 4.0]\n"
                                                              "lm = [0.29, 0.29, 0.27, 0.23]\n"));
  EXPECT_NEAR(m.psi_m(1.0), 0.29, 1e-12);
  EXPECT_NEAR(m.psi_m(2.0), 0.54, 1e-12);
  EXPECT_NEAR(m.psi_m(4.0), 0.92, 1e-12);
  EXPECT_NEAR(m.i_m(0.92), 4.0, 1e-9);
}

TEST(MotorTables, SaturationFluxLmTable) {
  const MotorParams m = load_text("sat_psi_lm", with_saturation("[saturation]\nkind = \"table\"\n"
                                                                "flux = [0.3, 0.6, 0.9]\n"
                                                                "lm = [0.3, 0.28, 0.22]\n"));
  EXPECT_NEAR(m.i_m(0.3), 1.0, 1e-9);
  EXPECT_NEAR(m.i_m(0.6), 0.6 / 0.28, 1e-9);
  EXPECT_NEAR(m.i_m(0.9), 0.9 / 0.22, 1e-9);
}

TEST(MotorTables, SaturationInversePower) {
  const MotorParams m = load_text("sat_power", with_saturation("[saturation]\nkind = \"inverse_power\"\n"
                                                               "lm_unsaturated = 0.30\nbeta = 0.9\nexponent = 6.0\n"));
  for (double psi : {0.3, 0.95, 1.2}) {
    const double i = psi * (1.0 + std::pow(0.9 * psi, 6.0)) / 0.30;
    EXPECT_NEAR(m.i_m(psi), i, 1e-12 * i);
    EXPECT_NEAR(m.psi_m(i), psi, 1e-12);
  }
}

// The no-load points of a machine with a known linear magnetising branch: the reader must give
// back that branch (psi_m = Lm i_m) after removing the stator drop, with and without a
// core-loss current.
std::string no_load_table(double r_fe) {
  const double w = 2.0 * kPi * 50.0, rs = 2.9, x_ls = w * (0.292 - 0.280), x_m = w * 0.280;
  std::string v = "voltage_ll_rms = [", i = "current_rms = [";
  for (double e : {60.0, 120.0, 180.0, 231.0}) {  // air-gap voltage [V rms phase]
    const std::complex<double> ife = r_fe > 0.0 ? e / r_fe : 0.0;
    const std::complex<double> i0 = ife + std::complex<double>(0.0, -e / x_m);
    const std::complex<double> vt = e + std::complex<double>(rs, x_ls) * i0;
    v += std::to_string(std::abs(vt) * std::sqrt(3.0)) + ", ";
    i += std::to_string(std::abs(i0)) + ", ";
  }
  v.replace(v.size() - 2, 2, "]\n");
  i.replace(i.size() - 2, 2, "]\n");
  return "[saturation]\nkind = \"no_load\"\n" + v + i;
}

TEST(MotorTables, SaturationNoLoadCurveRemovesTheStatorDrop) {
  std::string text = with_saturation(no_load_table(0.0));
  text = replace(text, "[iron_loss]\nr_fe = 1500.0\n", "");
  const MotorParams m = load_text("sat_noload", text);
  ASSERT_TRUE(m.saturation.has_value());
  const double w = 2.0 * kPi * 50.0;
  for (double e : {60.0, 120.0, 180.0, 231.0}) {
    const double i_peak = std::sqrt(2.0) * e / (w * 0.280);
    EXPECT_NEAR(m.psi_m(i_peak), std::sqrt(2.0) * e / w, 1e-6) << e;  // to_string's 6 decimals
  }
}

TEST(MotorTables, SaturationNoLoadCurveRemovesTheCoreLossCurrent) {
  const MotorParams m = load_text("sat_noload_fe", with_saturation(no_load_table(1500.0)));
  const double w = 2.0 * kPi * 50.0;
  for (double e : {60.0, 120.0, 180.0, 231.0}) {
    const double i_peak = std::sqrt(2.0) * e / (w * 0.280);
    EXPECT_NEAR(m.psi_m(i_peak), std::sqrt(2.0) * e / w, 1e-6) << e;
  }
}

TEST(MotorTables, OptionalTablesAreOptional) {
  std::string text = kFull;
  for (const char* t : {"[iron_loss]\nr_fe = 1500.0\n", "[friction]\ncoulomb = 0.05\nviscous = 0.001\nwindage = 0.2\n"})
    text = replace(text, t, "");
  text = replace(text, kSaturation, "");
  text = text.substr(0, text.find("[thermal]"));
  const MotorParams m = load_text("no_tables", text);
  EXPECT_FALSE(m.saturation || m.iron_loss || m.friction || m.thermal);
  EXPECT_DOUBLE_EQ(m.psi_m(2.0), 0.56);  // the linear lm
  EXPECT_DOUBLE_EQ(m.lm_incremental(9.0), 0.280);
  EXPECT_DOUBLE_EQ(m.rs_at(150.0), 2.9);
}

// --- bad files ------------------------------------------------------------------------------

namespace {
// Named apart from test_motor_file.cpp's BadCase: two different structs of one name in two
// files of one program would break the one-definition rule (their template code is merged).
struct BadTableCase {
  const char* name;
  const char* from;
  const char* to;
  const char* key;
  const char* reason_part;
  const char* line_at = nullptr;  // text whose line the error names; default `to`
};

class BadMotorTable : public testing::TestWithParam<BadTableCase> {};
}  // namespace

TEST_P(BadMotorTable, ReportsFileLineAndKey) {
  const BadTableCase& c = GetParam();
  const std::string text = replace(kFull, c.from, c.to);
  afo::test::expect_rejected(std::string("bad_") + c.name + ".toml", text, c.key,
                             line_of(text, c.line_at ? c.line_at : c.to), c.reason_part);
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, BadMotorTable,
    testing::Values(
        // nameplate
        BadTableCase{"speed_above_synchronous", "speed_rpm = 1440.0", "speed_rpm = 1500.0", "nameplate.speed_rpm",
                "synchronous speed"},
        BadTableCase{"efficiency_percent", "efficiency = 0.85", "efficiency = 85.0", "nameplate.efficiency", "fraction"},
        BadTableCase{"power_factor_above_one", "power_factor = 0.81", "power_factor = 1.2", "nameplate.power_factor",
                "must lie in"},
        BadTableCase{"connection_unknown", "connection = \"delta\"", "connection = \"wye\"", "nameplate.connection",
                "\"star\" or \"delta\""},
        // iron loss
        BadTableCase{"iron_negative", "r_fe = 1500.0", "r_fe = -1500.0", "iron_loss.r_fe", "positive"},
        BadTableCase{"iron_twice", "r_fe = 1500.0", "r_fe = 1500.0\nloss = 120.0", "iron_loss.loss", "not both",
                "loss = 120.0"},
        BadTableCase{"iron_none", "r_fe = 1500.0", "frequency = 50.0", "iron_loss", "give r_fe", "[iron_loss]"},
        BadTableCase{"iron_loss_without_voltage", "r_fe = 1500.0", "loss = 120.0", "iron_loss",
                "the voltage the loss holds at", "[iron_loss]"},
        BadTableCase{"iron_unknown_key", "r_fe = 1500.0", "r_fe = 1500.0\nrfe = 1500.0", "iron_loss.rfe", "unknown key",
                "rfe = 1500.0\n"},
        // friction
        BadTableCase{"coulomb_negative", "coulomb = 0.05", "coulomb = -0.05", "friction.coulomb", "not be negative"},
        BadTableCase{"windage_twice", "windage = 0.2", "windage = 0.2\nwindage_loss = 30.0", "friction.windage_loss",
                "not both", "windage_loss = 30.0"},
        BadTableCase{"windage_without_speed", "speed_rpm = 1440.0\n", "", "friction.windage", "speed_rpm",
                "windage = 0.2"},
        BadTableCase{"viscous_twice", "inertia = 0.0062", "inertia = 0.0062\nviscous_friction = 0.001", "friction.viscous",
                "give it once", "viscous = 0.001"},
        // thermal
        BadTableCase{"temperature_range", "reference_temperature = 75.0", "reference_temperature = 400.0",
                "thermal.reference_temperature", "must lie in"},
        BadTableCase{"coefficient_percent", "stator_temperature_coefficient = 0.0039",
                "stator_temperature_coefficient = 0.39", "thermal.stator_temperature_coefficient", "must lie in"},
        BadTableCase{"resistance_alone", "thermal_capacitance = 4000.0\n", "", "thermal.thermal_resistance",
                "needs thermal_capacitance", "thermal_resistance = 0.25"},
        BadTableCase{"two_thermal_models", "thermal_capacitance = 4000.0",
                "thermal_capacitance = 4000.0\ntime_constant = 1800.0\nrated_temperature_rise = 80.0",
                "thermal.time_constant", "not both", "time_constant = 1800.0"},
        // saturation
        BadTableCase{"flux_not_increasing", "flux = [0.28, 0.55, 0.78, 0.95]", "flux = [0.28, 0.55, 0.50, 0.95]",
                "saturation.flux", "increase strictly"},
        BadTableCase{"current_not_increasing", "current = [1.0, 2.0, 3.0, 4.0]", "current = [1.0, 3.0, 2.0, 4.0]",
                "saturation.current", "increasing order"},
        BadTableCase{"lengths_differ", "flux = [0.28, 0.55, 0.78, 0.95]", "flux = [0.28, 0.55, 0.78]",
                "saturation.flux", "3 points"},
        BadTableCase{"negative_flux", "flux = [0.28, 0.55, 0.78, 0.95]", "flux = [0.28, -0.55, 0.78, 0.95]",
                "saturation.flux", "point 2: must be positive"},
        BadTableCase{"origin_with_flux", "current = [1.0, 2.0, 3.0, 4.0]", "current = [0.0, 2.0, 3.0, 4.0]",
                "saturation.flux", "origin", "flux = [0.28"},
        BadTableCase{"three_arrays", "flux = [0.28, 0.55, 0.78, 0.95]", "flux = [0.28, 0.55, 0.78, 0.95]\nlm = [0.3]",
                "saturation", "exactly two", "[saturation]"},
        BadTableCase{"single_point", "current = [1.0, 2.0, 3.0, 4.0]\nflux = [0.28, 0.55, 0.78, 0.95]",
                "current = [1.0]\nflux = [0.28]", "saturation.current", "at least two"},
        BadTableCase{"kind_unknown", "kind = \"table\"", "kind = \"spline\"", "saturation.kind", "must be \"table\""},
        BadTableCase{"lm_giving_falling_flux", "flux = [0.28, 0.55, 0.78, 0.95]", "lm = [0.28, 0.27, 0.17, 0.12]",
                "saturation.lm", "increase strictly"},
        BadTableCase{"beta_negative", "kind = \"table\"\ncurrent = [1.0, 2.0, 3.0, 4.0]\nflux = [0.28, 0.55, 0.78, 0.95]",
                "kind = \"inverse_power\"\nlm_unsaturated = 0.3\nbeta = -0.9\nexponent = 6.0", "saturation.beta",
                "positive", "beta = -0.9"},
        BadTableCase{"no_load_below_stator_drop",
                "kind = \"table\"\ncurrent = [1.0, 2.0, 3.0, 4.0]\nflux = [0.28, 0.55, 0.78, 0.95]",
                "kind = \"no_load\"\nvoltage_phase_rms = [5.0, 200.0]\ncurrent_rms = [2.0, 2.5]",
                "saturation.voltage_phase_rms", "point 1", "voltage_phase_rms"},
        BadTableCase{"no_load_two_voltages",
                "kind = \"table\"\ncurrent = [1.0, 2.0, 3.0, 4.0]\nflux = [0.28, 0.55, 0.78, 0.95]",
                "kind = \"no_load\"\nvoltage_phase_rms = [100.0, 200.0]\nvoltage_ll_rms = [173.0, 346.0]\n"
                "current_rms = [1.0, 2.5]",
                "saturation.voltage_phase_rms", "not both", "voltage_phase_rms"}),
    [](const testing::TestParamInfo<BadTableCase>& p) { return std::string(p.param.name); });

TEST(MotorTables, RatedTemperatureRiseNeedsTheEfficiency) {
  std::string text = replace(kFull, "thermal_resistance = 0.25\nthermal_capacitance = 4000.0",
                             "time_constant = 1800.0\nrated_temperature_rise = 80.0");
  text = replace(text, "efficiency = 0.85\n", "");
  afo::test::expect_rejected("bad_rise_without_efficiency.toml", text, "thermal.rated_temperature_rise",
                             line_of(text, "rated_temperature_rise = 80.0"), "efficiency");
}
