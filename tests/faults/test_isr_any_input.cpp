// The ISR returns within its budget for any input (docs/reliability.md, "Any input"): NaN,
// infinities, denormals and extreme values in every field of the command, the ADC frame and the
// encoder count, in every state of the drive, for the float and the Q24 firmware.
//
// The measure is deterministic: the firmware runs on Counted<B> (counted_scalar.h), which counts
// every scalar operation of the ISR (Drive<T>::on_pwm_interrupt, DLOG record included). A
// closed-loop run is recorded ISR by ISR (the PIL recording of hal_host/isr_recorder.h) and
// replayed into the counted drive, which must reproduce the recorded outputs bit for bit. The
// budget is one figure per build: the most expensive ISR of the normal runs of every mode and of
// the two heaviest paper scenarios (modes() below), plus 5 %. From copies of the drive in each
// state, every hostile input is fed to one ISR, followed by four recorded ones (a corrupted value
// may stay in the state), and a seeded stream of 200 random hostile ISRs follows; every ISR must
// stay within the budget, and a count of 20 budgets aborts the ISR (a loop that does not end fails
// here instead of hanging). The Cortex-M4F under QEMU runs the same kind of recording in
// tests/pil (PilHostileInputs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <tuple>
#include <random>
#include <string>
#include <vector>

#include "counted_scalar.h"
#include "hostile_inputs.h"
#include "firmware/isr.h"
#include "hal_host/isr_recorder.h"
#include "hal_host/scenario.h"

namespace {

using afo::fw::DriveCommand;
using afo::hal::AdcFrame;
using afo::pil::IsrInput;
using afo::test::hostile_inputs;
using afo::test::random_hostile;
using afo::test::Counted;
using afo::test::OpCounter;

// The HAL of a replayed ISR: one input, the output kept. Its clock does not move (the deadline
// is the ISR glue's own test, test_isr_deadline).
class InputHal {
 public:
  explicit InputHal(const IsrInput& in) : in_(in) {}
  AdcFrame read_adc() { return in_.adc; }
  uint32_t read_encoder() { return in_.encoder; }
  void write_pwm(const afo::hal::PwmCommand& c) { pwm = c; }
  void dlog(const afo::hal::DlogRecord&) {}
  uint16_t pwm_period_counts() const { return 5000; }
  uint32_t timer_ticks() { return 0u; }
  afo::hal::PwmCommand pwm{};

 private:
  const IsrInput& in_;
};

template <typename C>
struct IsrCost {
  uint64_t ops = 0;
  afo::hal::PwmCommand pwm{};
};

template <typename C>
IsrCost<C> run_isr(afo::fw::Drive<C>& drive, const IsrInput& in) {
  InputHal hal(in);
  OpCounter::count = 0;
  drive.on_pwm_interrupt(hal, in.command);
  IsrCost<C> c;
  c.ops = OpCounter::count;
  c.pwm = hal.pwm;
  return c;
}

const char* state_name(int id) {
  static const char* const names[] = {"Idle", "Calibrating", "Magnetising", "Running", "Fault"};
  return id >= 0 && id < 5 ? names[id] : "?";
}

template <typename B, class Sim>
struct Build {
  using Base = B;
  using Simulation = Sim;
};
using FloatBuild = Build<float, afo::host::HilSimulation>;
using FixedBuild = Build<afo::num::Fixed<24>, afo::host::FixedHilSimulation>;

struct Mode {
  const char* scenario;
  int mode;        // -1: the scenario's
  double seconds;
};
constexpr double kSeconds = 0.8;  // calibration, magnetising, running, the speed step at 0.5 s
// The normal runs that set the budget: the four build levels (sensorless, sensored, V/f on the
// sensorless run's inputs, current control on the sensored run's) and the two heaviest paper
// scenarios (switching inverter with dead-time compensation, Rs adaptation from 0.5 s and the
// reversal through zero at 3 s; field weakening at 250 rad/s).
const std::vector<Mode>& modes() {
  static const std::vector<Mode> m = {{"default.toml", -1, kSeconds},
                                      {"sensored_steps.toml", -1, kSeconds},
                                      {"default.toml", afo::fw::kModeVoltsPerHertz, kSeconds},
                                      {"sensored_steps.toml", afo::fw::kModeCurrent, kSeconds},
                                      {"paper_fig12_reversal_3.toml", -1, 3.5},
                                      {"paper_fig15_reversal_250_fw.toml", -1, 3.5}};
  return m;
}

template <class BuildT>
class IsrAnyInput : public testing::Test {
 protected:
  using C = Counted<typename BuildT::Base>;
  using Drive = afo::fw::Drive<C>;

  // A drive in a given state, and the recorded inputs that follow it.
  struct Start {
    std::string what;
    Drive drive;
    size_t next;  // index of the recorded input after the captured state
  };

