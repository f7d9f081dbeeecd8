// The ISR deadline of the firmware's ISR glue (firmware/isr.h), with a scripted tick counter: the
// step's duration (entry to just before the output is written) and the whole ISR's (entry to exit)
// are checked against params.isr_budget_ticks; either trips kFaultIsrOverrun with PWM off in the
// same ISR and latches the duration. The closed-loop case (a [[fault]] isr_overrun on the host's
// simulated clock) is in test_faults.cpp.
#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "firmware/faults.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

namespace {

std::string source_path(const std::string& rel) { return std::string(AFO_SOURCE_DIR) + "/" + rel; }

// A HAL over the closed loop's HostHal whose tick counter returns scripted values (three reads
// per ISR: entry, after the step, exit); with an empty script it is HostHal's simulated clock.
class ScriptedClockHal {
 public:
  explicit ScriptedClockHal(afo::host::HostHal& hal) : hal_(hal) {}
  afo::hal::AdcFrame read_adc() { return hal_.read_adc(); }
  uint32_t read_encoder() { return hal_.read_encoder(); }
  void write_pwm(const afo::hal::PwmCommand& c) {
    writes.push_back(c);
    hal_.write_pwm(c);
  }
  void dlog(const afo::hal::DlogRecord& r) { hal_.dlog(r); }
  uint16_t pwm_period_counts() const { return hal_.pwm_period_counts(); }
  uint32_t timer_ticks() {
    ++reads;
    if (script.empty()) return hal_.timer_ticks();
    const uint32_t t = script.front();
    script.pop_front();
    return t;
  }
  std::deque<uint32_t> script;
  std::vector<afo::hal::PwmCommand> writes;
  int reads = 0;

