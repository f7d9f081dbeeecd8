// The ISR returns within its instruction budget for any input, on the Cortex-M4F under QEMU
// (-icount: deterministic instruction counts), for the float and the Q24 image: recordings of
// hostile inputs (tests/faults/hostile_inputs.h) are replayed by the target image, which must
// produce the host replay's outputs bit for bit, and its cost per ISR is checked.
//
// A replay is one power-up, so each recording starts with the recorded inputs of a closed-loop
// run up to a state (Idle, Calibrating, Magnetising, Running early and late), then feeds the
// hostile inputs, each followed by the next recorded input. The host replays the same drive first
// and orders them: those that leave the drive in that state come first (measured in it), then the
// first that trips or changes the state (measured in it), then the rest (measured in Fault).
// Budget: the build's most expensive ISR over the normal recordings (both speed-loop build levels,
// Figs. 12 and 15) plus 5 %, and for the float image also the 2000 instructions of a sensorless
// step (docs/architecture.md; the Q24 image does not meet it in normal operation either). The
// all-mode, every-state matrix with a step counter is tests/faults/test_isr_any_input.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../common/scratch_dir.h"
#include "../faults/hostile_inputs.h"
#include "firmware/isr.h"
#include "pil_util.h"

namespace {

using afo::host::IsrRecording;
using afo::pil::IsrInput;

std::string temp(const std::string& name) { return afo::test::scratch_file("afo_pil_hostile_", name); }

// The replay's HAL on the host, as on target (hal_cortex_m/replay.h): one input per ISR, no clock.
class InputHal {
 public:
  explicit InputHal(const IsrInput& in) : in_(in) {}
  afo::hal::AdcFrame read_adc() { return in_.adc; }
  uint32_t read_encoder() { return in_.encoder; }
  void write_pwm(const afo::hal::PwmCommand&) {}
  void dlog(const afo::hal::DlogRecord&) {}
  uint16_t pwm_period_counts() const { return 5000; }
  uint32_t timer_ticks() { return 0u; }

