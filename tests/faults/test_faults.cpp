// Fault injection in the host closed loop (scenarios/fault_*.toml, docs/reliability.md). Each
// scenario runs the unchanged firmware against the plant with one [[fault]]; the run is checked
// for the documented fault code and detection time, the PWM off after the trip, no phase current
// beyond the overcurrent threshold after the trip, and no non-finite value anywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "../common/source_path.h"
#include "config/config_error.h"
#include "firmware/faults.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

namespace {

using afo::host::HilSimulation;
using afo::host::Scenario;

using afo::test::source_path;

struct FaultRun {
  Scenario scenario;
  double injected = -1.0;      // [s] the first [[fault]] applied
  double trip = -1.0;          // [s] first latched fault
  int fault = 0;
  int channel = -1;            // DriveState::fault_channel at the trip
  bool pwm_on_after = false;   // gates enabled in a period after the trip
  double peak_after = 0.0;     // max |i_phase| from one period after the trip [A]
  bool non_finite = false;
  double vdc_near_min = -1.0;  // first time the true DC link is within one count of vdc_min [s]
  double vdc_below = -1.0;     // first time it is one count below vdc_min [s]
  double vdc_near_max = -1.0;  // the same at vdc_max
  double vdc_above = -1.0;
  double max_est_error_after_injection = 0.0;  // |omega_hat_obs - omega_m| while running [rad/s]
  double rs_rel_error_end = 0.0;               // |rs_hat / rs_true - 1| at the end
  int snapshot_count = 0;
  double snapshot_last_current = 0.0;          // max |i_k| [A] of the newest snapshot sample
  bool pwm_on_at_trip = false;                 // gates enabled right after the tripping ISR
  uint32_t overrun_ticks = 0;                  // DriveState::overrun_ticks at the end
  double rs_clamp_start = -1.0;                // [s] start of the last stretch with rs at_limit and adaptation on
  double vdc_peak = 0.0;                       // max true DC link [V]
  double speed_peak = 0.0;                     // max |omega_m| [rad/s mech]
  double speed_end = 0.0;                      // mean omega_m over the last 0.2 s [rad/s mech]
  double current_peak_before_trip = 0.0;       // max |i_phase| before any trip [A]
  double speed_ref_end = 0.0;                  // the firmware's speed reference at the end [rad/s mech]
};

// event_time: for a scenario whose fault is in its own profiles (a speed command, a braking, a
// jammed rotor) rather than a [[fault]] table, the time it starts [s].
FaultRun run_fault(const std::string& file, double event_time = -1.0) {
  FaultRun r;
  r.scenario = afo::host::load_scenario(source_path(file));
  HilSimulation sim(r.scenario);
  const double period = sim.plant().period();
  const auto& prot = r.scenario.drive.protection;
  const double vdc_lsb = r.scenario.plant.sensors.vdc_full_scale / (std::ldexp(1.0, r.scenario.plant.sensors.adc_bits) - 1.0);
  const uint64_t n = static_cast<uint64_t>(std::llround(r.scenario.duration / period));
  for (uint64_t k = 0; k < n; ++k) {
    sim.step();
    const double t = sim.plant().time();
    const auto& x = sim.plant().truth();
    const auto& st = sim.drive().state();
    if (r.injected < 0.0 && sim.injection_time() >= 0.0) r.injected = sim.injection_time();
    if (r.injected < 0.0 && event_time >= 0.0 && t >= event_time - 0.5 * period) r.injected = event_time;
    if (r.trip < 0.0 && st.fault != afo::fw::kFaultNone) {
      r.trip = t;
      r.fault = st.fault;
      r.channel = st.fault_channel;
      r.pwm_on_at_trip = sim.hal().active_command().enable;
    }
    if (r.trip < 0.0) {
      const bool pinned = st.observer.rs.at_limit && sim.command_at(t).rs_adaptation && st.id == afo::fw::kStateRunning;
      if (!pinned) r.rs_clamp_start = -1.0;
      else if (r.rs_clamp_start < 0.0) r.rs_clamp_start = t;
    }
    // The firmware sees the quantised link: the crossing is known within one ADC count.
    if (r.vdc_near_min < 0.0 && x.vdc < prot.vdc_min + vdc_lsb) r.vdc_near_min = t;
    if (r.vdc_below < 0.0 && x.vdc < prot.vdc_min - vdc_lsb) r.vdc_below = t;
    if (r.vdc_near_max < 0.0 && x.vdc > prot.vdc_max - vdc_lsb) r.vdc_near_max = t;
    if (r.vdc_above < 0.0 && x.vdc > prot.vdc_max + vdc_lsb) r.vdc_above = t;
    double ipk = 0.0;
    for (double i : x.i_phase) ipk = std::max(ipk, std::fabs(i));
    r.vdc_peak = std::max(r.vdc_peak, x.vdc);
    r.speed_peak = std::max(r.speed_peak, std::fabs(x.omega_m));
    if (t > r.scenario.duration - 0.2) r.speed_end += x.omega_m * period / 0.2;
    if (r.trip < 0.0) r.current_peak_before_trip = std::max(r.current_peak_before_trip, ipk);
    if (r.trip >= 0.0 && t > r.trip + 0.5 * period) {
      r.peak_after = std::max(r.peak_after, ipk);
      r.pwm_on_after = r.pwm_on_after || sim.hal().active_command().enable;
    }
    for (double v : sim.trace_row()) r.non_finite = r.non_finite || !std::isfinite(v);
    if (r.injected >= 0.0 && st.id == afo::fw::kStateRunning) {
      const double est = afo::num::to_float(st.observer.speed.estimate) * sim.drive().params().base.mech_speed;
      r.max_est_error_after_injection = std::max(r.max_est_error_after_injection, std::fabs(est - x.omega_m));
    }
    sim.hal().advance_plant();
  }
  const auto& st = sim.drive().state();
  const double rs_hat = afo::num::to_float(st.observer.rs.estimate) * sim.drive().params().base.impedance;
  r.rs_rel_error_end = std::fabs(rs_hat / sim.plant().truth().rs - 1.0);
  r.snapshot_count = st.snapshot_count;
  r.speed_ref_end = afo::num::to_float(st.speed_ref) * sim.drive().params().base.mech_speed;
  r.overrun_ticks = st.overrun_ticks;
  const int newest = (st.snapshot_head + afo::fw::kSnapshotLength - 1) % afo::fw::kSnapshotLength;
  for (int k = 0; k < 3; ++k)
    r.snapshot_last_current = std::max(r.snapshot_last_current,
                                       std::fabs(static_cast<double>(st.snapshot[newest].i_phase[k])) *
                                           sim.drive().params().base.current);
  std::printf("%s: injected %.4f s, trip code %d (channel %d) at %.4f s: detection %.2f ms, peak after %.3f A\n",
              file.c_str(), r.injected, r.fault, r.channel, r.trip, 1e3 * (r.trip - r.injected), r.peak_after);
  return r;
}

// What every tripping fault must show.
void expect_safe_trip(const FaultRun& r, int code, double max_detection) {
  ASSERT_GE(r.injected, 0.0) << "the fault was never applied";
  ASSERT_GE(r.trip, 0.0) << "no trip";
  EXPECT_EQ(r.fault, code);
  EXPECT_GE(r.trip, r.injected) << "tripped before the fault";
  EXPECT_LE(r.trip - r.injected, max_detection);
  EXPECT_FALSE(r.pwm_on_after) << "PWM must stay off after the trip";
  EXPECT_FALSE(r.pwm_on_at_trip) << "PWM off in the tripping ISR";
  EXPECT_LT(r.peak_after, r.scenario.drive.protection.overcurrent);
  EXPECT_FALSE(r.non_finite);
  EXPECT_EQ(r.snapshot_count, afo::fw::kSnapshotLength) << "the trip snapshot is full";
}

TEST(Faults, OpenPhaseTripsWithThePhase) {
  const FaultRun r = run_fault("scenarios/fault_open_phase.toml");
  // 3 ms of samples with |i_ref,b| > 0.34 A, after at most 0.82 / omega_e with |i_ref,b| below it
  // (omega_e ~ 43 rad/s here): 22 ms.
  expect_safe_trip(r, afo::fw::kFaultOpenPhase, 22e-3);
  EXPECT_EQ(r.channel, 1);
}

TEST(Faults, OpenPhaseRealisticTripsWithThePhase) {
  // Switching inverter: after the trip the two connected legs freewheel through their diodes.
  const FaultRun r = run_fault("scenarios/fault_open_phase_realistic.toml");
  expect_safe_trip(r, afo::fw::kFaultOpenPhase, 22e-3);
  EXPECT_EQ(r.channel, 1);
}

TEST(Faults, CurrentOffsetStepTripsOnTheCurrentSum) {
  const FaultRun r = run_fault("scenarios/fault_current_offset_step.toml");
  // 200 counts = 0.49 A against 0.125 A + 5 % of the largest phase current: 1 ms (10 periods).
  expect_safe_trip(r, afo::fw::kFaultCurrentSensor, 1.1e-3);
  // The snapshot ends with the tripping sample: it carries the offset (0.49 A in phase a).
  EXPECT_GT(r.snapshot_last_current, 0.2);
}

TEST(Faults, CurrentGainStepTripsOnTheCurrentSum) {
  const FaultRun r = run_fault("scenarios/fault_current_gain_step.toml");
  // Residual 0.5 |i_b| above the threshold once |i_b| > 0.34 A: <= 0.74 / omega_e + 1 ms = 18 ms.
  expect_safe_trip(r, afo::fw::kFaultCurrentSensor, 18e-3);
}

TEST(Faults, FrozenAdcChannelTripsAsStuckWithTheChannel) {
  const FaultRun r = run_fault("scenarios/fault_adc_stuck.toml");
  // The residual is the true current's change since the freeze: <= 1.3 / omega_e + 1 ms = 31 ms.
  expect_safe_trip(r, afo::fw::kFaultAdcStuck, 31e-3);
  EXPECT_EQ(r.channel, 2);
}

TEST(Faults, FrozenAdcChannelRealisticTripsAsStuck) {
  // With noise on every channel a frozen code is the only one that does not move.
  const FaultRun r = run_fault("scenarios/fault_adc_stuck_realistic.toml");
  expect_safe_trip(r, afo::fw::kFaultAdcStuck, 31e-3);
  EXPECT_EQ(r.channel, 2);
}

TEST(Faults, DcSagTripsUndervoltageWhenTheLinkCrossesTheLimit) {
  const FaultRun r = run_fault("scenarios/fault_dc_sag.toml");
  // The capacitor holds the link up (the rectifier blocks): the trip follows the link, not the
  // supply. Not before the true link is within one ADC count of vdc_min, and within two periods
  // of it being one count below.
  expect_safe_trip(r, afo::fw::kFaultUndervoltage, 1.0);
  ASSERT_GE(r.vdc_near_min, 0.0);
  EXPECT_GE(r.trip, r.vdc_near_min);
  if (r.vdc_below >= 0.0) {
    EXPECT_LE(r.trip - r.vdc_below, 2.0e-4 + 1e-9);
  }
}

TEST(Faults, DcSurgeTripsOvervoltageWhenTheLinkCrossesTheLimit) {
  const FaultRun r = run_fault("scenarios/fault_dc_surge.toml");
  // 790 V behind 2 ohm into 470 uF: the link reaches vdc_max (751.8 V) after about
  // R C ln((790 - 537) / (790 - 751.8)) = 1.8 ms; the trip within two periods of that (one count).
  expect_safe_trip(r, afo::fw::kFaultOvervoltage, 2.5e-3);
  ASSERT_GE(r.vdc_near_max, 0.0);
  EXPECT_GE(r.trip, r.vdc_near_max);
  if (r.vdc_above >= 0.0) {
    EXPECT_LE(r.trip - r.vdc_above, 2.0e-4 + 1e-9);
  }
}

TEST(Faults, LoadBeyondTheTorqueLimitTripsStall) {
  const FaultRun r = run_fault("scenarios/fault_load_step.toml");
  // Stall: torque at its limit and the speed error above 15 rad/s for 0.5 s; the speed PI needs
  // about 0.23 s to bring the torque to the limit (the rotor is held near zero by the passive
  // part of the load until then).
  expect_safe_trip(r, afo::fw::kFaultStall, 0.8);
  EXPECT_GE(r.trip - r.injected, 0.5);
}

TEST(Faults, IsrOverrunTripsInTheOverrunningIsr) {
  const FaultRun r = run_fault("scenarios/fault_isr_overrun.toml");
  // The step's duration is checked before its output is written: the overrunning ISR itself
  // writes PWM off (detection time 0), and the measured 150 us (100 MHz ticks) is latched.
  expect_safe_trip(r, afo::fw::kFaultIsrOverrun, 0.0);
  EXPECT_EQ(r.overrun_ticks, 15000u);
}

TEST(Faults, RsBeyondTheClampTripsAfterTheClampTime) {
  const FaultRun r = run_fault("scenarios/fault_rs_clamp.toml");
  // The motor's Rs crosses the clamp (2 x nominal) at 1.5 s; rs_hat, 0.2 s behind, reaches it at
  // about 1.68 s; the trip follows rs_clamp_time (0.5 s) of samples at the clamp.
  expect_safe_trip(r, afo::fw::kFaultRsAtClamp, 1.5);
  ASSERT_GE(r.rs_clamp_start, 0.0);
  const double pinned = r.trip - r.rs_clamp_start;
  std::printf("rs_hat at its clamp from %.4f s, trip after %.4f s at the clamp\n", r.rs_clamp_start, pinned);
  EXPECT_GE(pinned, r.scenario.drive.protection.rs_clamp_time);
  EXPECT_LE(pinned, r.scenario.drive.protection.rs_clamp_time + 2.0e-4 + 1e-9);
  EXPECT_GE(r.trip, 1.5 + r.scenario.drive.protection.rs_clamp_time) << "not before the true Rs has left the clamp";
}

TEST(Faults, RsDriftIsTrackedWithoutATrip) {
  const FaultRun r = run_fault("scenarios/fault_rs_drift.toml");
  ASSERT_GE(r.injected, 0.0);
  EXPECT_EQ(r.fault, 0) << "an Rs drift is not a fault";
  EXPECT_FALSE(r.non_finite);
  EXPECT_LT(r.max_est_error_after_injection, 1.5);
  EXPECT_LT(r.rs_rel_error_end, 0.01) << "rs_hat follows rs_true after the ramp";
}

// --- the faults the drive must survive: it trips, or it limits ------------------------------

// Checks of a DC-link trip: not before the true link is within one ADC count of the limit, and
// within two periods of it being one count beyond (the detection is the sample that crosses).
void expect_dc_link_crossing(const FaultRun& r, double near, double beyond) {
  ASSERT_GE(near, 0.0) << "the link never came near the limit";
  EXPECT_GE(r.trip, near);
  if (beyond >= 0.0) {
    EXPECT_LE(r.trip - beyond, 2.0e-4 + 1e-9);
  }
}

TEST(Faults, RegenerativeBrakingWithoutChopperTripsOvervoltage) {
  // Braking the 2.2 kW motor from 220 rad/s at its torque limit returns the rotor's energy
  // (0.5 J w^2 = 150 J) to its 470 uF link, which the rectifier cannot discharge: it rises above
  // vdc_max (760 V). After the trip the machine's EMF still charges it through the diodes, briefly.
  const FaultRun r = run_fault("scenarios/fault_regen_overvoltage.toml", 2.0);
  std::printf("regenerative braking: link peak %.1f V\n", r.vdc_peak);
  expect_safe_trip(r, afo::fw::kFaultOvervoltage, 0.1);
  expect_dc_link_crossing(r, r.vdc_near_max, r.vdc_above);
  EXPECT_LT(r.vdc_peak, r.scenario.plant.sensors.vdc_full_scale) << "the link stays within the ADC's range after the trip";
}

TEST(Faults, RegenerativeBrakingWithChopperDoesNotTrip) {
  // The nearest non-fault: the same braking with a braking chopper (50 ohm from 700 V).
  const FaultRun r = run_fault("scenarios/fault_regen_braking_chopper.toml", 2.0);
  std::printf("braking with chopper: link peak %.1f V, speed at the end %.2f rad/s\n", r.vdc_peak, r.speed_end);
  EXPECT_EQ(r.fault, 0);
  EXPECT_LT(r.vdc_peak, r.scenario.drive.protection.vdc_max);
  EXPECT_LT(std::fabs(r.speed_end), 1.0) << "braked to standstill";
  EXPECT_FALSE(r.non_finite);
}

TEST(Faults, LossOfTheDcSupplyTripsUndervoltageWhenTheLinkCrossesTheLimit) {
  // 100 rad/s at rated load (about 150 W) from 470 uF: the link falls from 537 V to vdc_min
  // (268.5 V) as the capacitor's 51 J are used up.
  const FaultRun r = run_fault("scenarios/fault_dc_loss.toml");
  expect_safe_trip(r, afo::fw::kFaultUndervoltage, 1.0);
  expect_dc_link_crossing(r, r.vdc_near_min, r.vdc_below);
}

TEST(Faults, SaturatingCurrentSensorTripsOnTheCurrentSum) {
  // Phase a reads at most 0.6 A while its current peaks at about 1.1 A: the residual exceeds the
  // current-sum threshold (0.125 A + 5 % of the largest phase current) while |i_a| is above about
  // 0.78 A, and current_sum_time (1 ms) later the drive trips. Bound: half an electrical period
  // (omega_e ~ 43 rad/s: 73 ms) for |i_a| to get there, plus 1 ms. The clipped code is constant
  // only from the first clipped sample, one sample fewer than the count, so the channel is not
  // named: code 14.
  const FaultRun r = run_fault("scenarios/fault_current_saturation.toml");
  expect_safe_trip(r, afo::fw::kFaultCurrentSensor, 74e-3);
}

TEST(Faults, SpeedCommandBeyondTheLimitIsLimitedToMaxSpeed) {
  // 1000 rad/s asked: the firmware's reference is max_speed (300 rad/s). At 537 V with this load
  // the voltage limit holds the rotor below it (259 rad/s measured): the drive runs there, which is
  // not a stall (firmware/protection/stall.h), and stays below the overspeed threshold.
  const FaultRun r = run_fault("scenarios/fault_speed_command_beyond_limit.toml", 1.0);
  const double max_speed = r.scenario.drive.motor.max_speed;
  std::printf("speed command beyond the limit: reference %.1f rad/s, peak %.1f rad/s, end %.1f rad/s (max_speed %.0f)\n",
              r.speed_ref_end, r.speed_peak, r.speed_end, max_speed);
  EXPECT_EQ(r.fault, 0);
  EXPECT_NEAR(r.speed_ref_end, max_speed, 1e-3 * max_speed) << "the command is clamped to max_speed";
  EXPECT_LE(r.speed_end, max_speed);
  EXPECT_LT(r.speed_peak, r.scenario.drive.protection.overspeed);
  EXPECT_FALSE(r.non_finite);
}

TEST(Faults, LockedRotorTripsStall) {
  // A jammed machine: the speed loop reaches its torque limit and the rotor does not move; the
  // stall rule trips stall_time (0.5 s) after the torque reaches the limit.
  const FaultRun r = run_fault("scenarios/fault_locked_rotor.toml", 0.3);
  expect_safe_trip(r, afo::fw::kFaultStall, 1.0);
  EXPECT_GE(r.trip - r.injected, r.scenario.drive.protection.stall_time);
  // Locked: the friction's tanh characteristic lets it creep at 0.5 atanh(3/10) = 0.155 rad/s.
  EXPECT_LT(r.speed_peak, 0.17) << "the rotor stayed locked";
}

TEST(Faults, OverloadForAMinuteRunsWithinTheCurrentLimit) {
  // 1.5 x rated torque for 60 s: inside the torque limit (2 x rated), so the drive holds the
  // speed; there is no thermal (I^2 t) model, so nothing trips (docs/reliability.md, not done).
  const FaultRun r = run_fault("scenarios/fault_overload_minute.toml");
  std::printf("overload for a minute: peak phase current %.3f A (max_current %.2f A), speed at the end %.2f rad/s\n",
              r.current_peak_before_trip, r.scenario.drive.motor.max_current, r.speed_end);
  EXPECT_EQ(r.fault, 0);
  EXPECT_LE(r.current_peak_before_trip, 1.02 * r.scenario.drive.motor.max_current);
  EXPECT_NEAR(r.speed_end, 20.0, 1.0);
}

// --- the reader ---------------------------------------------------------------------------

std::string write(const std::string& name, const std::string& body) {
  const std::string path = testing::TempDir() + name + ".toml";
  std::ofstream f(path);
  f << "[scenario]\nname = \"" << name << "\"\nmotor = \"" << source_path("motors/paper_250w.toml")
    << "\"\nduration = 2.0\n\n" << body << "\n";
  return path;
}

void expect_rejected(const std::string& name, const std::string& body, const std::string& key,
                     const std::string& reason_part) {
  const std::string path = write(name, body);
  try {
    afo::host::load_scenario(path);
    ADD_FAILURE() << name << ": accepted";
  } catch (const afo::cfg::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find("key '" + key + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find(reason_part), std::string::npos) << msg;
  }
}

TEST(FaultReader, ReadsEveryKind) {
  const std::string path = write("all_kinds",
                                 "[inverter.dc_link]\nstiff = false\n"
                                 "[[fault]]\nkind = \"open_phase\"\ntime = 1.5\nphase = \"c\"\n"
                                 "[[fault]]\nkind = \"current_offset_step\"\ntime = 0.5\nchannel = \"b\"\ncounts = -40\n"
                                 "[[fault]]\nkind = \"current_gain_step\"\ntime = 0.6\nchannel = \"a\"\ngain_error = 0.2\n"
                                 "[[fault]]\nkind = \"adc_stuck\"\ntime = 0.7\nchannel = \"a\"\ncode = 100\n"
                                 "[[fault]]\nkind = \"dc_sag\"\ntime = 0.8\nvoltage = 300.0\n"
                                 "[[fault]]\nkind = \"dc_surge\"\ntime = 0.9\nvoltage = 700.0\n"
                                 "[[fault]]\nkind = \"load_step\"\ntime = 1.0\ntorque = 2.0\n"
                                 "[[fault]]\nkind = \"rs_drift\"\ntime = 1.1\nrs_rel = 0.3\nramp_time = 0.5\n"
                                 "[[fault]]\nkind = \"isr_overrun\"\ntime = 1.2\nduration = 2e-4\n");
  const Scenario s = afo::host::load_scenario(path);
  ASSERT_EQ(s.faults.size(), 9u);
  using K = afo::host::FaultEvent::Kind;
  EXPECT_EQ(s.faults[0].kind, K::current_offset_step);  // sorted by time
  EXPECT_EQ(s.faults[0].channel, 1);
  EXPECT_DOUBLE_EQ(s.faults[0].value, -40.0);
  EXPECT_EQ(s.faults[2].kind, K::adc_stuck);
  EXPECT_EQ(s.faults[2].code, 100);
  EXPECT_EQ(s.faults.back().kind, K::open_phase);
  EXPECT_EQ(s.faults.back().channel, 2);
  EXPECT_EQ(s.faults[7].kind, K::isr_overrun);
  EXPECT_DOUBLE_EQ(s.faults[7].value, 2e-4);
  ASSERT_EQ(s.plant.mechanics.load.size(), 1u);
  EXPECT_DOUBLE_EQ(s.plant.mechanics.load[0].t_start, 1.0);
  EXPECT_DOUBLE_EQ(s.plant.rs_drift_rel, 0.3);
  EXPECT_DOUBLE_EQ(s.plant.rs_drift_t1, 1.6);
}

TEST(FaultReader, ReadsTheSupplyLossAndSensorSaturation) {
  const std::string path = write("loss_and_saturation",
                                 "[inverter.dc_link]\nstiff = false\n"
                                 "[[fault]]\nkind = \"current_saturation\"\ntime = 0.5\nchannel = \"c\"\nlimit = 1.2\n"
                                 "[[fault]]\nkind = \"dc_loss\"\ntime = 0.7\n");
  const Scenario s = afo::host::load_scenario(path);
  ASSERT_EQ(s.faults.size(), 2u);
  using K = afo::host::FaultEvent::Kind;
  EXPECT_EQ(s.faults[0].kind, K::current_saturation);
  EXPECT_EQ(s.faults[0].channel, 2);
  EXPECT_DOUBLE_EQ(s.faults[0].value, 1.2);
  EXPECT_EQ(s.faults[1].kind, K::dc_loss);
  EXPECT_DOUBLE_EQ(s.faults[1].time, 0.7);
}

TEST(FaultReader, RejectsBadTables) {
  expect_rejected("stiff_loss", "[[fault]]\nkind = \"dc_loss\"\ntime = 1.0\n", "fault[0].kind", "finite DC link");
  expect_rejected("loss_no_rectifier", "[inverter.dc_link]\nstiff = false\nrectifier = false\n[[fault]]\nkind = \"dc_loss\"\ntime = 1.0\n",
                  "fault[0].kind", "rectifier");
  expect_rejected("saturation_beyond_full_scale",
                  "[[fault]]\nkind = \"current_saturation\"\ntime = 1.0\nchannel = \"a\"\nlimit = 5.0\n", "fault[0].limit",
                  "below the current full scale");
  expect_rejected("saturation_no_limit", "[[fault]]\nkind = \"current_saturation\"\ntime = 1.0\nchannel = \"a\"\n",
                  "fault[0].limit", "");
  expect_rejected("saturation_negative", "[[fault]]\nkind = \"current_saturation\"\ntime = 1.0\nchannel = \"b\"\nlimit = -1.0\n",
                  "fault[0].limit", "must be positive");
  expect_rejected("bad_kind", "[[fault]]\nkind = \"meteor\"\ntime = 1.0\n", "fault[0].kind", "must be one of");
  expect_rejected("no_time", "[[fault]]\nkind = \"open_phase\"\nphase = \"a\"\n", "fault[0].time", "");
  expect_rejected("negative_time", "[[fault]]\nkind = \"open_phase\"\ntime = -1.0\nphase = \"a\"\n", "fault[0].time",
                  "must not be negative");
  expect_rejected("late", "[[fault]]\nkind = \"open_phase\"\ntime = 2.5\nphase = \"a\"\n", "fault[0].time",
                  "before the end");
  expect_rejected("bad_phase", "[[fault]]\nkind = \"open_phase\"\ntime = 1.0\nphase = \"d\"\n", "fault[0].phase",
                  "\"a\", \"b\" or \"c\"");
  expect_rejected("big_offset", "[[fault]]\nkind = \"current_offset_step\"\ntime = 1.0\nchannel = \"a\"\ncounts = 5000\n",
                  "fault[0].counts", "ADC range");
  expect_rejected("bad_gain", "[[fault]]\nkind = \"current_gain_step\"\ntime = 1.0\nchannel = \"a\"\ngain_error = -2\n",
                  "fault[0].gain_error", "");
  expect_rejected("bad_code", "[[fault]]\nkind = \"adc_stuck\"\ntime = 1.0\nchannel = \"a\"\ncode = 4096\n",
                  "fault[0].code", "[0, 4095]");
  expect_rejected("float_code", "[[fault]]\nkind = \"adc_stuck\"\ntime = 1.0\nchannel = \"a\"\ncode = 10.5\n",
                  "fault[0].code", "");
  expect_rejected("stiff_sag", "[[fault]]\nkind = \"dc_sag\"\ntime = 1.0\nvoltage = 300.0\n", "fault[0].kind",
                  "finite DC link");
  expect_rejected("sag_up", "[inverter.dc_link]\nstiff = false\n[[fault]]\nkind = \"dc_sag\"\ntime = 1.0\nvoltage = 600.0\n",
                  "fault[0].voltage", "below the nominal");
  expect_rejected("surge_down",
                  "[inverter.dc_link]\nstiff = false\n[[fault]]\nkind = \"dc_surge\"\ntime = 1.0\nvoltage = 500.0\n",
                  "fault[0].voltage", "above the nominal");
  expect_rejected("zero_load", "[[fault]]\nkind = \"load_step\"\ntime = 1.0\ntorque = 0.0\n", "fault[0].torque",
                  "must not be zero");
  expect_rejected("two_drifts",
                  "[motor_drift]\nrs_rel = 0.2\nt_start = 0.0\nt_end = 1.0\n"
                  "[[fault]]\nkind = \"rs_drift\"\ntime = 1.0\nrs_rel = 0.3\nramp_time = 0.5\n",
                  "fault[0].kind", "only one Rs drift");
  expect_rejected("overrun_no_duration", "[[fault]]\nkind = \"isr_overrun\"\ntime = 1.0\n", "fault[0].duration", "");
  expect_rejected("overrun_negative", "[[fault]]\nkind = \"isr_overrun\"\ntime = 1.0\nduration = -1e-4\n",
                  "fault[0].duration", "must be positive");
  expect_rejected("overrun_long", "[[fault]]\nkind = \"isr_overrun\"\ntime = 1.0\nduration = 2.0\n",
                  "fault[0].duration", "at most 1 s");
  expect_rejected("stray_key", "[[fault]]\nkind = \"open_phase\"\ntime = 1.0\nphase = \"a\"\nchannel = \"b\"\n",
                  "fault[0].channel", "unknown key");
}

}  // namespace
