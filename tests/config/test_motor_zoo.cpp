// The motor zoo (motors/*.toml): every file loads, and its equivalent circuit reproduces its own
// nameplate. For each file the test finds the slip at which the circuit (at rated voltage and
// frequency, with the file's core loss, friction and windage) delivers the nameplate torque at
// the shaft, and checks there:
//   - the slip against the nameplate speed: within the IEC 60034-1 tolerance on the slip of an
//     induction motor, +-20 % of the rated slip (+-30 % below 1 kW). The torque at a fixed slip
//     moves about in proportion to the slip, so this is the torque check stated in slip;
//   - the nameplate torque against rated power / rated speed (a rating's definition; 0.5 % for
//     the rounding of the printed figures);
//   - the stator current against the nameplate current: within 10 % (IEC 60034-1 allows a
//     0.85-efficient, 0.8 power-factor motor about 7 % more current through its efficiency and
//     power-factor tolerances; 10 % leaves room for the unmodelled stray-load loss);
//   - the power factor and efficiency where the nameplate gives them, within the IEC 60034-1
//     tolerances: (1 - cos phi) / 6, at least 0.02 and at most 0.07, and 0.15 (1 - eta)
//     (machines up to 150 kW), applied both ways;
//   - with a saturation curve, its static Lm at the rated magnetising current against the
//     file's constant lm (10 %);
//   - that rated flux and current limit are reachable (magnetising current below rated current,
//     current limit above it).
// Where a source lacks the nameplate speed or current the file derives them from its own circuit
// (its comments say so); then those checks confirm the derivation only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "config/motor_params.h"
#include "rated_point.h"

using afo::cfg::MotorParams;

namespace {
const std::string kMotors = std::string(AFO_SOURCE_DIR) + "/motors";

std::vector<std::string> motor_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kMotors))
    if (e.path().extension() == ".toml") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Known, documented departures from the 10 % current bound, with the measured figure the test
// holds them to (to 1 %) so that a change in the file or the conversion still shows.
struct KnownCurrentDeviation {
  double relative;  // (circuit - nameplate) / nameplate
  const char* why;
};
const std::map<std::string, KnownCurrentDeviation> kKnownCurrentDeviation = {
    {"paper_250w.toml",
     {-0.118, "the paper gives no current for its per-unit circuit; the nameplate 0.866 A is the 1.5 A "
              "delta figure over sqrt(3), and the base is a choice (docs/equations.md section 10)"}},
};

class MotorZoo : public testing::TestWithParam<std::string> {};
}  // namespace

TEST_P(MotorZoo, CircuitReproducesItsNameplate) {
  const MotorParams m = afo::cfg::load_motor_file(kMotors + "/" + GetParam());
  const double s_t = afo::test::slip_for_shaft_torque(m, m.rated_torque);
  ASSERT_GT(s_t, 0.0) << "the circuit cannot deliver the nameplate torque";
  const afo::test::OperatingPoint op = afo::test::steady_state(m, s_t);
  const double i_rel = op.current_rms / m.rated_current_rms - 1.0;
  std::printf("%-24s slip at rated torque %.4f", GetParam().c_str(), s_t);

  if (m.rated_speed) {
    const double w_sync = 2.0 * 3.14159265358979323846 * m.rated_frequency / m.pole_pairs;
    const double s_n = 1.0 - *m.rated_speed / w_sync;
    const afo::test::OperatingPoint at_n = afo::test::steady_state(m, s_n);
    const double tol = m.rated_power >= 1000.0 ? 0.20 : 0.30;
    std::printf(" (nameplate %.4f, %+.1f %%), torque at nameplate speed %+.1f %%", s_n,
                100.0 * (s_t / s_n - 1.0), 100.0 * (at_n.shaft_torque / m.rated_torque - 1.0));
    EXPECT_LE(std::abs(s_t / s_n - 1.0), tol) << "slip " << s_t << " for the rated torque, nameplate " << s_n;
    EXPECT_NEAR(m.rated_torque * *m.rated_speed / m.rated_power, 1.0, 0.005) << "torque is not power / speed";
  }
  std::printf(", current %+.1f %%", 100.0 * i_rel);

  const auto known = kKnownCurrentDeviation.find(GetParam());
  if (known != kKnownCurrentDeviation.end()) {
    EXPECT_NEAR(i_rel, known->second.relative, 0.01) << known->second.why;
  } else {
    EXPECT_LE(std::abs(i_rel), 0.10) << "circuit " << op.current_rms << " A, nameplate " << m.rated_current_rms;
  }
  if (m.rated_power_factor) {
    std::printf(", power factor %.3f (%.3f)", op.power_factor, *m.rated_power_factor);
    const double tol = std::min(std::max((1.0 - *m.rated_power_factor) / 6.0, 0.02), 0.07);
    EXPECT_NEAR(op.power_factor, *m.rated_power_factor, tol);
  }
  if (m.rated_efficiency) {
    std::printf(", efficiency %.3f (%.3f)", op.efficiency, *m.rated_efficiency);
    EXPECT_NEAR(op.efficiency, *m.rated_efficiency, 0.15 * (1.0 - *m.rated_efficiency));
  }
  if (m.saturation) {
    const double lm_curve = m.lm_static(op.magnetising_current);
    std::printf(", curve Lm at %.2f A %+.1f %%", op.magnetising_current, 100.0 * (lm_curve / m.lm - 1.0));
    EXPECT_NEAR(lm_curve / m.lm, 1.0, 0.10);
  }
  std::printf(", rotor flux %.3f Wb (rated_flux %.3f)\n", op.rotor_flux, m.rated_flux);

  const double i_n_peak = std::sqrt(2.0) * m.rated_current_rms;
  EXPECT_LT(m.rated_flux / m.lm, i_n_peak) << "rated flux needs more than rated current";
  EXPECT_GT(m.max_current, i_n_peak) << "the current limit is below rated current";
}

