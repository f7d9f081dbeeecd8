// The exact method on the machine's saturated and iron-loss forms (plant_sim/src/
// linearised_step.cpp) against a tight CVODE reference (rtol 1e-9), on the zoo's motors with
// those forms: chapman_75kw and modelica_18p5kw (iron loss), motulator_2p2kw (saturation). Each
// runs closed loop (the zoo's scenario file of the motor, tools/zoo) through magnetising, a
// speed reversal at half rated load and a load step to full rated load, with the averaged
// inverter and with the switching inverter with 1 us dead time; the recording is replayed by the
// plant alone with both integrators (exact_replay.h). Limits: 1e-4 A, 1e-3 rad/s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>

#include "../common/scratch_dir.h"
#include "../common/source_path.h"
#include "exact_replay.h"
#include "hal_host/scenario.h"
#include "zoo.h"

namespace {

using afo::plant::Integrator;
using afo::plant::LoadTerm;

struct FormCase {
  const char* motor;
  afo::zoo::Variant variant;
};
void PrintTo(const FormCase& c, std::ostream* os) { *os << c.motor << ", " << afo::zoo::variant_name(c.variant); }

// The zoo's Fig. 12 case of the motor (its drive design, sensors and inverter), with a shorter
// magnetising and a compact profile: +10 % rated speed, reversal to -10 %, and a load step from
// 50 % to 100 % rated torque while turning.
afo::host::Scenario form_scenario(const FormCase& fc) {
  const std::string dir = afo::test::scratch_dir("afo_exact_forms_") + "/" + fc.motor;
  const afo::zoo::MotorRatings m =
      afo::zoo::motor_ratings(afo::test::source_path(std::string("motors/") + fc.motor + ".toml"));
  const afo::zoo::Case c = afo::zoo::make_case(m, afo::zoo::Kind::fig12_reversal, fc.variant, 11, dir, 0.0);
  afo::host::Scenario s = afo::host::load_scenario(c.scenario_path);
  s.drive.control.magnetise_time = std::min(s.drive.control.magnetise_time, 0.25f);
  const double t0 = 256.0 / s.plant.inverter.pwm_frequency + s.drive.control.magnetise_time + 0.02;
  const double w = 0.1 * m.speed, ramp = w / (0.5 * m.torque / m.motor.inertia);
  s.plant.mechanics.brake_release = t0;
  s.rs_adaptation_start = t0;
  s.speed_reference.interpolation = afo::host::Profile::Interpolation::linear;
  s.speed_reference.points = {{0.0, 0.0}, {t0, 0.0}, {t0 + ramp, w}, {t0 + ramp + 0.05, w},
                              {t0 + 3.0 * ramp + 0.05, -w}};
  const double t_step = t0 + 3.0 * ramp + 0.1;
  s.plant.mechanics.load.clear();
  LoadTerm base;
  base.kind = LoadTerm::Kind::constant;
  base.torque = 0.5 * m.torque;
  LoadTerm step;
  step.kind = LoadTerm::Kind::step;
  step.torque = 0.5 * m.torque;
  step.t_start = t_step;
  s.plant.mechanics.load = {base, step};
  s.duration = t_step + 0.05;
  return s;
}

class ExactForms : public ::testing::TestWithParam<FormCase> {};

TEST_P(ExactForms, WithinLimitsOfTightCvode) {
  const afo::host::Scenario s = form_scenario(GetParam());
  ASSERT_EQ(s.plant.integrator.method, Integrator::exact);
  ASSERT_FALSE(s.plant.integrator.energy_ledger);
  const afo::plant::test::Recording r = afo::plant::test::record(s);
  const afo::plant::test::Deviation d = afo::plant::test::replay(s.plant, r);
  std::printf("%s, %s, %.3f s: exact vs CVODE rtol 1e-9: max |di| %.2e A (peak %.2f A), max |domega| %.2e rad/s "
              "(peak %.1f rad/s); %.4f CVODE segments per period\n",
              GetParam().motor, GetParam().variant == afo::zoo::Variant::ideal ? "averaged" : "switching 1 us dead time",
              s.duration, d.current, d.peak_current, d.speed, d.peak_speed, d.cvode_segments_per_period);
  RecordProperty("max_current_deviation", std::to_string(d.current));
  RecordProperty("max_speed_deviation", std::to_string(d.speed));
  EXPECT_GT(d.peak_speed, 0.05 * 0.1 * 100.0);  // the rotor turned: the comparison covers the reversal
  EXPECT_LT(d.current, 1e-4);
  EXPECT_LT(d.speed, 1e-3);
  // The fast path carried the run: CVODE only where the circuit is not linear (gates off before
  // the start, a current that may cross zero in a dead band).
  EXPECT_LT(d.cvode_segments_per_period, 0.1);
}

std::string case_name(const ::testing::TestParamInfo<FormCase>& info) {
  return std::string(info.param.motor) + (info.param.variant == afo::zoo::Variant::ideal ? "_averaged" : "_switching");
}

INSTANTIATE_TEST_SUITE_P(ZooMotors, ExactForms,
                         ::testing::Values(FormCase{"chapman_75kw", afo::zoo::Variant::ideal},
                                           FormCase{"chapman_75kw", afo::zoo::Variant::realistic},
                                           FormCase{"modelica_18p5kw", afo::zoo::Variant::ideal},
                                           FormCase{"modelica_18p5kw", afo::zoo::Variant::realistic},
                                           FormCase{"motulator_2p2kw", afo::zoo::Variant::ideal},
                                           FormCase{"motulator_2p2kw", afo::zoo::Variant::realistic}),
                         case_name);

}  // namespace
