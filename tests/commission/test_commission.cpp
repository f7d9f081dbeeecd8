// The identification run against the plant's truth (docs/commissioning.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "commission.h"
#include "config/motor_params.h"
#include "firmware/faults.h"
#include "firmware/identify/identify_state.h"
#include "firmware/identify/magnetising_fit.h"
#include "hal_host/scenario.h"

namespace {

namespace cm = afo::commission;
namespace id = afo::fw::identify;
using afo::zoo::Variant;

std::string motor(const std::string& name) { return std::string(AFO_SOURCE_DIR) + "/motors/" + name + ".toml"; }

std::string out_dir(const std::string& name) {
  const std::string d = (std::filesystem::temp_directory_path() / ("afo_commission_" + name)).string();
  std::filesystem::create_directories(d);
  return d;
}

// The standstill steps' tests run without rotation (the no-load test has its own below).
cm::Result run(const std::string& m, Variant v, const cm::PlantChange& change = cm::PlantChange(),
               const std::string& tag = "", bool rotate = false) {
  cm::Options o;
  o.motor_path = motor(m);
  o.variant = v;
  o.no_rotation = !rotate;
  o.out_dir = out_dir(m + (v == Variant::ideal ? "_ideal" : "_realistic") + tag);
  o.plant = change;
  return cm::run(o);
}

const cm::Compared& row(const cm::Result& r, const std::string& name) {
  for (const auto& c : r.rows)
    if (c.name == name) return c;
  throw std::runtime_error("no row " + name);
}

// The zoo motors on which the realistic run and its +10 % teeth meet the limits. Not here, with
// why (docs/commissioning.md): generic_2p2kw (with its Rs x 1.1 the identified Rs is 2.2 % high),
// motulator_2p2kw (dead time x 1.1 moves the amplitude by 12.5 %), the 7.5, 18.5 and 75 kW
// motors (levels that do not settle within 36 windows; long runs).
const char* const kMotors[] = {"paper_250w", "krause_2p2kw"};

class CommissionMotor : public ::testing::TestWithParam<const char*> {};

// Realistic variant: Rs within 2 %, the inverter error within 10 % or 0.2 V at every level, the
// run valid, standstill under 15 s; and with teeth: the plant's Rs and dead time moved by +10 %
// move the identified Rs and error amplitude by 10 % (+-1.5 points).
TEST_P(CommissionMotor, RealisticWithinAccuracyAndFollowsThePlant) {
  const cm::Result base = run(GetParam(), Variant::realistic);
  ASSERT_EQ(base.fault, 0);
  ASSERT_EQ(base.status, id::kStatusValid);
  for (const auto& c : base.rows) EXPECT_TRUE(c.pass || c.informative) << GetParam() << " " << c.name << " error " << c.error;
  EXPECT_TRUE(base.pass);
  EXPECT_LT(base.standstill_duration, 15.0);
  EXPECT_GT(base.duration, 0.5);

  cm::PlantChange rs_up;
  rs_up.rs_factor = 1.1;
  const cm::Result r1 = run(GetParam(), Variant::realistic, rs_up, "_rs");
  EXPECT_NEAR(row(r1, "Rs").identified / row(base, "Rs").identified, 1.1, 0.015) << GetParam();
  EXPECT_TRUE(row(r1, "Rs").pass);

  cm::PlantChange td_up;
  td_up.dead_time_factor = 1.1;
  const cm::Result r2 = run(GetParam(), Variant::realistic, td_up, "_td");
  EXPECT_NEAR(row(r2, "inverter error A").identified / row(base, "inverter error A").identified, 1.1, 0.015) << GetParam();
  EXPECT_NEAR(row(r2, "Rs").identified / row(base, "Rs").identified, 1.0, 0.01) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Zoo, CommissionMotor, ::testing::ValuesIn(kMotors));

// The AC test (docs/equations.md 13.2) on the zoo motors where it meets the limits with teeth.
const char* const kAcMotors[] = {"paper_250w", "krause_2p2kw", "generic_2p2kw"};

class CommissionAc : public ::testing::TestWithParam<const char*> {};

double ratio(const cm::Result& a, const cm::Result& b, const std::string& name, bool truth = false) {
  return truth ? row(a, name).truth / row(b, name).truth : row(a, name).identified / row(b, name).identified;
}

// Realistic variant: L_sigma, the referred R_R and the T circuit's Rr within 5 %; with teeth:
// both plant leakages x 1.1 move the identified L_sigma as they move the true one (+-1.5
// points), Rr x 1.1 moves the identified R_R and Rr by 10 % (+-1.5 points) and L_sigma by less
// than 1 %.
TEST_P(CommissionAc, TransientInductanceAndRotorResistanceFollowThePlant) {
  const cm::Result base = run(GetParam(), Variant::realistic, cm::PlantChange(), "_ac");
  ASSERT_EQ(base.fault, 0);
  ASSERT_EQ(base.status, id::kStatusValid);
  for (const char* name : {"L_sigma", "R_R (referred)", "Rr"})
    EXPECT_TRUE(row(base, name).pass) << GetParam() << " " << name << " error " << row(base, name).error;
  EXPECT_LT(base.standstill_duration, 15.0);

  cm::PlantChange leak_up;
  leak_up.leakage_factor = 1.1;
  const cm::Result r1 = run(GetParam(), Variant::realistic, leak_up, "_leak");
  EXPECT_NEAR(ratio(r1, base, "L_sigma", true), 1.1, 0.01) << GetParam();  // the truth moves ~ by 10 %
  EXPECT_NEAR(ratio(r1, base, "L_sigma"), ratio(r1, base, "L_sigma", true), 0.015) << GetParam();
  EXPECT_TRUE(row(r1, "L_sigma").pass) << GetParam();

  cm::PlantChange rr_up;
  rr_up.rr_factor = 1.1;
  const cm::Result r2 = run(GetParam(), Variant::realistic, rr_up, "_rr");
  EXPECT_NEAR(ratio(r2, base, "R_R (referred)"), 1.1, 0.015) << GetParam() << ": Rs moved x " << ratio(r2, base, "Rs");
  EXPECT_NEAR(ratio(r2, base, "Rr"), 1.1, 0.015) << GetParam();
  EXPECT_NEAR(ratio(r2, base, "L_sigma"), 1.0, 0.01) << GetParam();
  EXPECT_TRUE(row(r2, "Rr").pass) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Zoo, CommissionAc, ::testing::ValuesIn(kAcMotors));

// An open phase during the DC test trips with its code, PWM off, no result.
TEST(Commission, OpenPhaseDuringIdentificationTrips) {
  cm::PlantChange open;
  open.open_phase_time = 1.0;
  open.open_phase_channel = 1;
  const cm::Result r = run("generic_2p2kw", Variant::realistic, open, "_open");
  EXPECT_EQ(r.fault, afo::fw::kFaultOpenPhase);
  EXPECT_GT(r.fault_time, 1.0);
  EXPECT_LT(r.fault_time, 1.05);
  EXPECT_NE(r.status, id::kStatusValid);
  EXPECT_FALSE(r.pass);
}

// A nameplate current wrong by a factor of 2 either way (the levels, the AC test's bias, the
// no-load test's current limit and the current loop's design follow it) on the paper motor: twice
// the current leaves every identified value within its limit, the no-load test's Lm and curve
// included; half the current (below the rated magnetising current) leaves the standstill values
// within their limits and stops the no-load test with kStatusFluxNotReached (the rated flux
// needs more than the believed rated current), with no Lm and no identified file.
TEST(Commission, NameplateCurrentWrongByTwoStaysWithinAccuracy) {
  for (const double factor : {2.0, 0.5}) {
    cm::PlantChange wrong;
    wrong.nameplate_current_factor = factor;
    const cm::Result r = run("paper_250w", Variant::realistic, wrong, factor > 1.0 ? "_i2" : "_i05", true);
    EXPECT_EQ(r.fault, 0) << factor;
    for (const auto& c : r.rows) EXPECT_TRUE(c.pass || c.informative) << factor << " " << c.name << " error " << c.error;
    if (factor > 1.0) {
      EXPECT_EQ(r.status, id::kStatusValid) << factor;
      EXPECT_EQ(r.curve.size(), static_cast<size_t>(id::kNoLoadLevels));
      EXPECT_TRUE(row(r, "Lm (rated flux)").pass);
    } else {
      EXPECT_EQ(r.status, id::kStatusFluxNotReached);
      EXPECT_GE(r.curve.size(), 2u);
      EXPECT_LT(r.curve_top, id::kNoLoadRatedReach);
      for (const auto& c : r.rows) EXPECT_NE(c.name, "Lm (rated flux)");
      EXPECT_TRUE(r.identified_file.empty());
      EXPECT_TRUE(row(r, "Rs").pass);
    }
  }
}

// The identified file is a motor file the other tools read, and a scenario's firmware_motor makes
// it the firmware's belief (Rs and the inverter characteristic) while the plant keeps the truth.
TEST(Commission, IdentifiedFileIsTheFirmwaresBelief) {
  const cm::Result r = run("generic_2p2kw", Variant::realistic, cm::PlantChange(), "_file");
  ASSERT_FALSE(r.identified_file.empty());
  const afo::cfg::MotorParams ident = afo::cfg::load_motor_file(r.identified_file);
  EXPECT_NEAR(ident.rs, row(r, "Rs").identified, 1e-6 * ident.rs);
  ASSERT_TRUE(ident.inverter_error.has_value());
  EXPECT_NEAR(ident.inverter_error->amplitude, row(r, "inverter error A").identified, 1e-5);

  const std::string dir = std::filesystem::path(r.identified_file).parent_path().string();
  const std::string sc_path = dir + "/firmware_motor.toml";
  std::ofstream(sc_path) << "[scenario]\nname = \"firmware_motor\"\nmotor = \"" << motor("generic_2p2kw")
                         << "\"\nfirmware_motor = \"" << r.identified_file
                         << "\"\nduration = 0.1\n[inverter]\nmodel = \"switching\"\ndead_time = 1.0e-6\nvdc = 565.0\n"
                         << "[sensors]\ncurrent_full_scale = 26.0\nvdc_full_scale = 850.0\n";
  const afo::host::Scenario sc = afo::host::load_scenario(sc_path);
  EXPECT_NEAR(sc.plant.motor.rs, 2.9, 1e-9);  // the plant keeps the truth
  EXPECT_NEAR(sc.drive.motor.rs, ident.rs, 1e-6 * ident.rs);
  // The identified rotor resistance and the leakage of the T circuit with the file's Lm.
  EXPECT_NEAR(ident.rr, row(r, "Rr").identified, 1e-6 * ident.rr);
  EXPECT_NEAR(ident.ls - ident.lm * ident.lm / ident.lr, row(r, "L_sigma").identified, 0.005 * row(r, "L_sigma").identified);
  EXPECT_NEAR(sc.drive.motor.rr, ident.rr, 1e-6 * ident.rr);
  // The identified amplitude A = V_dc t_d / T + v_0 with the board's known 1 us: the rest is the drop.
  EXPECT_NEAR(sc.drive.board.device_drop, std::max(0.0, ident.inverter_error->amplitude - ident.inverter_error->vdc * 1e-6 * 10e3), 1e-4);
  EXPECT_TRUE(sc.drive.control.deadtime_compensation);
}

// The no-load test (docs/equations.md 13.3) on three motors without saturation: Lm at the rated
// flux within 5 % and every point of the curve within 5 % (50-120 % of the rated flux); with
// teeth: the plant's Lm x 1.1 (leakages kept) moves the identified Lm by 10 % (+-1.5 points).
const char* const kNoLoadMotors[] = {"paper_250w", "krause_2p2kw", "generic_2p2kw"};

class CommissionNoLoad : public ::testing::TestWithParam<const char*> {};

void expect_curve_within(const cm::Result& r, const std::string& what) {
  int in_band = 0;
  for (const auto& c : r.rows) {
    if (c.name.rfind("psi_m(", 0) != 0 || c.informative) continue;
    ++in_band;
    EXPECT_TRUE(c.pass) << what << " " << c.name << " error " << c.error;
  }
  EXPECT_GE(in_band, 3) << what;  // the band holds at least three points
  EXPECT_TRUE(row(r, "Lm (rated flux)").pass) << what << " Lm error " << row(r, "Lm (rated flux)").error;
}

TEST_P(CommissionNoLoad, MagnetisingInductanceFollowsThePlant) {
  const cm::Result base = run(GetParam(), Variant::realistic, cm::PlantChange(), "_nl", true);
  ASSERT_EQ(base.fault, 0);
  ASSERT_EQ(base.status, id::kStatusValid);
  ASSERT_EQ(base.curve.size(), static_cast<size_t>(id::kNoLoadLevels));
  expect_curve_within(base, GetParam());
  EXPECT_LT(base.duration, 60.0);
  EXPECT_GT(base.curve_top, 1.2);

  cm::PlantChange lm_up;
  lm_up.lm_factor = 1.1;
  const cm::Result r1 = run(GetParam(), Variant::realistic, lm_up, "_lm", true);
  ASSERT_EQ(r1.status, id::kStatusValid);
  EXPECT_NEAR(ratio(r1, base, "Lm (rated flux)", true), 1.1, 1e-6) << GetParam();  // a linear plant
  EXPECT_NEAR(ratio(r1, base, "Lm (rated flux)"), 1.1, 0.015) << GetParam();
  expect_curve_within(r1, GetParam());
}

// The inertia from the no-load test's ramps (docs/equations.md 13.4) on the same motors: within
// 5 % of the plant's, and the plant's inertia x 1.1 moves it by 10 % (+-1.5 points).
TEST_P(CommissionNoLoad, InertiaFollowsThePlant) {
  const cm::Result base = run(GetParam(), Variant::realistic, cm::PlantChange(), "_nl", true);
  ASSERT_EQ(base.status, id::kStatusValid);
  EXPECT_TRUE(row(base, "J (ramps)").pass) << GetParam() << " J error " << row(base, "J (ramps)").error;
  cm::PlantChange j_up;
  j_up.inertia_factor = 1.1;
  const cm::Result r1 = run(GetParam(), Variant::realistic, j_up, "_j", true);
  ASSERT_EQ(r1.status, id::kStatusValid);
  EXPECT_NEAR(ratio(r1, base, "J (ramps)"), 1.1, 0.015) << GetParam();
  EXPECT_TRUE(row(r1, "J (ramps)").pass) << GetParam() << " J error " << row(r1, "J (ramps)").error;
}

INSTANTIATE_TEST_SUITE_P(Zoo, CommissionNoLoad, ::testing::ValuesIn(kNoLoadMotors));

// The saturated 2.2 kW motor (motors/motulator_2p2kw.toml, a measured curve): every identified
// point within 5 % of the plant's curve, Lm at the rated flux within 5 %; with teeth: the curve's
// flux x 1.1 moves the identified Lm as it moves the plant's at the identified rated flux (+-1.5
// points). The identified file carries the curve in place of the input file's table.
TEST(Commission, SaturationCurveOfTheSaturatedMotor) {
  const cm::Result base = run("motulator_2p2kw", Variant::realistic, cm::PlantChange(), "_nl", true);
  ASSERT_EQ(base.fault, 0);
  ASSERT_EQ(base.status, id::kStatusValid);
  expect_curve_within(base, "motulator_2p2kw");
  // The curve is not a line: the static Lm falls by more than 10 % from the lowest point to the highest.
  ASSERT_GE(base.curve.size(), 4u);
  const auto& lo = base.curve.front();
  const auto& hi = base.curve.back();
  EXPECT_LT((hi.flux / hi.current) / (lo.flux / lo.current), 0.9);

  cm::PlantChange lm_up;
  lm_up.lm_factor = 1.1;
  const cm::Result r1 = run("motulator_2p2kw", Variant::realistic, lm_up, "_lm", true);
  ASSERT_EQ(r1.status, id::kStatusValid);
  EXPECT_GT(ratio(r1, base, "Lm (rated flux)", true), 1.05);
  EXPECT_NEAR(ratio(r1, base, "Lm (rated flux)"), ratio(r1, base, "Lm (rated flux)", true), 0.015);
  expect_curve_within(r1, "motulator_2p2kw x 1.1");

  ASSERT_FALSE(base.identified_file.empty());
  const afo::cfg::MotorParams ident = afo::cfg::load_motor_file(base.identified_file);
  EXPECT_NEAR(ident.lm, row(base, "Lm (rated flux)").identified, 1e-6 * ident.lm);
  ASSERT_TRUE(ident.saturation.has_value());
  for (const auto& c : base.curve) EXPECT_NEAR(ident.psi_m(c.current), c.flux, 1e-6 * c.flux);
}

// With the no-load test the identified file carries Lm and the inertia, and as a scenario's
// firmware_motor they become the firmware's belief while the plant keeps the truth.
TEST(Commission, IdentifiedLmAndInertiaAreTheFirmwaresBelief) {
  const cm::Result r = run("paper_250w", Variant::realistic, cm::PlantChange(), "_rotfile", true);
  ASSERT_EQ(r.status, id::kStatusValid);
  ASSERT_FALSE(r.identified_file.empty());
  const afo::cfg::MotorParams ident = afo::cfg::load_motor_file(r.identified_file);
  EXPECT_NEAR(ident.lm, row(r, "Lm (rated flux)").identified, 1e-6 * ident.lm);
  EXPECT_NEAR(ident.inertia, row(r, "J (ramps)").identified, 1e-6 * ident.inertia);
  // The run's own plant scenario with the identified file as the firmware's motor.
  const std::string dir = std::filesystem::path(r.identified_file).parent_path().string();
  std::ifstream in(dir + "/paper_250w_commission.toml");
  std::ostringstream text;
  std::string line;
  while (std::getline(in, line)) {
    text << line << "\n";
    if (line == "[scenario]") text << "firmware_motor = \"" << r.identified_file << "\"\n";
  }
  const std::string sc_path = dir + "/firmware_motor_rotating.toml";
  std::ofstream(sc_path) << text.str();
  const afo::host::Scenario sc = afo::host::load_scenario(sc_path);
  const afo::cfg::MotorParams truth = afo::cfg::load_motor_file(motor("paper_250w"));
  EXPECT_NEAR(sc.plant.motor.inertia, truth.inertia, 1e-12);
  EXPECT_NEAR(sc.drive.motor.lm, ident.lm, 1e-6 * ident.lm);
  EXPECT_NEAR(sc.drive.motor.inertia, ident.inertia, 1e-6 * ident.inertia);
  EXPECT_GT(std::fabs(ident.inertia / truth.inertia - 1.0), 1e-4);  // the belief is the identified value, not the truth
}

// Without rotation the no-load test is skipped: no curve, the identified file's lm is the
// nameplate rule's estimate and it has no [saturation] table.
TEST(Commission, NoRotationSkipsTheNoLoadTest) {
  const cm::Result r = run("motulator_2p2kw", Variant::realistic, cm::PlantChange(), "_norot", false);
  ASSERT_EQ(r.fault, 0);
  EXPECT_TRUE(r.curve.empty());
  EXPECT_NEAR(r.duration, r.standstill_duration, 1e-6);
  for (const auto& c : r.rows) EXPECT_NE(c.name, "Lm (rated flux)");
  ASSERT_FALSE(r.identified_file.empty());
  const afo::cfg::MotorParams ident = afo::cfg::load_motor_file(r.identified_file);
  EXPECT_FALSE(ident.saturation.has_value());
  const afo::cfg::MotorParams input = afo::cfg::load_motor_file(motor("motulator_2p2kw"));
  EXPECT_GT(std::fabs(ident.lm / input.lm - 1.0), 0.02);  // not the input file's value
}

}  // namespace
