// Processor-in-the-loop: a sensorless closed-loop run of scenarios/default.toml is recorded ISR by
// ISR (inputs and outputs), replayed by the host build of the PIL replay and by the Cortex-M4F
// image under QEMU; both must be bit-identical to the closed loop, for the float and the Q24
// build, here and on 3.5 s of paper_fig12_reversal_3 (skipped with the reason when the cross
// toolchain or QEMU is missing).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "../common/scratch_dir.h"
#include "../common/source_path.h"
#include "pil_util.h"

namespace {

using afo::host::IsrRecording;
using afo::host::ReplayOutputs;

constexpr double kSeconds = 1.0;  // calibration, magnetising, the speed step at 0.5 s

// Per process (ctest runs the cases of this file in parallel processes), removed at exit.
std::string temp(const std::string& name) { return afo::test::scratch_file("afo_pil_", name); }

class Pil : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    recording_ = new IsrRecording(afo::pil_test::record_scenario(afo::test::source_path("scenarios/default.toml"), kSeconds));
    afo::host::write_recording(temp("in.bin"), *recording_);
    afo::host::write_outputs(temp("expected.bin"), recording_->outputs);
  }
  static void TearDownTestSuite() {
    delete recording_;
    recording_ = nullptr;
  }
  static ReplayOutputs host_replay() {
    const std::string out = temp("host_out.bin");
    const int rc = afo::pil_test::run_command(std::string(AFO_PIL_HOST_REPLAY) + " " + temp("in.bin") + " " + out);
    EXPECT_EQ(rc, 0);
    return afo::host::read_outputs(out);
  }
  static IsrRecording* recording_;
};
IsrRecording* Pil::recording_ = nullptr;

TEST_F(Pil, RecordingCoversTheRunAndRoundTrips) {
  const IsrRecording& r = *recording_;
  ASSERT_EQ(r.inputs.size(), static_cast<size_t>(kSeconds * 10000.0));
  // The run reached the running state with PWM on (not a recording of an idle drive).
  const auto running = std::count_if(r.outputs.begin(), r.outputs.end(), [](const afo::pil::IsrOutput& o) {
    return o.state_id == afo::fw::kStateRunning && o.pwm.enable;
  });
  EXPECT_GT(running, 1000);
  EXPECT_EQ(r.outputs.back().fault, 0);
  const IsrRecording back = afo::host::read_recording(temp("in.bin"));
  ASSERT_EQ(back.inputs.size(), r.inputs.size());
  EXPECT_EQ(back.dlog_prescaler, r.dlog_prescaler);
  EXPECT_EQ(back.config.motor.rs, r.config.motor.rs);
  EXPECT_EQ(back.config.estimator.max_flux_rel, r.config.estimator.max_flux_rel);
  for (size_t k = 0; k < r.inputs.size(); ++k) {
    ASSERT_EQ(std::memcmp(back.inputs[k].adc.current, r.inputs[k].adc.current, sizeof r.inputs[k].adc.current), 0) << k;
    ASSERT_EQ(back.inputs[k].command.speed_ref, r.inputs[k].command.speed_ref) << k;
    ASSERT_EQ(back.inputs[k].command.run, r.inputs[k].command.run) << k;
  }
}

TEST_F(Pil, HostReplayIsBitIdenticalToTheClosedLoop) {
  const ReplayOutputs got = host_replay();
  ASSERT_EQ(got.outputs.size(), recording_->outputs.size());
  EXPECT_TRUE(got.has_trailer);
  size_t mismatches = 0, first = 0;
  for (size_t k = 0; k < got.outputs.size(); ++k)
    if (afo::host::comparable_words(got.outputs[k]) != afo::host::comparable_words(recording_->outputs[k]))
      if (mismatches++ == 0) first = k;
  EXPECT_EQ(mismatches, 0u) << "first mismatch at ISR " << first;
}

