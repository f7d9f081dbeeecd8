// Protection that closes a gap found by the regeneration sweep: with the paper's pole-placement
// gain the estimator can lose an overhauled rotor while its own signals stay consistent (the
// demagnetised machine looks like an R-L load) and the rotor runs away with the estimated speed
// near zero, so overspeed on the estimate never fires. The stall rule trips it: the torque at its
// limit with the speed neither at nor moving towards the reference.
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/faults.h"
#include "../common/source_path.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

TEST(Protection, StallTripsARunawayTheEstimatorCannotSee) {
  auto sc = afo::host::load_scenario(afo::test::source_path("scenarios/regen_15rads_rated_ideal.toml"));
  sc.research.gain_design = afo::est::research::kGainPolePlacement;  // the paper's pole placement
  sc.drive.estimator.pole_factor = 1.5f;
  // Without the zero-frequency guard (docs/equations.md 8.10): its flux dip on the way up through
  // the rated-flux zero point keeps this pole-placement drive from losing the rotor, and the test
  // needs the runaway.
  sc.drive.control.zero_frequency_margin = 0.0f;
  sc.duration = 3.0;
  afo::host::HilSimulation sim(sc);
  double trip_time = -1.0, max_current_after = 0.0, speed_at_trip = 0.0;
  bool pwm_on_after = false;
  const int n = static_cast<int>(sc.duration / sim.plant().period());
  for (int k = 0; k < n; ++k) {
    sim.step();
    const auto& st = sim.drive().state();
    if (trip_time < 0 && st.fault != afo::fw::kFaultNone) {
      EXPECT_EQ(st.fault, afo::fw::kFaultStall);
      trip_time = sim.plant().time();
      speed_at_trip = sim.plant().truth().omega_m;
    }
    if (trip_time >= 0) {
      pwm_on_after = pwm_on_after || sim.hal().active_command().enable;
      if (sim.plant().time() > trip_time + 2e-4)
        for (double i : sim.plant().truth().i_phase) max_current_after = std::max(max_current_after, std::fabs(i));
    }
    sim.hal().advance_plant();
  }
  std::printf("stall trip at t = %.4f s, rotor at %.1f rad/s\n", trip_time, speed_at_trip);
  ASSERT_GT(trip_time, 0.0) << "the runaway was not detected";
  EXPECT_LT(trip_time, 2.0);
  EXPECT_FALSE(pwm_on_after && sim.plant().time() > trip_time + 2e-4) << "PWM must stay off after the trip";
  EXPECT_LT(max_current_after, sc.drive.protection.overcurrent);
}