 private:
  const IsrInput& in_;
};

template <typename T>
void isr(afo::fw::Drive<T>& d, const IsrInput& in) {
  InputHal hal(in);
  d.on_pwm_interrupt(hal, in.command);
}

struct HostileRecording {
  IsrRecording rec;
  std::string start;           // the state the hostile inputs start in
  size_t first_hostile = 0;    // index of the first hostile ISR
  size_t in_start_state = 0;   // hostile inputs measured in that state
};

// The recorded run up to `start_index`, then the hostile inputs in the order described above.
template <typename T>
HostileRecording hostile_recording(const IsrRecording& normal, size_t start_index) {
  afo::fw::DriveConfig cfg = normal.config;
  cfg.protection.isr_budget = 0.0f;  // as the target replay without a budget argument
  afo::fw::Drive<T> drive(afo::fw::make_drive_params<T>(cfg), static_cast<int16_t>(normal.dlog_prescaler));
  HostileRecording h;
  h.rec.config = normal.config;
  h.rec.dlog_prescaler = normal.dlog_prescaler;
  for (size_t k = 0; k < start_index; ++k) {
    isr(drive, normal.inputs[k]);
    h.rec.inputs.push_back(normal.inputs[k]);
  }
  const int state = drive.state().id;
  static const char* const names[] = {"Idle", "Calibrating", "Magnetising", "Running", "Fault"};
  h.start = std::string(names[state]) + " at ISR " + std::to_string(start_index);
  h.first_hostile = h.rec.inputs.size();
  // In Idle the run command stays off (else every input would start the calibration).
  IsrInput next = normal.inputs[start_index];
  if (state == afo::fw::kStateIdle) next.command.run = false;
  std::vector<IsrInput> deferred;
  for (const auto& [name, in] : afo::test::hostile_inputs(next, afo::fw::make_drive_params<T>(cfg).adc_max)) {
    afo::fw::Drive<T> trial = drive;
    isr(trial, in);
    isr(trial, next);
    if (trial.state().id == state) {
      drive = trial;
      h.rec.inputs.push_back(in);
      h.rec.inputs.push_back(next);
      ++h.in_start_state;
    } else {
      deferred.push_back(in);
    }
  }
  if (!deferred.empty()) ++h.in_start_state;  // the first deferred one runs in the start state too
  for (const IsrInput& in : deferred) {
    h.rec.inputs.push_back(in);
    h.rec.inputs.push_back(next);
  }
  return h;
}

struct Cost {
  double worst = 0.0;
  size_t worst_index = 0;
};

// Runs `rec` on the image; checks it against the host replay; returns the cost of ISRs >= from.
Cost run_on_target(const std::string& qemu, const std::string& elf, const std::string& host_replay,
                   const IsrRecording& rec, const std::string& tag, size_t from) {
  const std::string in = temp(tag + "_in.bin"), out = temp(tag + "_m4.bin"), host = temp(tag + "_host.bin");
  afo::host::write_recording(in, rec);
  EXPECT_EQ(afo::pil_test::run_command(host_replay + " " + in + " " + host), 0) << tag;
  EXPECT_EQ(afo::pil_test::run_command(afo::pil_test::qemu_command(qemu, elf, in, out)), 0) << tag << ": QEMU log " << out << ".log";
  const afo::host::ReplayOutputs m4 = afo::host::read_outputs(out);
  const afo::host::ReplayOutputs h = afo::host::read_outputs(host);
  Cost c;
  EXPECT_EQ(m4.outputs.size(), rec.inputs.size()) << tag;
  EXPECT_TRUE(m4.has_trailer) << tag;
  if (m4.outputs.size() != rec.inputs.size() || h.outputs.size() != rec.inputs.size()) return c;
  size_t differ = 0;
  for (size_t k = 0; k < m4.outputs.size(); ++k) {
    if (afo::host::comparable_words(m4.outputs[k]) != afo::host::comparable_words(h.outputs[k])) ++differ;
    if (k < from) continue;
    const double i = afo::pil_test::instructions(m4.outputs[k].cost_ticks, m4);
    if (i > c.worst) {
      c.worst = i;
      c.worst_index = k;
    }
  }
  EXPECT_EQ(differ, 0u) << tag << ": the image must compute what the host replay computes";
  return c;
}

struct ImageBuild {
  const char* name;
  std::string elf;
  std::string host_replay;
  bool fixed;
};

void check_build(const ImageBuild& b) {
  const std::string qemu = AFO_QEMU_ARM;
  if (qemu.empty()) GTEST_SKIP() << "qemu-system-arm not found at configure time";
  if (b.elf.empty() || !std::filesystem::exists(b.elf)) GTEST_SKIP() << "Cortex-M4F image not built: " << b.elf;
  // The normal runs (as tests/faults/test_isr_any_input.cpp): both speed-loop build levels, and
  // the two heaviest paper scenarios.
  struct Run {
    std::string scenario;
    double seconds;
    bool hostile_from_every_state;
    IsrRecording rec;
    Cost normal;
  };
  std::vector<Run> runs = {{"default.toml", 0.8, true, {}, {}},
                           {"sensored_steps.toml", 0.8, true, {}, {}},
                           {"paper_fig12_reversal_3.toml", 3.5, false, {}, {}},
                           {"paper_fig15_reversal_250_fw.toml", 3.5, false, {}, {}}};
  double normal_worst = 0.0;
  for (Run& run : runs) {
    const std::string path = std::string(AFO_SOURCE_DIR) + "/scenarios/" + run.scenario;
    run.rec = b.fixed ? afo::pil_test::record_scenario<afo::host::FixedHilSimulation>(path, run.seconds)
                      : afo::pil_test::record_scenario(path, run.seconds);
    run.normal = run_on_target(qemu, b.elf, b.host_replay, run.rec, std::string(b.name) + "_normal_" + run.scenario, 0);
    std::printf("%s image, %s: normal run's worst ISR %.0f instructions (ISR %zu)\n", b.name, run.scenario.c_str(),
                run.normal.worst, run.normal.worst_index);
    normal_worst = std::max(normal_worst, run.normal.worst);
  }
  const double budget = 1.05 * normal_worst;
  for (const Run& run : runs) {
    // The first ISR in Idle and Calibrating, the start of magnetising, early and late running; for
    // the paper scenarios the ISR before their most expensive one.
    const size_t n = run.rec.outputs.size();
    std::vector<size_t> starts;
    if (run.hostile_from_every_state) {
      starts = {0, 1};
      for (int want : {afo::fw::kStateMagnetising, afo::fw::kStateRunning}) {
        for (size_t k = 0; k + 1 < n; ++k)
          if (run.rec.outputs[k].state_id == want) {
            starts.push_back(k + 1);
            break;
          }
      }
      starts.push_back(n - 200);
    } else {
      starts = {run.normal.worst_index};
    }
    for (size_t start : starts) {
      const HostileRecording h = b.fixed ? hostile_recording<afo::num::Fixed<24>>(run.rec, start)
                                         : hostile_recording<float>(run.rec, start);
      const std::string tag = std::string(b.name) + "_" + run.scenario + "_" + std::to_string(start);
      const Cost c = run_on_target(qemu, b.elf, b.host_replay, h.rec, tag, h.first_hostile);
      std::printf("%s image, %s, from %s: %zu hostile ISRs (%zu in that state), worst %.0f instructions (budget %.0f%s)\n",
                  b.name, run.scenario.c_str(), h.start.c_str(), (h.rec.inputs.size() - h.first_hostile) / 2,
                  h.in_start_state, c.worst, budget, b.fixed ? "" : ", and 2000");
      EXPECT_LE(c.worst, budget) << tag << ", ISR " << c.worst_index;
      if (!b.fixed) {
        EXPECT_LE(c.worst, 2000.0) << tag << ", ISR " << c.worst_index;
      }
    }
  }
}

TEST(PilHostileInputs, FloatImageWithinItsBudget) {
  check_build({"float", AFO_PIL_M4_ELF, AFO_PIL_HOST_REPLAY, false});
}

TEST(PilHostileInputs, Q24ImageWithinItsBudget) {
  check_build({"Q24", AFO_PIL_M4_FIXED_ELF, AFO_PIL_HOST_REPLAY_FIXED, true});
}

}  // namespace