TEST_F(Pil, CortexM4ReplayUnderQemuMatchesTheHostBuild) {
  const std::string elf = AFO_PIL_M4_ELF, qemu = AFO_QEMU_ARM;
  if (elf.empty()) GTEST_SKIP() << "arm-none-eabi-g++ not found at configure time: no Cortex-M4F image";
  if (qemu.empty()) GTEST_SKIP() << "qemu-system-arm not found at configure time";
  if (!std::filesystem::exists(elf)) GTEST_SKIP() << "Cortex-M4F image not built: " << elf;
  const ReplayOutputs host = host_replay();
  const std::string out = temp("m4_out.bin");
  const int rc = afo::pil_test::run_command(afo::pil_test::qemu_command(qemu, elf, temp("in.bin"), out));
  ASSERT_EQ(rc, 0) << "QEMU run failed (exit " << rc << "), log in " << out << ".log";
  const ReplayOutputs m4 = afo::host::read_outputs(out);
  ASSERT_EQ(m4.outputs.size(), host.outputs.size());
  ASSERT_TRUE(m4.has_trailer);

  // Bit-identical throughout: the firmware's float math is +, -, *, /, sqrt (correctly rounded in
  // IEEE single precision on both machines, no contraction: toolchain/arm-none-eabi-gcc.cmake) and
  // its own sin/cos (numeric/scalar.h), no libm. With newlib's sinf/cosf the two builds parted at
  // the first ISR with a moving field angle and, the replay being open loop, never met again.
  const size_t n = host.outputs.size();
  size_t identical = 0, first = n;
  for (size_t k = 0; k < n; ++k) {
    if (afo::host::comparable_words(host.outputs[k]) == afo::host::comparable_words(m4.outputs[k])) ++identical;
    else if (first == n) first = k;
  }
  std::printf("Cortex-M4F (QEMU) vs host, float build: %zu of %zu ISRs bit-identical\n", identical, n);
  RecordProperty("bit_identical_isrs", std::to_string(identical));
  EXPECT_EQ(first, n) << "first differing ISR " << first;
  if (first < n)
    for (int j = 0; j < afo::pil::kStateFloats; ++j)
      if (host.outputs[first].state[j] != m4.outputs[first].state[j])
        std::printf("  at ISR %zu: %s %.9g (host) vs %.9g (M4)\n", first, afo::pil::state_name(j),
                    host.outputs[first].state[j], m4.outputs[first].state[j]);
}

// The same on a paper scenario with everything the default run leaves out: the switching
// inverter's dead-time compensation, stator-resistance adaptation (on from 0.5 s) and a speed
// reversal through zero (at 3 s), for both builds.
TEST(PilPaperScenario, CortexM4ReplaysOfFig12AreBitIdentical) {
  const std::string qemu = AFO_QEMU_ARM;
  if (qemu.empty()) GTEST_SKIP() << "qemu-system-arm not found at configure time";
  const std::string scenario = afo::test::source_path("scenarios/paper_fig12_reversal_3.toml");
  const std::string dir = afo::test::scratch_dir("afo_pil_");
  struct Build { const char* name; std::string elf; bool fixed; };
  const Build builds[] = {{"float", AFO_PIL_M4_ELF, false}, {"Q24", AFO_PIL_M4_FIXED_ELF, true}};
  for (const Build& b : builds) {
    if (b.elf.empty() || !std::filesystem::exists(b.elf)) GTEST_SKIP() << "Cortex-M4F image not built: " << b.elf;
    const double seconds = 3.5;
    const IsrRecording rec = b.fixed ? afo::pil_test::record_scenario<afo::host::FixedHilSimulation>(scenario, seconds)
                                     : afo::pil_test::record_scenario(scenario, seconds);
    const auto running = std::count_if(rec.outputs.begin(), rec.outputs.end(),
                                         [](const afo::pil::IsrOutput& o) { return o.state_id == afo::fw::kStateRunning; });
    ASSERT_GT(running, 25000) << b.name << ": the recording must reach the reversal running";
    ASSERT_EQ(rec.outputs.back().fault, 0) << b.name;
    const std::string in = dir + "/in_" + b.name + ".bin", out = dir + "/out_" + b.name + ".bin";
    afo::host::write_recording(in, rec);
    ASSERT_EQ(afo::pil_test::run_command(afo::pil_test::qemu_command(qemu, b.elf, in, out)), 0) << b.name;
    const ReplayOutputs m4 = afo::host::read_outputs(out);
    ASSERT_EQ(m4.outputs.size(), rec.outputs.size()) << b.name;
    size_t differ = 0, first = rec.outputs.size();
    for (size_t k = 0; k < rec.outputs.size(); ++k)
      if (afo::host::comparable_words(m4.outputs[k]) != afo::host::comparable_words(rec.outputs[k]))
        if (differ++ == 0) first = k;
    std::printf("Cortex-M4F (QEMU) vs host closed loop, fig12 %.1f s, %s build: %zu of %zu ISRs differ\n", seconds, b.name,
                differ, rec.outputs.size());
    EXPECT_EQ(differ, 0u) << b.name << ": first differing ISR " << first;
  }
}

