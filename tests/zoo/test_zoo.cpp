// The zoo's standard scenarios (tools/zoo/zoo.h) on three motors (CTest runs two of them:
// tests/zoo/CMakeLists.txt), ideal and realistic: no trip,
// and the limits of docs/results.md ("Motor zoo") for the scenarios the present estimator meets
// on every motor. The rated-load reversal's zero crossing and the field weakening of some
// motors miss their limits (docs/results.md gives the figures); those rows are run and printed,
// and must not trip.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "../common/scratch_dir.h"
#include "../common/source_path.h"
#include "hal_host/scenario.h"
#include "zoo.h"

namespace {

using afo::zoo::Kind;
using afo::zoo::Variant;

// Limits met on every zoo motor (afodrive-zoo over motors/, docs/results.md).
bool limits_expected(Kind k) { return k != Kind::rated_reversal && k != Kind::field_weakening; }

class Zoo : public testing::TestWithParam<const char*> {};

TEST_P(Zoo, StandardSetMeetsTheLimitsWithoutATrip) {
  const std::string dir = afo::test::scratch_dir("afo_zoo_") + "/" + GetParam();
  const afo::zoo::MotorRatings m = afo::zoo::motor_ratings(afo::test::source_path(std::string("motors/") + GetParam() + ".toml"));
  const afo::zoo::Case probe = afo::zoo::make_case(m, Kind::fig14_load_step, Variant::ideal, 11, dir, 0.0);
  const double t_mag = afo::host::load_scenario(probe.scenario_path).drive.control.magnetise_time;
  for (Kind k : afo::zoo::all_kinds())
    for (Variant v : {Variant::ideal, Variant::realistic}) {
      const afo::zoo::Case c = afo::zoo::make_case(m, k, v, 11, dir, t_mag);
      const afo::zoo::Row r = afo::zoo::run_case(c, false);
      std::printf("%s\n", afo::zoo::markdown_row(r).c_str());
      EXPECT_EQ(r.fault, 0) << c.name << ": " << r.error;
      if (limits_expected(k)) {
        EXPECT_TRUE(r.pass()) << c.name << ": " << r.misses;
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Motors, Zoo, testing::Values("paper_250w", "generic_2p2kw", "chapman_75kw"),
                         [](const testing::TestParamInfo<const char*>& i) { return std::string(i.param); });

// The saturating motor's rated-load reversal (ideal): the observer's linear model is 8 % off the
// plant's flux at rated speed, which the Rs law once read as an Rs error and ran Rs_hat into its
// clamp, a false "Rs at clamp" trip (code 16) 1.6 s after reaching rated speed. The Rs
// adaptation's upper stator-frequency gate (docs/equations.md 8.8) keeps it out of that band.
TEST(ZooSaturating, RatedReversalDoesNotTrip) {
  const std::string dir = afo::test::scratch_dir("afo_zoo_") + "/saturating";
  const afo::zoo::MotorRatings m = afo::zoo::motor_ratings(afo::test::source_path("motors/motulator_2p2kw.toml"));
  const afo::zoo::Case probe = afo::zoo::make_case(m, Kind::rated_reversal, Variant::ideal, 11, dir, 0.0);
  const double t_mag = afo::host::load_scenario(probe.scenario_path).drive.control.magnetise_time;
  const afo::zoo::Row r = afo::zoo::run_case(afo::zoo::make_case(m, Kind::rated_reversal, Variant::ideal, 11, dir, t_mag), false);
  std::printf("%s\n", afo::zoo::markdown_row(r).c_str());
  EXPECT_EQ(r.fault, 0) << r.error;
  // The steady parts meet their limits (the zero crossing is the estimator's, docs/results.md).
  EXPECT_LT(r.err_hat, r.limits.steady) << r.misses;
  EXPECT_LT(r.track, r.limits.steady) << r.misses;
}

// The saturating motor with the firmware on its saturation curve (docs/equations.md 8.11): the
// flux reference's d current and the observer's coefficients at the static inductance of the
// present flux. Without them (constant Lm) the Fig. 12 reversal read 4.19 rad/s ideal and the
// Fig. 14 hold 0.40 (docs/results.md, "Saturation"). Field weakening and the zero-speed hold meet
// their limits; the regeneration at 5 % of rated speed meets its realistic limit (the ideal one is
// missed: 0.48 against 0.30 rad/s, the slow mode of docs/equations.md 8.10), printed and without a
// trip.
TEST(ZooSaturating, StandardSetMeetsTheLimitsOnTheCurve) {
  const std::string dir = afo::test::scratch_dir("afo_zoo_") + "/saturating_set";
  const afo::zoo::MotorRatings m = afo::zoo::motor_ratings(afo::test::source_path("motors/motulator_2p2kw.toml"));
  const afo::zoo::Case probe = afo::zoo::make_case(m, Kind::fig14_load_step, Variant::ideal, 11, dir, 0.0);
  const double t_mag = afo::host::load_scenario(probe.scenario_path).drive.control.magnetise_time;
  const struct {
    Kind kind;
    Variant variant;
    bool limits;
  } cases[] = {{Kind::fig12_reversal, Variant::ideal, true},   {Kind::fig14_load_step, Variant::ideal, true},
               {Kind::fig14_load_step, Variant::realistic, true}, {Kind::regen_low_speed, Variant::ideal, false},
               {Kind::regen_low_speed, Variant::realistic, true}, {Kind::field_weakening, Variant::ideal, true},
               {Kind::loaded_start, Variant::ideal, true}};
  for (const auto& k : cases) {
    const afo::zoo::Case c = afo::zoo::make_case(m, k.kind, k.variant, 11, dir, t_mag);
    const afo::zoo::Row r = afo::zoo::run_case(c, false);
    std::printf("%s\n", afo::zoo::markdown_row(r).c_str());
    EXPECT_EQ(r.fault, 0) << c.name << ": " << r.error;
    if (k.limits) {
      EXPECT_TRUE(r.pass()) << c.name << ": " << r.misses;
    }
  }
}

// The statistics see a defect: the same Fig. 14 case with the observer told a rotor resistance
// 40 % high (a motor file known roughly) misses the zero-speed hold.
TEST(ZooStatistics, AWrongMotorFileMissesTheHold) {
  const std::string dir = afo::test::scratch_dir("afo_zoo_") + "/teeth";
  const afo::zoo::MotorRatings m = afo::zoo::motor_ratings(afo::test::source_path("motors/generic_2p2kw.toml"));
  const afo::zoo::Case probe = afo::zoo::make_case(m, Kind::fig14_load_step, Variant::ideal, 11, dir, 0.0);
  const double t_mag = afo::host::load_scenario(probe.scenario_path).drive.control.magnetise_time;
  const afo::zoo::Row good = afo::zoo::run_case(afo::zoo::make_case(m, Kind::fig14_load_step, Variant::ideal, 11, dir, t_mag), false);
  EXPECT_TRUE(good.pass()) << good.misses;
  const afo::zoo::Case bad =
      afo::zoo::make_case(m, Kind::fig14_load_step, Variant::ideal, 11, dir + "/bad", t_mag, {"mismatch.rr=1.4"});
  const afo::zoo::Row r = afo::zoo::run_case(bad, false);
  std::printf("%s\n%s\n", afo::zoo::markdown_row(good).c_str(), afo::zoo::markdown_row(r).c_str());
  EXPECT_FALSE(r.pass());
}

}  // namespace