  // Records `seconds` of the scenario's closed loop, replays it into the counted drive (which must
  // match it bit for bit), and captures the drive in every state.
  void record_and_replay(const std::string& scenario, double seconds, int mode_override) {
    // The closed-loop recordings, made once per process (the budget and the cases share them).
    static std::map<std::tuple<std::string, int, double>, afo::host::IsrRecording> recordings;
    const auto key = std::make_tuple(scenario, mode_override, seconds);
    if (!recordings.count(key)) {
      auto sc = afo::host::load_scenario(std::string(AFO_SOURCE_DIR) + "/scenarios/" + scenario);
      if (mode_override >= 0) sc.drive.mode = static_cast<int16_t>(mode_override);
      typename BuildT::Simulation sim(sc);
      recordings[key] =
          afo::host::record_isrs(sim, static_cast<uint64_t>(std::llround(seconds * sc.drive.board.pwm_frequency)));
    }
    rec_ = recordings[key];
    params_ = afo::fw::make_drive_params<C>(rec_.config);
    Drive drive(params_, static_cast<int16_t>(rec_.dlog_prescaler));
    starts_.clear();
    normal_max_ = 0;
    size_t mismatches = 0;
    int last_captured = -1;
    for (size_t k = 0; k < rec_.inputs.size(); ++k) {
      const int id = drive.state().id;
      // The first ISR in each state, and a second one well inside it.
      if (id != last_captured || (id == afo::fw::kStateRunning && k == rec_.inputs.size() / 2)) {
        starts_.push_back({std::string(state_name(id)) + " at ISR " + std::to_string(k), drive, k});
        last_captured = id;
      }
      const Drive before = drive;
      const IsrCost<C> c = run_isr(drive, rec_.inputs[k]);
      if (c.ops > normal_max_) {
        normal_max_ = c.ops;
        worst_start_.reset(new Start{"Running before the run's most expensive ISR, " + std::to_string(k), before, k});
      }
      const auto out = afo::pil::make_output(drive.state(), c.pwm);
      if (afo::host::comparable_words(out) != afo::host::comparable_words(rec_.outputs[k])) ++mismatches;
    }
    ASSERT_EQ(mismatches, 0u) << "the counted firmware must compute exactly what the firmware computes";
    if (worst_start_) starts_.push_back(*worst_start_);
    // Idle after a stop (calibrated) and Fault, from the running drive at the end.
    Drive stopped = drive;
    IsrInput stop = rec_.inputs.back();
    stop.command.run = false;
    run_isr(stopped, stop);
    ASSERT_EQ(stopped.state().id, afo::fw::kStateIdle);
    starts_.push_back({"Idle after a stop", stopped, rec_.inputs.size() - 1});
    Drive faulted = drive;
    IsrInput bad = rec_.inputs.back();
    bad.command.speed_ref = std::numeric_limits<float>::quiet_NaN();
    run_isr(faulted, bad);
    ASSERT_EQ(faulted.state().id, afo::fw::kStateFault);
    starts_.push_back({"Fault", faulted, rec_.inputs.size() - 1});
  }

  // The most expensive normal ISR of this build over the four modes' runs, plus 5 %.
  static uint64_t product_budget() {
    static uint64_t budget = 0;
    if (budget == 0) {
      IsrAnyInput probe;
      uint64_t worst = 0;
      for (const Mode& m : modes()) {
        probe.record_and_replay(m.scenario, m.seconds, m.mode);
        worst = std::max(worst, probe.normal_max_);
      }
      budget = worst + worst / 20;
    }
    return budget;
  }
  void prepare(const std::string& scenario, double seconds, int mode_override = -1) {
    record_and_replay(scenario, seconds, mode_override);
    budget_ = product_budget();
  }
  void TestBody() override {}

  // Feeds `first` and then `follow` recorded ISRs from `start`; returns the largest count.
  uint64_t run_from(const Start& start, const IsrInput& first, int follow, std::string& failure) {
    Drive d = start.drive;
    uint64_t worst = 0;
    OpCounter::limit = 20 * budget_;
    try {
      for (int j = 0; j <= follow; ++j) {
        const IsrInput& in = j == 0 ? first : rec_.inputs[std::min(start.next + j, rec_.inputs.size() - 1)];
        const IsrCost<C> c = run_isr(d, in);
        worst = std::max(worst, c.ops);
        for (int k = 0; k < 3; ++k)
          if (c.pwm.compare[k] > rec_.config.board.pwm_period_counts) failure = "compare value beyond the period";
        if (!c.pwm.enable)
          for (int k = 0; k < 3; ++k)
            if (c.pwm.compare[k] != rec_.config.board.pwm_period_counts / 2) failure = "PWM off without 50 % compares";
      }
    } catch (const afo::test::OpLimitExceeded& e) {
      failure = e.what();
      worst = OpCounter::limit;
    }
    OpCounter::limit = std::numeric_limits<uint64_t>::max();
    return worst;
  }