// The ISR deadline on target (firmware/isr.h): the image's HAL clock is the board's CMSDK APB
// timer 0 (25 MHz). Under -icount shift=10 one instruction takes 1.024 us of virtual time, so a
// 100 us budget (the PWM period) is about 98 instructions: the first ISR overruns it and trips.
// With a budget of 1 s nothing trips, and the firmware's own measurement of each ISR agrees with
// the replay's SysTick measurement around the call (two timers, the same 25 MHz clock).
TEST_F(Pil, CortexM4IsrDeadlineUsesTheBoardTimer) {
  const std::string elf = AFO_PIL_M4_ELF, qemu = AFO_QEMU_ARM;
  if (elf.empty()) GTEST_SKIP() << "arm-none-eabi-g++ not found at configure time: no Cortex-M4F image";
  if (qemu.empty()) GTEST_SKIP() << "qemu-system-arm not found at configure time";
  if (!std::filesystem::exists(elf)) GTEST_SKIP() << "Cortex-M4F image not built: " << elf;
  IsrRecording shortened = *recording_;
  shortened.inputs.resize(400);
  afo::host::write_recording(temp("in_short.bin"), shortened);

  const std::string tripped = temp("m4_deadline_100us.bin");
  ASSERT_EQ(afo::pil_test::run_command(afo::pil_test::qemu_command(qemu, elf, temp("in_short.bin"), tripped, "100")), 0);
  const ReplayOutputs t = afo::host::read_outputs(tripped);
  ASSERT_EQ(t.outputs.size(), 400u);
  const afo::pil::IsrOutput& first = t.outputs[0];
  EXPECT_EQ(first.fault, afo::fw::kFaultIsrOverrun);
  EXPECT_FALSE(first.pwm.enable);
  EXPECT_GT(first.overrun_ticks, 2500u) << "latched duration above the 100 us budget at 25 MHz";
  EXPECT_LE(first.overrun_ticks, first.cost_ticks) << "measured inside the call the replay timed";
  std::printf("100 us budget: trip at ISR 0, latched %u ticks (%.1f us virtual), replay's SysTick %u ticks\n",
              first.overrun_ticks, first.overrun_ticks / 25.0, first.cost_ticks);
  for (const afo::pil::IsrOutput& o : t.outputs) {
    ASSERT_EQ(o.fault, afo::fw::kFaultIsrOverrun) << "latched";
    ASSERT_FALSE(o.pwm.enable);
    ASSERT_EQ(o.overrun_ticks, first.overrun_ticks) << "the duration stays latched";
  }

  const std::string free_run = temp("m4_deadline_1s.bin");
  ASSERT_EQ(afo::pil_test::run_command(afo::pil_test::qemu_command(qemu, elf, temp("in_short.bin"), free_run, "1000000")), 0);
  const ReplayOutputs f = afo::host::read_outputs(free_run);
  ASSERT_EQ(f.outputs.size(), 400u);
  double worst_ratio = 1.0, best_ratio = 0.0;
  uint32_t most_missed = 0u;
  for (size_t k = 0; k < f.outputs.size(); ++k) {
    const afo::pil::IsrOutput& o = f.outputs[k];
    ASSERT_EQ(o.fault, 0) << k;
    ASSERT_EQ(o.overrun_ticks, 0u) << k;
    ASSERT_GT(o.isr_ticks, 0u) << k;
    ASSERT_LE(o.isr_ticks, o.cost_ticks) << k;
    const double r = static_cast<double>(o.isr_ticks) / o.cost_ticks;
    worst_ratio = std::min(worst_ratio, r);
    best_ratio = std::max(best_ratio, r);
    most_missed = std::max(most_missed, o.cost_ticks - o.isr_ticks);
  }
  const double per_instruction =
      (static_cast<double>(f.calibration_loop) - f.calibration_empty) / afo::pil_test::kCalibrationInstructions;
  const double missed_instructions = most_missed / per_instruction;
  std::printf("1 s budget: no trip; firmware / replay measurement %.3f .. %.3f; at most %u ticks (%.0f instructions) "
              "of a call outside the firmware's measurement\n", worst_ratio, best_ratio, most_missed, missed_instructions);
  // What the firmware's clock does not see is the call and the reads around the step: a fixed
  // number of instructions whatever the step costs (a ratio would fail for a short ISR).
  EXPECT_LT(missed_instructions, 80.0) << "the firmware's clock measures the ISR up to its entry and exit";
  EXPECT_GT(best_ratio, 0.9) << "the firmware's clock measures (most of) a long ISR";
}

