// Main-flux saturation in the firmware (docs/equations.md 8.11): the motor file's curve as the
// firmware's table (hal/host saturation_table), the d current for a flux from it
// (ctl::magnetising_current), the coefficients at the static inductance of the present flux
// (firmware/saturation_schedule.h) against the estimator's model built at that inductance, and the
// plant reaching the flux the drive commands. A linear motor keeps its constant coefficients.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "config/motor_params.h"
#include "firmware/drive.h"
#include "hal_host/drive_config_io.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

namespace {

const std::string kSaturating = std::string(AFO_SOURCE_DIR) + "/motors/motulator_2p2kw.toml";
// The zoo's power stage for that motor (tools/zoo: 565.7 V DC link, 21.2 A current ADCs).
const std::string kSaturatingStage =
    "[inverter]\nmodel = \"averaged\"\npwm_frequency = 10000\nvdc = 565.685425\n\n"
    "[sensors]\nideal = true\nadc_bits = 12\ncurrent_full_scale = 21.2\nvdc_full_scale = 850\n\n";

// Writes a scenario file into the test's temporary folder.
std::string write_scenario(const std::string& name, const std::string& text) {
  const std::string file = ::testing::TempDir() + "/" + name + ".toml";
  std::FILE* f = std::fopen(file.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return file;
}

afo::fw::DriveConfig config_of(const std::string& motor_file) {
  afo::plant::PlantConfig plant;
  return afo::host::product_drive_config(afo::cfg::load_motor_file(motor_file), plant);
}

// The table reproduces the curve: i_m(lam) within 0.5 % from 0.2 x rated flux to rated (where the
// drive works: field weakening and the zero-frequency guard only lower the flux), 2.5 % up to 1.2 x.
TEST(SaturationTable, MagnetisingCurrentFollowsTheMotorFilesCurve) {
  const afo::cfg::MotorParams motor = afo::cfg::load_motor_file(kSaturating);
  ASSERT_TRUE(motor.saturation.has_value());
  const afo::fw::DriveConfig c = config_of(kSaturating);
  ASSERT_EQ(c.motor.saturation_points, afo::ctl::kMagnetisingCurvePoints);
  const auto p = afo::fw::make_drive_params<float>(c);
  ASSERT_EQ(p.magnetising.points, afo::ctl::kMagnetisingCurvePoints);
  for (double rel = 0.2; rel <= 1.2001; rel += 0.01) {
    const double lam = rel * motor.rated_flux;  // [Wb]
    const float lam_pu = static_cast<float>(lam / p.base.flux);
    const double i_fw = afo::ctl::magnetising_current(p.magnetising, p.flux_model.lm_pu, lam_pu) * p.base.current;
    const double i_curve = motor.saturation->i_m(lam);
    EXPECT_NEAR(i_fw, i_curve, (rel <= 1.0 ? 5e-3 : 2.5e-2) * i_curve) << "at " << rel << " x rated flux";
  }
  // Far from linear: at rated flux the curve's current is 12 % below rated_flux / lm.
  const double i_rated = motor.saturation->i_m(motor.rated_flux);
  EXPECT_LT(i_rated, 0.9 * motor.rated_flux / motor.lm);
}

// [mismatch] lm scales the table's static inductances with lm.
TEST(SaturationTable, MismatchLmScalesTheTable) {
  const std::string file = write_scenario("sat_mismatch", "[scenario]\nname = \"sat_mismatch\"\nmotor = \"" + kSaturating +
                                                              "\"\nduration = 0.1\n\n" + kSaturatingStage +
                                                              "[mismatch]\nlm = 1.25\n");
  const auto sc = afo::host::load_scenario(file);
  const afo::fw::DriveConfig exact = config_of(kSaturating);
  ASSERT_GT(exact.motor.saturation_points, 0);
  ASSERT_EQ(sc.drive.motor.saturation_points, exact.motor.saturation_points);
  for (int k = 0; k < exact.motor.saturation_points; ++k) {
    EXPECT_EQ(sc.drive.motor.saturation_flux[k], exact.motor.saturation_flux[k]);
    EXPECT_NEAR(sc.drive.motor.saturation_current[k], exact.motor.saturation_current[k] / 1.25f,
                1e-6f * exact.motor.saturation_current[k]);
  }
}

// An identified motor file ([scenario] firmware_motor, what afodrive-commission writes) reaches
// the firmware through the same table: its [saturation] curve is the firmware's.
TEST(SaturationTable, FirmwareMotorFileCarriesItsCurve) {
  const std::string text = "[scenario]\nname = \"sat_firmware_motor\"\nmotor = \"" + kSaturating +
                           "\"\nfirmware_motor = \"" + kSaturating + "\"\nduration = 0.1\n\n" + kSaturatingStage;
  const std::string file = write_scenario("sat_firmware_motor", text);
  const auto sc = afo::host::load_scenario(file);
  const afo::fw::DriveConfig exact = config_of(kSaturating);
  ASSERT_GT(exact.motor.saturation_points, 0);
  ASSERT_EQ(sc.drive.motor.saturation_points, exact.motor.saturation_points);
  for (int k = 0; k < exact.motor.saturation_points; ++k) {
    EXPECT_EQ(sc.drive.motor.saturation_flux[k], exact.motor.saturation_flux[k]);
    EXPECT_EQ(sc.drive.motor.saturation_current[k], exact.motor.saturation_current[k]);
  }
}

// A motor without [saturation]: no table, and the d current is lam / Lm exactly.
TEST(SaturationTable, LinearMotorHasNoTable) {
  const afo::fw::DriveConfig c = config_of(std::string(AFO_SOURCE_DIR) + "/motors/paper_250w.toml");
  EXPECT_EQ(c.motor.saturation_points, 0);
  const auto p = afo::fw::make_drive_params<float>(c);
  EXPECT_EQ(p.magnetising.points, 0);
  for (float lam : {0.1f, 0.37f, 0.58f, 1.0f})
    EXPECT_EQ(afo::ctl::magnetising_current(p.magnetising, p.flux_model.lm_pu, lam), lam / p.flux_model.lm_pu);
}

// The schedule at a flux gives the flux model the curve's static inductance, and the observer
// the model that make_observer_model builds at that inductance (interpolated between knots: within
// 1 % of each coefficient up to rated flux, 2 % above).
TEST(SaturationSchedule, CoefficientsAreTheModelAtTheStaticInductance) {
  const afo::cfg::MotorParams motor = afo::cfg::load_motor_file(kSaturating);
  const afo::fw::DriveConfig c = config_of(kSaturating);
  const auto p = afo::fw::make_drive_params<float>(c);
  afo::fw::SaturationState<float> s;
  afo::fw::saturation_reset(p, s);
  const float h = 1.0f / c.board.pwm_frequency;
  for (double rel : {0.3, 0.55, 0.7, 0.8, 0.9, 0.97, 1.0, 1.1}) {
    const double lam = rel * motor.rated_flux;
    afo::fw::saturation_update(p, s, static_cast<float>(lam / p.base.flux));
    const double lm_s = motor.saturation->psi_m(motor.saturation->i_m(lam)) / motor.saturation->i_m(lam);
    EXPECT_NEAR(s.flux_model.lm_pu * p.base.flux / p.base.current, lm_s, (rel <= 1.0 ? 5e-3 : 2e-2) * lm_s) << rel;
    const auto want = afo::fw::observer_model_of(c.motor, p.base, h, static_cast<float>(lm_s),
                                                 static_cast<float>(lm_s + (c.motor.ls - c.motor.lm)),
                                                 static_cast<float>(lm_s + (c.motor.lr - c.motor.lm)));
    const auto& got = s.observer.model;
    const float tol = rel <= 1.0 ? 1e-2f : 2e-2f;
    EXPECT_NEAR(got.a4, want.a4, tol * std::fabs(want.a4)) << rel;
    EXPECT_NEAR(got.a5, want.a5, tol * std::fabs(want.a5)) << rel;
    EXPECT_NEAR(got.a2, want.a2, tol * std::fabs(want.a2)) << rel;
    EXPECT_NEAR(got.n, want.n, tol * std::fabs(want.n)) << rel;
    EXPECT_NEAR(got.r_r, want.r_r, tol * std::fabs(want.r_r)) << rel;
    EXPECT_NEAR(got.b, want.b, tol * std::fabs(want.b)) << rel;
    EXPECT_NEAR(got.rs_to_gamma, want.rs_to_gamma, tol * std::fabs(want.rs_to_gamma)) << rel;
    EXPECT_NEAR(got.inv_sigma_tr, want.inv_sigma_tr, tol * std::fabs(want.inv_sigma_tr)) << rel;
    EXPECT_NEAR(got.tr_over_h_128, want.tr_over_h_128, tol * std::fabs(want.tr_over_h_128)) << rel;
  }
  // At the rated-flux knot: the constant model would have Lm 0.234 H, the curve's is 0.265 H.
  afo::fw::saturation_update(p, s, static_cast<float>(motor.rated_flux / p.base.flux));
  EXPECT_GT(s.flux_model.lm_pu * p.base.flux / p.base.current, 1.1 * motor.lm);
}

// Closed loop, magnetised at standstill (ideal sensors): the plant's rotor flux is the rated flux
// the drive commands, where lam* / Lm would put it 4 % above.
TEST(SaturationSchedule, PlantReachesTheCommandedFlux) {
  const std::string text = "[scenario]\nname = \"sat_flux\"\nmotor = \"" + kSaturating +
                           "\"\nduration = 0.8\nmode = \"sensorless\"\n\n" + kSaturatingStage +
                           "[mechanics]\nbrake_release = 10.0\n";
  const std::string file = write_scenario("sat_flux", text);
  const auto sc = afo::host::load_scenario(file);
  afo::host::HilSimulation sim(sc);
  const auto result = sim.run(nullptr);
  ASSERT_EQ(result.fault, 0);
  const auto columns = afo::host::trace_columns();
  const size_t psi = static_cast<size_t>(std::find(columns.begin(), columns.end(), "psi_r_true") - columns.begin());
  ASSERT_LT(psi, columns.size());
  const double lam_true = sim.trace_row()[psi];
  EXPECT_NEAR(lam_true, sc.drive.motor.rated_flux, 0.01 * sc.drive.motor.rated_flux);
}

}  // namespace