INSTANTIATE_TEST_SUITE_P(Files, MotorZoo, testing::ValuesIn(motor_files()),
                         [](const testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param.substr(0, p.param.size() - 5);
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// The zoo covers the sizes the drive must work on: 0.25 kW to at least 45 kW, 2 to 6 poles,
// the 230 V class (220-240 V) and 400 V.
TEST(MotorZoo, SpansTheCommonSizes) {
  double p_min = 1e12, p_max = 0.0;
  int pp_min = 99, pp_max = 0;
  bool low_voltage = false, v400 = false;
  int n = 0;
  for (const std::string& f : motor_files()) {
    const MotorParams m = afo::cfg::load_motor_file(kMotors + "/" + f);
    p_min = std::min(p_min, m.rated_power);
    p_max = std::max(p_max, m.rated_power);
    pp_min = std::min(pp_min, m.pole_pairs);
    pp_max = std::max(pp_max, m.pole_pairs);
    low_voltage = low_voltage || (m.rated_voltage_ll_rms >= 220.0 && m.rated_voltage_ll_rms <= 240.0);
    v400 = v400 || m.rated_voltage_ll_rms == 400.0;
    ++n;
  }
  EXPECT_GE(n, 6);
  EXPECT_LE(p_min, 250.0);
  EXPECT_GE(p_max, 45000.0);
  EXPECT_EQ(pp_min, 1);
  EXPECT_GE(pp_max, 3);
  EXPECT_TRUE(low_voltage);
  EXPECT_TRUE(v400);
}

// The zoo's real machine gives back its source's cold resistances (motors/modelica_18p5kw.toml:
// 0.56 and 0.42 ohm per delta phase at 20 C, the file holds them at 90 C).
TEST(MotorZoo, ModelicaMachineColdResistances) {
  const MotorParams m = afo::cfg::load_motor_file(kMotors + "/modelica_18p5kw.toml");
  EXPECT_NEAR(m.rs_at(20.0), 0.56 / 3.0, 1e-6);
  EXPECT_NEAR(m.rr_at(20.0), 0.42 / 3.0, 1e-6);
  // 410 W core loss at the 387.9 V inner voltage of a delta phase, 180 W friction at 1462.5 rpm.
  EXPECT_NEAR(m.iron_loss->r_fe, 387.9 * 387.9 / 410.0, 1e-9);
  const double w_n = 1462.5 * 2.0 * 3.14159265358979323846 / 60.0;
  EXPECT_NEAR(m.friction_torque(w_n) * w_n, 180.0, 1e-9);
}