// The firmware in Q24 fixed point (AFO_SCALAR=fixed): integer arithmetic only inside the ISR
// math, so the host replay and the Cortex-M4F image must agree bit for bit over the whole run.
class PilFixed : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    recording_ = new IsrRecording(afo::pil_test::record_scenario<afo::host::FixedHilSimulation>(
        afo::test::source_path("scenarios/default.toml"), kSeconds));
    afo::host::write_recording(temp("in_fixed.bin"), *recording_);
  }
  static void TearDownTestSuite() {
    delete recording_;
    recording_ = nullptr;
  }
  static size_t mismatches(const ReplayOutputs& got, const std::vector<afo::pil::IsrOutput>& want, size_t& first) {
    size_t m = 0;
    first = want.size();
    for (size_t k = 0; k < want.size() && k < got.outputs.size(); ++k)
      if (afo::host::comparable_words(got.outputs[k]) != afo::host::comparable_words(want[k]))
        if (m++ == 0) first = k;
    return m;
  }
  static IsrRecording* recording_;
};
IsrRecording* PilFixed::recording_ = nullptr;

TEST_F(PilFixed, HostReplayIsBitIdenticalToTheClosedLoop) {
  const std::string out = temp("host_fixed_out.bin");
  ASSERT_EQ(afo::pil_test::run_command(std::string(AFO_PIL_HOST_REPLAY_FIXED) + " " + temp("in_fixed.bin") + " " + out), 0);
  const ReplayOutputs got = afo::host::read_outputs(out);
  ASSERT_EQ(got.outputs.size(), recording_->outputs.size());
  size_t first = 0;
  EXPECT_EQ(mismatches(got, recording_->outputs, first), 0u) << "first mismatch at ISR " << first;
}

TEST_F(PilFixed, CortexM4ReplayUnderQemuIsBitIdentical) {
  const std::string elf = AFO_PIL_M4_FIXED_ELF, qemu = AFO_QEMU_ARM;
  if (elf.empty()) GTEST_SKIP() << "arm-none-eabi-g++ not found at configure time: no Cortex-M4F image";
  if (qemu.empty()) GTEST_SKIP() << "qemu-system-arm not found at configure time";
  if (!std::filesystem::exists(elf)) GTEST_SKIP() << "Cortex-M4F image not built: " << elf;
  const std::string out = temp("m4_fixed_out.bin");
  const int rc = afo::pil_test::run_command(afo::pil_test::qemu_command(qemu, elf, temp("in_fixed.bin"), out));
  ASSERT_EQ(rc, 0) << "QEMU run failed (exit " << rc << "), log in " << out << ".log";
  const ReplayOutputs m4 = afo::host::read_outputs(out);
  ASSERT_EQ(m4.outputs.size(), recording_->outputs.size());
  size_t first = 0;
  const size_t m = mismatches(m4, recording_->outputs, first);
  std::printf("Cortex-M4F (QEMU), Q24 build, vs the host closed loop: %zu of %zu ISRs differ\n", m, m4.outputs.size());
  EXPECT_EQ(m, 0u) << "first mismatch at ISR " << first;
}

}  // namespace
