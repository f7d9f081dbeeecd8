// Every injected fault of docs/reliability.md (scenarios/fault_*.toml), moved to three zoo motors
// (tools/zoo/transplant.h: the 2.2 kW, the 18.5 kW and the largest, 75 kW; CTest runs the 2.2 kW
// only: tests/zoo/CMakeLists.txt), is detected with its
// fault code within its documented time; the scenarios that must not trip do not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "../common/scratch_dir.h"
#include "../common/source_path.h"
#include "firmware/faults.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "transplant.h"
#include "zoo.h"

namespace {

struct Expected {
  const char* file;
  int code;            // 0: must not trip
  double bound;        // [s] detection after the injection, at the reference stator frequency
  double per_omega_e;  // [rad]: + per_omega_e / omega_e, the part that waits for a phase angle
  double event;        // [s] in the source scenario, for a fault in its profiles; < 0: its [[fault]]
};

// Bounds of docs/reliability.md: open phase 3 ms + 2 asin(0.25) / omega_e (+ the delivered
// reference's lag, 0.8 ms); the current-sum rule 1 ms after |g i_k| first exceeds its threshold
// (gain step: at most 0.74 / omega_e); the stuck channel once the true current has left the
// frozen code (31 ms at 40 rad/s electrical); the others fixed.
const Expected kFaults[] = {
    {"fault_open_phase", afo::fw::kFaultOpenPhase, 4e-3, 0.51, -1},
    {"fault_open_phase_realistic", afo::fw::kFaultOpenPhase, 4e-3, 0.51, -1},
    {"fault_current_offset_step", afo::fw::kFaultCurrentSensor, 1.1e-3, 0.0, -1},
    {"fault_current_gain_step", afo::fw::kFaultCurrentSensor, 1.1e-3, 0.74, -1},
    {"fault_adc_stuck", afo::fw::kFaultAdcStuck, 1.1e-3, 1.2, -1},
    {"fault_adc_stuck_realistic", afo::fw::kFaultAdcStuck, 1.1e-3, 1.2, -1},
    {"fault_current_saturation", afo::fw::kFaultCurrentSensor, 1.1e-3, 2.9, -1},  // or 13: the clipped code is frozen
    {"fault_dc_sag", afo::fw::kFaultUndervoltage, 1.0, 0.0, -1},
    {"fault_dc_surge", afo::fw::kFaultOvervoltage, 2.5e-3, 0.0, -1},
    {"fault_dc_loss", afo::fw::kFaultUndervoltage, 1.0, 0.0, -1},
    {"fault_isr_overrun", afo::fw::kFaultIsrOverrun, 0.0, 0.0, -1},
    {"fault_load_step", afo::fw::kFaultStall, 0.8, 0.0, -1},
    {"fault_locked_rotor", afo::fw::kFaultStall, 1.0, 0.0, 0.3},
    {"fault_rs_clamp", afo::fw::kFaultRsAtClamp, 1.5, 0.0, -1},
    {"fault_regen_overvoltage", afo::fw::kFaultOvervoltage, 0.1, 0.0, 2.0},
    {"fault_rs_drift", 0, 0.0, 0.0, -1},
    {"fault_regen_braking_chopper", 0, 0.0, 0.0, -1},
    {"fault_speed_command_beyond_limit", 0, 0.0, 0.0, -1},
};

struct FaultRun {
  double injected = -1.0, trip = -1.0;
  int fault = 0;
  bool pwm_on_after = false;
  // The DC-link rules trip in the ISR where the measured link crosses its limit: the first time
  // the true link is within one ADC count of it, and one count beyond it [s].
  double vdc_near = -1.0, vdc_beyond = -1.0;
};

FaultRun run_fault(const afo::host::Scenario& s, double event, int vdc_rule) {
  FaultRun r;
  afo::host::HilSimulation sim(s);
  const double period = sim.plant().period();
  const uint64_t n = static_cast<uint64_t>(std::llround(s.duration / period));
  for (uint64_t k = 0; k < n; ++k) {
    sim.step();
    const double t = sim.plant().time();
    if (r.injected < 0.0 && sim.injection_time() >= 0.0) r.injected = sim.injection_time();
    if (r.injected < 0.0 && event >= 0.0 && t >= event - 0.5 * period) r.injected = event;
    const auto& st = sim.drive().state();
    const auto& prot = s.drive.protection;
    const double lsb = s.plant.sensors.vdc_full_scale / (std::ldexp(1.0, s.plant.sensors.adc_bits) - 1.0);
    const double vdc = sim.plant().truth().vdc;
    const bool over = vdc_rule == afo::fw::kFaultOvervoltage;
    if (vdc_rule && r.vdc_near < 0.0 && (over ? vdc > prot.vdc_max - lsb : vdc < prot.vdc_min + lsb)) r.vdc_near = t;
    if (vdc_rule && r.vdc_beyond < 0.0 && (over ? vdc > prot.vdc_max + lsb : vdc < prot.vdc_min - lsb)) r.vdc_beyond = t;
    if (r.trip < 0.0 && st.fault != afo::fw::kFaultNone) {
      r.trip = t;
      r.fault = st.fault;
    } else if (r.trip >= 0.0 && t > r.trip + 0.5 * period) {
      r.pwm_on_after = r.pwm_on_after || sim.hal().active_command().enable;
    }
    sim.hal().advance_plant();
  }
  return r;
}

// Not met yet (docs/results.md, "Faults on the zoo's motors"): run and printed, not asserted. On
// chapman_75kw the plant stops with "too many switching events (chattering)" after the trip in
// these two scenarios (the gates off on a spinning 75 kW machine with iron loss; the other 16
// complete and are asserted).
const std::set<std::string> kKnownShortfalls = {"fault_current_saturation@chapman_75kw",
                                                "fault_isr_overrun@chapman_75kw"};

class ZooFaults : public testing::TestWithParam<const char*> {};

TEST_P(ZooFaults, EveryInjectedFaultIsFoundInItsTime) {
  const std::string dir = afo::test::scratch_dir("afo_zoo_faults_") + "/" + GetParam();
  const afo::zoo::MotorRatings m = afo::zoo::motor_ratings(afo::test::source_path(std::string("motors/") + GetParam() + ".toml"));
  for (const Expected& e : kFaults) {
    const afo::zoo::Transplant tp =
        afo::zoo::transplant_scenario(afo::test::source_path(std::string("scenarios/") + e.file + ".toml"), m, dir);
    afo::host::Scenario s = afo::host::load_scenario(tp.path);
    const bool dc_rule = e.code == afo::fw::kFaultOvervoltage || e.code == afo::fw::kFaultUndervoltage;
    if (dc_rule) s.duration += 3.0;  // a motor with lower losses discharges the link more slowly
    // Stator frequency at the injection: the source's 20 rad/s mechanical scaled by the speed ratio.
    const double omega_e = 20.0 * tp.speed_ratio * s.plant.motor.pole_pairs;
    const double bound = e.bound + e.per_omega_e / omega_e + 2.0e-4;
    const bool known = kKnownShortfalls.count(std::string(e.file) + "@" + GetParam()) != 0;
    FaultRun r;
    try {
      r = run_fault(s, e.event >= 0.0 ? e.event + tp.time_shift : -1.0, dc_rule ? e.code : 0);
    } catch (const std::exception& x) {
      if (known) std::printf("%s on %s: known shortfall: %s\n", e.file, GetParam(), x.what());
      else ADD_FAILURE() << e.file << " on " << GetParam() << ": " << x.what();
      continue;
    }
    std::printf("%s on %s: shift %+.3f s, injected %.4f s, trip %d at %.4f s: detection %.2f ms (bound %.2f ms)\n", e.file,
                GetParam(), tp.time_shift, r.injected, r.fault, r.trip, 1e3 * (r.trip - r.injected), 1e3 * bound);
    if (known) {
      std::printf("%s on %s: known shortfall (trip %d at %.4f s, link crossing %.4f s)\n", e.file, GetParam(), r.fault,
                  r.trip, r.vdc_beyond);
      continue;
    }
    if (e.code == 0) {
      EXPECT_EQ(r.fault, 0) << e.file << " on " << GetParam();
      continue;
    }
    ASSERT_GE(r.injected, 0.0) << e.file << ": never injected";
    const bool sensor_code = e.code == afo::fw::kFaultCurrentSensor && r.fault == afo::fw::kFaultAdcStuck &&
                             std::string(e.file) == "fault_current_saturation";
    if (!sensor_code) {
      EXPECT_EQ(r.fault, e.code) << e.file << " on " << GetParam();
    }
    EXPECT_GE(r.trip, r.injected) << e.file << " tripped before the fault";
    if (dc_rule) {
      // docs/reliability.md: in the ISR where the measured link crosses the limit, whatever the
      // time from the injection (the hold-up time of a sag or a supply loss follows the motor's
      // losses and the link's energy): not before the true link is within one ADC count of the
      // limit, and within two periods of it being one count beyond. A trip in time stops the
      // excursion (gates off: the link no longer discharges into the motor), so the link may
      // never get one count beyond; a late trip lets it, and fails.
      ASSERT_GE(r.vdc_near, 0.0) << e.file << " on " << GetParam() << ": the link never reached its limit";
      EXPECT_GE(r.trip, r.vdc_near) << e.file << " on " << GetParam();
      if (r.vdc_beyond >= 0.0) {
        EXPECT_LE(r.trip, r.vdc_beyond + 2.0e-4 + 1e-9) << e.file << " on " << GetParam();
      }
      std::printf("%s on %s: link within one count of the limit at %.4f s, one count beyond at %.4f s\n", e.file,
                  GetParam(), r.vdc_near, r.vdc_beyond);
    } else {
      EXPECT_LE(r.trip - r.injected, bound) << e.file << " on " << GetParam();
    }
    EXPECT_FALSE(r.pwm_on_after) << e.file;
  }
}

INSTANTIATE_TEST_SUITE_P(Motors, ZooFaults, testing::Values("generic_2p2kw", "modelica_18p5kw", "chapman_75kw"),
                         [](const testing::TestParamInfo<const char*>& i) { return std::string(i.param); });

}  // namespace
