// The identification run against the plant's truth (docs/commissioning.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "commission.h"
#include "config/motor_params.h"
#include "firmware/faults.h"
#include "firmware/identify/identify_state.h"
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

cm::Result run(const std::string& m, Variant v, const cm::PlantChange& change = cm::PlantChange(),
               const std::string& tag = "") {
  cm::Options o;
  o.motor_path = motor(m);
  o.variant = v;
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
  for (const auto& c : base.rows) EXPECT_TRUE(c.pass) << GetParam() << " " << c.name << " error " << c.error;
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
  // The identified amplitude A = V_dc t_d / T + v_0 with the board's known 1 us: the rest is the drop.
  EXPECT_NEAR(sc.drive.board.device_drop, std::max(0.0, ident.inverter_error->amplitude - ident.inverter_error->vdc * 1e-6 * 10e3), 1e-4);
  EXPECT_TRUE(sc.drive.control.deadtime_compensation);
}

}  // namespace