 private:
  afo::host::HostHal& hal_;
};

class IsrDeadline : public testing::Test {
 protected:
  void SetUp() override { scenario_ = afo::host::load_scenario(source_path("scenarios/fault_isr_overrun.toml")); }
  // Runs the closed loop through ScriptedClockHal up to `seconds` (the drive is Running then).
  void run_until(afo::host::HilSimulation& sim, ScriptedClockHal& hal, double seconds) {
    while (sim.plant().time() < seconds - 0.5 * sim.plant().period()) isr(sim, hal);
  }
  void isr(afo::host::HilSimulation& sim, ScriptedClockHal& hal) {
    hal.writes.clear();
    sim.drive().product()->on_pwm_interrupt(hal, sim.command_at(sim.plant().time()));
    sim.hal().advance_plant();
  }
  afo::host::Scenario scenario_;
};

TEST_F(IsrDeadline, BudgetIsThePwmPeriodInTicks) {
  afo::host::HilSimulation sim(scenario_);
  EXPECT_EQ(sim.drive().params().isr_budget_ticks, 10000u);  // 100 us at 100 MHz
  ScriptedClockHal hal(sim.hal());
  run_until(sim, hal, 0.5);
  EXPECT_EQ(sim.drive().state().fault, afo::fw::kFaultNone);
  EXPECT_EQ(sim.drive().state().isr_ticks, 2500u) << "the nominal 25 us of the simulated clock";
  EXPECT_EQ(sim.drive().state().isr_ticks_max, 2500u);
  EXPECT_EQ(hal.reads, 3 * 5000) << "entry, after the step, exit";
}

TEST_F(IsrDeadline, LongStepTripsBeforeItsOutputIsWritten) {
  afo::host::HilSimulation sim(scenario_);
  ScriptedClockHal hal(sim.hal());
  run_until(sim, hal, 0.9);
  ASSERT_EQ(sim.drive().state().id, afo::fw::kStateRunning);
  hal.script = {1000u, 11001u, 11002u};  // a step of 10001 ticks: one over the budget
  isr(sim, hal);
  const auto& st = sim.drive().state();
  EXPECT_EQ(st.fault, afo::fw::kFaultIsrOverrun);
  EXPECT_EQ(st.overrun_ticks, 10001u);
  ASSERT_EQ(hal.writes.size(), 1u) << "the only write of this ISR is the off command";
  EXPECT_FALSE(hal.writes[0].enable);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(hal.writes[0].compare[k], scenario_.drive.board.pwm_period_counts / 2);
  EXPECT_FALSE(sim.hal().active_command().enable) << "gates off at once";
}

TEST_F(IsrDeadline, LongTailTripsAtTheExitOfTheSameIsr) {
  afo::host::HilSimulation sim(scenario_);
  ScriptedClockHal hal(sim.hal());
  run_until(sim, hal, 0.9);
  ASSERT_EQ(sim.drive().state().id, afo::fw::kStateRunning);
  hal.script = {0u, 2000u, 12000u};  // the step in time, the write and DLOG record after it too long
  isr(sim, hal);
  const auto& st = sim.drive().state();
  EXPECT_EQ(st.fault, afo::fw::kFaultIsrOverrun);
  EXPECT_EQ(st.overrun_ticks, 12000u);
  ASSERT_EQ(hal.writes.size(), 2u) << "the step's output, then the off command";
  EXPECT_TRUE(hal.writes[0].enable);
  EXPECT_FALSE(hal.writes[1].enable);
  EXPECT_FALSE(sim.hal().active_command().enable) << "gates off before the next period";
  // Latched, PWM stays off, and the next ISRs (nominal again) do not change the latched value.
  for (int k = 0; k < 10; ++k) {
    isr(sim, hal);
    EXPECT_FALSE(sim.hal().active_command().enable);
  }
  EXPECT_EQ(sim.drive().state().fault, afo::fw::kFaultIsrOverrun);
  EXPECT_EQ(sim.drive().state().overrun_ticks, 12000u);
}

TEST_F(IsrDeadline, ExactlyTheBudgetAndACounterWrapDoNotTrip) {
  afo::host::HilSimulation sim(scenario_);
  ScriptedClockHal hal(sim.hal());
  run_until(sim, hal, 0.9);
  hal.script = {5u, 10005u, 10005u};  // exactly 10000 ticks: not over
  isr(sim, hal);
  EXPECT_EQ(sim.drive().state().fault, afo::fw::kFaultNone);
  hal.script = {0xFFFFFF00u, 0x00000100u, 0x00000200u};  // wraps: 512 and 768 ticks
  isr(sim, hal);
  EXPECT_EQ(sim.drive().state().fault, afo::fw::kFaultNone);
  EXPECT_EQ(sim.drive().state().isr_ticks, 768u);
  EXPECT_TRUE(sim.hal().active_command().enable);
}

TEST_F(IsrDeadline, ZeroBudgetOrNoClockIsOff) {
  for (int variant = 0; variant < 2; ++variant) {
    afo::host::Scenario sc = scenario_;
    if (variant == 0) sc.drive.protection.isr_budget = 0.0f;
    else sc.drive.board.timer_frequency = 0.0f;
    afo::host::HilSimulation sim(sc);
    EXPECT_EQ(sim.drive().params().isr_budget_ticks, 0u);
    ScriptedClockHal hal(sim.hal());
    run_until(sim, hal, 0.9);
    hal.script = {0u, 1000000000u, 1000000000u};
    isr(sim, hal);
    EXPECT_EQ(sim.drive().state().fault, afo::fw::kFaultNone) << variant;
  }
}

TEST_F(IsrDeadline, ClearFaultClearsTheLatchedDuration) {
  afo::host::HilSimulation sim(scenario_);
  ScriptedClockHal hal(sim.hal());
  run_until(sim, hal, 0.9);
  hal.script = {0u, 20000u, 20000u};
  isr(sim, hal);
  ASSERT_EQ(sim.drive().state().overrun_ticks, 20000u);
  afo::fw::DriveCommand clear;  // run off, clear_fault on
  clear.clear_fault = true;
  sim.drive().product()->on_pwm_interrupt(hal, clear);
  sim.hal().advance_plant();
  EXPECT_EQ(sim.drive().state().id, afo::fw::kStateIdle);
  EXPECT_EQ(sim.drive().state().fault, afo::fw::kFaultNone);
  EXPECT_EQ(sim.drive().state().overrun_ticks, 0u);
}

}  // namespace