  void check_every_state(const char* scenario) {
    size_t cases = 0;
    uint64_t worst = 0;
    std::string worst_case;
    std::vector<std::string> states_seen;
    for (const Start& start : starts_) {
      states_seen.push_back(start.what);
      // In Idle the run command stays off (else every input would start the calibration).
      IsrInput base = rec_.inputs[start.next];
      if (start.drive.state().id == afo::fw::kStateIdle) base.command.run = false;
      for (const auto& [name, in] : hostile_inputs(base, params_.adc_max)) {
        std::string failure;
        const uint64_t ops = run_from(start, in, 4, failure);
        ++cases;
        if (ops > worst) {
          worst = ops;
          worst_case = start.what + ", " + name;
        }
        EXPECT_TRUE(failure.empty()) << scenario << ", " << start.what << ", " << name << ": " << failure;
        EXPECT_LE(ops, budget_) << scenario << ", " << start.what << ", " << name;
      }
      // A stream of random hostile inputs.
      std::mt19937 rng(12345);
      Drive d = start.drive;
      OpCounter::limit = 20 * budget_;
      for (int j = 0; j < 200; ++j) {
        const IsrInput in = random_hostile(rec_.inputs[std::min(start.next + j, rec_.inputs.size() - 1)], params_.adc_max, rng);
        uint64_t ops = 0;
        try {
          ops = run_isr(d, in).ops;
        } catch (const afo::test::OpLimitExceeded& e) {
          ADD_FAILURE() << scenario << ", " << start.what << ", random hostile ISR " << j << ": " << e.what();
          break;
        }
        ++cases;
        EXPECT_LE(ops, budget_) << scenario << ", " << start.what << ", random hostile ISR " << j;
        if (ops > worst) {
          worst = ops;
          worst_case = start.what + ", random hostile ISR " + std::to_string(j);
        }
      }
      OpCounter::limit = std::numeric_limits<uint64_t>::max();
    }
    std::printf("%s: %zu hostile ISR sequences from %zu states; worst %llu operations (%s), this run's normal worst %llu, "
                "budget %llu (the build's most expensive normal ISR + 5 %%)\n",
                scenario, cases, starts_.size(), static_cast<unsigned long long>(worst), worst_case.c_str(),
                static_cast<unsigned long long>(normal_max_), static_cast<unsigned long long>(budget_));
    // Every state of the state machine was a starting point.
    for (const char* s : {"Idle", "Calibrating", "Magnetising", "Running", "Fault"})
      EXPECT_TRUE(std::any_of(states_seen.begin(), states_seen.end(), [&](const std::string& w) { return w.rfind(s, 0) == 0; }))
          << scenario << ": no start in state " << s;
  }

  afo::host::IsrRecording rec_;
  afo::fw::DriveParams<C> params_;
  std::vector<Start> starts_;
  std::unique_ptr<Start> worst_start_;
  uint64_t normal_max_ = 0, budget_ = 0;
};

using Builds = testing::Types<FloatBuild, FixedBuild>;
class BuildName {
 public:
  template <typename S>
  static std::string GetName(int) {
    return std::is_same_v<S, FloatBuild> ? "Float" : "Q24";
  }
};
TYPED_TEST_SUITE(IsrAnyInput, Builds, BuildName);

// One test per build (the budget comes from six closed-loop recordings, two of them with the
// switching inverter: computed once): sensorless, sensored, V/f (the angle integrated from the
// command: a NaN or 1e30 speed command once made wrap_pi loop for ever), current control, and the
// heaviest ISRs of the product, late in Fig. 12 (dead-time compensation, Rs adaptation, after the
// reversal).
TYPED_TEST(IsrAnyInput, EveryModeEveryStateEveryField) {
  const struct {
    const char* scenario;
    int mode;
    double seconds;
    const char* what;
  } cases[] = {{"default.toml", -1, kSeconds, "default.toml (sensorless)"},
               {"sensored_steps.toml", -1, kSeconds, "sensored_steps.toml (sensored)"},
               {"default.toml", afo::fw::kModeVoltsPerHertz, kSeconds, "default.toml in V/f mode"},
               {"sensored_steps.toml", afo::fw::kModeCurrent, kSeconds, "sensored_steps.toml in current mode"},
               {"paper_fig12_reversal_3.toml", -1, 3.5, "paper_fig12_reversal_3.toml"}};
  for (const auto& c : cases) {
    this->prepare(c.scenario, c.seconds, c.mode);
    if (this->HasFatalFailure()) return;
    this->check_every_state(c.what);
  }
}

}  // namespace
