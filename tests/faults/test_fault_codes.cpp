// One test per fault code of firmware/faults.h, at the level of the public ISR step
// (afo::fw::drive_step), for the float and the Q24 firmware. The drive is taken from a closed-loop
// run of scenarios/default.toml, running at 100 rad/s with the rated load (t = 2 s); every case
// copies that state, feeds one ISR the smallest input that must trip the code under test (an ADC
// frame, a command, or the estimator state the guard reads) and the nearest one that must not,
// and checks: the code, the Fault state, PWM off with 50 % compare values in the same ISR, the
// voltage expectation cleared, and the trip snapshot ending with the tripping sample.
// The closed-loop injections of the same faults (where the physics matters) are in
// test_faults.cpp, the ISR deadline (code 15, in the ISR glue) in test_isr_deadline.cpp.
// tools/mutation/mutate.py removes each detection in turn and shows these tests fail.
#include "numeric/fixed.h"  // before the firmware headers: see hal_host/hil_simulation.h

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "control/transforms.h"
#include "firmware/drive.h"
#include "firmware/faults.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

namespace {

using afo::fw::DriveCommand;
using afo::fw::DriveParams;
using afo::fw::DriveState;
using afo::fw::FaultCode;
using afo::hal::AdcFrame;
using afo::hal::PwmCommand;

template <class Sim>
struct ScalarOf;
template <typename T>
struct ScalarOf<afo::host::BasicHilSimulation<T>> {
  using type = T;
};

// The smallest estimator-scalar value whose conversion to the control scalar is above x, and the
// largest whose conversion is not (the boundary of a rule that compares converted values).
inline float above(float x) { return std::nextafter(x, std::numeric_limits<float>::infinity()); }
inline float below(float x) { return std::nextafter(x, -std::numeric_limits<float>::infinity()); }
template <int QE, int Q>
afo::num::Fixed<QE> above_as(afo::num::Fixed<Q> x) {
  return afo::num::Fixed<QE>::from_raw((x.raw() + 1) * (1 << (QE - Q)));  // converts (truncating) to x + 1 LSB
}
template <int QE, int Q>
afo::num::Fixed<QE> equal_as(afo::num::Fixed<Q> x) {
  return afo::num::Fixed<QE>::from_raw(x.raw() * (1 << (QE - Q)));
}
inline float above_as_estimator(float x) { return above(x); }
inline float equal_as_estimator(float x) { return x; }
template <int Q>
afo::num::Fixed<afo::fw::kEstimatorQ> above_as_estimator(afo::num::Fixed<Q> x) {
  return above_as<afo::fw::kEstimatorQ>(x);
}
template <int Q>
afo::num::Fixed<afo::fw::kEstimatorQ> equal_as_estimator(afo::num::Fixed<Q> x) {
  return equal_as<afo::fw::kEstimatorQ>(x);
}
inline float one_lsb_below(float x) { return below(x); }
template <int Q>
afo::num::Fixed<Q> one_lsb_below(afo::num::Fixed<Q> x) {
  return afo::num::Fixed<Q>::from_raw(x.raw() - 1);
}

// What one ISR produced from a given state.
template <typename T>
struct Step {
  DriveState<T> s;
  PwmCommand pwm{};
};

template <class Sim>
class FaultCodes : public testing::Test {
 protected:
  using T = typename ScalarOf<Sim>::type;
  using TE = typename afo::fw::EstimatorScalar<T>::type;

  struct Captured {
    DriveParams<T> p;
    DriveState<T> running;    // before the ISR at t = 2 s, Running
    DriveState<T> stopped;    // the ISR after `running` with run off: Idle, calibrated
    AdcFrame frame{};         // that ISR's ADC frame
    uint32_t encoder = 0;
    DriveCommand cmd;         // and command
  };

  static void SetUpTestSuite() {
    const auto sc = afo::host::load_scenario(std::string(AFO_SOURCE_DIR) + "/scenarios/default.toml");
    Sim sim(sc);
    while (sim.plant().time() < 2.0 - 0.5 * sim.plant().period()) {
      sim.step();
      sim.hal().advance_plant();
    }
    captured_ = new Captured{sim.drive().params(), sim.drive().state(), sim.drive().state(), sim.hal().read_adc(),
                             sim.hal().read_encoder(), sim.command_at(sim.plant().time())};
    DriveCommand stop = captured_->cmd;
    stop.run = false;
    PwmCommand pwm{};
    afo::fw::drive_step(captured_->p, captured_->stopped, captured_->frame, captured_->encoder, stop, pwm);
  }
  static void TearDownTestSuite() {
    delete captured_;
    captured_ = nullptr;
  }

  const DriveParams<T>& p() const { return captured_->p; }
  const AdcFrame& frame() const { return captured_->frame; }
  const DriveCommand& cmd() const { return captured_->cmd; }
  DriveState<T> running() const { return captured_->running; }
  DriveState<T> stopped() const { return captured_->stopped; }

  static Step<T> step(const DriveParams<T>& p, DriveState<T> s, const AdcFrame& f, const DriveCommand& c) {
    Step<T> r;
    afo::fw::drive_step(p, s, f, captured_->encoder, c, r.pwm);
    r.s = s;
    return r;
  }
  Step<T> step(const DriveState<T>& s, const AdcFrame& f) const { return step(p(), s, f, cmd()); }
  Step<T> step(const DriveState<T>& s) const { return step(p(), s, frame(), cmd()); }

  // The measured phase current of channel k for a code, as the firmware scales it.
  T current_of(const DriveState<T>& s, int k, int32_t code) const {
    return afo::num::times_int(p().current_per_count, code - s.offset[k]) - s.offset_fine[k];
  }
  T vdc_of(int32_t code) const { return afo::num::times_int(p().vdc_per_count, code); }
  // The observer's current prediction set to this ISR's measured current vector: the innovation is
  // then exactly zero, so the adaptation laws leave their integrals where a case puts them.
  DriveState<T> with_zero_innovation(DriveState<T> s) const {
    const Step<T> probe = step(s);
    s.observer.i_hat = afo::num::convert_complex<TE>(probe.s.i_ab);
    return s;
  }

  void expect_trip(const Step<T>& r, FaultCode code, int channel = -1) const {
    EXPECT_EQ(r.s.fault, code);
    EXPECT_EQ(r.s.id, afo::fw::kStateFault);
    EXPECT_FALSE(r.pwm.enable) << "PWM off in the tripping ISR";
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r.pwm.compare[k], p().pwm_period_counts / 2);
    EXPECT_EQ(afo::num::to_float(r.s.v_pending.re), 0.0f);
    EXPECT_EQ(afo::num::to_float(r.s.v_pending.im), 0.0f);
    if (channel >= 0) {
      EXPECT_EQ(r.s.fault_channel, channel);
    }
    // The snapshot ends with the tripping sample (taken at the ISR's entry, in the state before).
    ASSERT_EQ(r.s.snapshot_count, afo::fw::kSnapshotLength);
    const auto& newest = r.s.snapshot[(r.s.snapshot_head + afo::fw::kSnapshotLength - 1) % afo::fw::kSnapshotLength];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(afo::num::to_float(newest.i_phase[k]), afo::num::to_float(r.s.i_phase[k]));
    EXPECT_EQ(afo::num::to_float(newest.vdc), afo::num::to_float(r.s.vdc));
    EXPECT_EQ(newest.state, afo::fw::kStateRunning);
  }
  void expect_running(const Step<T>& r) const {
    EXPECT_EQ(r.s.fault, afo::fw::kFaultNone);
    EXPECT_EQ(r.s.id, afo::fw::kStateRunning);
    EXPECT_TRUE(r.pwm.enable);
  }

  static Captured* captured_;
};
template <class Sim>
typename FaultCodes<Sim>::Captured* FaultCodes<Sim>::captured_ = nullptr;

using Builds = testing::Types<afo::host::HilSimulation, afo::host::FixedHilSimulation>;
class BuildName {
 public:
  template <typename S>
  static std::string GetName(int) {
    return std::is_same_v<S, afo::host::HilSimulation> ? "Float" : "Q24";
  }
};
TYPED_TEST_SUITE(FaultCodes, Builds, BuildName);

TYPED_TEST(FaultCodes, NothingTripsOnTheCapturedSample) { this->expect_running(this->step(this->running())); }

// 1: |i_x| above protection.overcurrent: the first code above it trips, in Running and in Idle
// (after calibration the rule runs whatever the gates). The code below it does not trip
// overcurrent; in Running one sample that far from the estimator's prediction (about 2.3 A on
// the paper motor at rated load) kicks the speed estimate to its clamp through the adaptation's
// proportional gain, so the nearest input that trips nothing is checked in Idle.
TYPED_TEST(FaultCodes, OvercurrentTripsOnTheFirstCodeAboveTheThreshold) {
  DriveCommand stop = this->cmd();
  stop.run = false;
  for (int32_t direction : {1, -1}) {
    for (int k = 0; k < 3; ++k) {
      const auto s = this->running();
      int32_t code = s.offset[k];
      while (!(afo::num::abs(this->current_of(s, k, code)) > this->p().overcurrent)) code += direction;
      AdcFrame f = this->frame();
      f.current[k] = static_cast<uint16_t>(code);
      this->expect_trip(this->step(s, f), afo::fw::kFaultOvercurrent);
      const auto idle_trip = TestFixture::step(this->p(), this->stopped(), f, stop);
      EXPECT_EQ(idle_trip.s.fault, afo::fw::kFaultOvercurrent);
      EXPECT_FALSE(idle_trip.pwm.enable);
      f.current[k] = static_cast<uint16_t>(code - direction);
      EXPECT_NE(this->step(s, f).s.fault, afo::fw::kFaultOvercurrent);
      const auto idle = TestFixture::step(this->p(), this->stopped(), f, stop);
      EXPECT_EQ(idle.s.fault, afo::fw::kFaultNone);
      EXPECT_EQ(idle.s.id, afo::fw::kStateIdle);
    }
  }
}

// Measured, not a rule: the smallest single-sample error on one current channel that trips
// anything in Running, and what it trips (docs/reliability.md).
TYPED_TEST(FaultCodes, SmallestSingleSampleCurrentErrorThatTrips) {
  const auto s = this->running();
  for (int32_t direction : {1, -1}) {
    int32_t n = 0;
    afo::fw::FaultCode code = afo::fw::kFaultNone;
    while (code == afo::fw::kFaultNone) {
      ++n;
      AdcFrame f = this->frame();
      f.current[0] = static_cast<uint16_t>(f.current[0] + direction * n);
      code = this->step(s, f).s.fault;
    }
    const double amps = static_cast<double>(n) * afo::num::to_float(this->p().current_per_count) * this->p().base.current;
    std::printf("single-sample error on phase a of %+d counts (%+.3f A) trips code %d\n", direction * n,
                direction * amps, static_cast<int>(code));
    EXPECT_GT(amps, 1.0) << "one sample of a healthy sensor's noise must not trip";
  }
}

// 2: the hardware fault line (bit 0 of fault_inputs); the other bits are reserved and ignored.
TYPED_TEST(FaultCodes, HardwareTripOnFaultLineBitZero) {
  AdcFrame f = this->frame();
  f.fault_inputs = 1u;
  this->expect_trip(this->step(this->running(), f), afo::fw::kFaultHardwareTrip);
  f.fault_inputs = 0xFFFEu;
  this->expect_running(this->step(this->running(), f));
}

// 3: the DC link above vdc_max: the first code above trips, the one below does not.
TYPED_TEST(FaultCodes, OvervoltageTripsOnTheFirstCodeAboveTheLimit) {
  int32_t code = this->frame().vdc;
  while (!(this->vdc_of(code) > this->p().vdc_max)) ++code;
  AdcFrame f = this->frame();
  f.vdc = static_cast<uint16_t>(code);
  this->expect_trip(this->step(this->running(), f), afo::fw::kFaultOvervoltage);
  f.vdc = static_cast<uint16_t>(code - 1);
  this->expect_running(this->step(this->running(), f));
}

// 4: the DC link below vdc_min while the gates are on; with the gates off it is not a fault.
TYPED_TEST(FaultCodes, UndervoltageTripsOnTheFirstCodeBelowTheLimitWithGatesOn) {
  int32_t code = this->frame().vdc;
  while (!(this->vdc_of(code) < this->p().vdc_min)) --code;
  AdcFrame f = this->frame();
  f.vdc = static_cast<uint16_t>(code);
  this->expect_trip(this->step(this->running(), f), afo::fw::kFaultUndervoltage);
  // gates off (Idle after a stop): no trip
  DriveCommand stop = this->cmd();
  stop.run = false;
  const auto idle = this->step(this->p(), this->stopped(), f, stop);
  EXPECT_EQ(idle.s.fault, afo::fw::kFaultNone);
  EXPECT_EQ(idle.s.id, afo::fw::kStateIdle);
  f.vdc = static_cast<uint16_t>(code + 1);
  this->expect_running(this->step(this->running(), f));
}

// 5: the speed the control uses (sensorless: the estimate) beyond protection.overspeed.
TYPED_TEST(FaultCodes, OverspeedTripsJustAboveTheLimit) {
  auto s = this->with_zero_innovation(this->running());
  s.observer.speed.integral = above_as_estimator(this->p().overspeed);
  this->expect_trip(this->step(s), afo::fw::kFaultOverspeed);
  s.observer.speed.integral = equal_as_estimator(this->p().overspeed);
  this->expect_running(this->step(s));
  s.observer.speed.integral = -above_as_estimator(this->p().overspeed);
  this->expect_trip(this->step(s), afo::fw::kFaultOverspeed);
}

// 6: a current code at a rail (0, the top code, or beyond it), once calibrated: the reading is
// not a measurement. Checked before the overcurrent rule, which a rail code would also pass. One
// code inside each rail is a measurement: with the overcurrent threshold above full scale it
// trips nothing (checked in Idle: in Running a sample that far off kicks the speed estimate, see
// the overcurrent case).
TYPED_TEST(FaultCodes, AdcRailTripsAtEitherRailBeforeOvercurrent) {
  const uint16_t top = this->p().adc_max;
  for (uint16_t code : {uint16_t(0), top, uint16_t(top + 1), uint16_t(0xFFFF)}) {
    AdcFrame f = this->frame();
    f.current[1] = code;
    this->expect_trip(this->step(this->running(), f), afo::fw::kFaultAdcRail);
  }
  auto p = this->p();
  p.overcurrent = typename TestFixture::T(1.5f);
  DriveCommand stop = this->cmd();
  stop.run = false;
  for (uint16_t code : {uint16_t(0), uint16_t(1), uint16_t(top - 1), top}) {
    AdcFrame f = this->frame();
    f.current[1] = code;
    const auto r = TestFixture::step(p, this->stopped(), f, stop);
    const bool rail = code == 0 || code == top;
    EXPECT_EQ(r.s.fault, rail ? afo::fw::kFaultAdcRail : afo::fw::kFaultNone) << code;
    EXPECT_FALSE(r.pwm.enable) << code;
  }
}

// 8: the estimated flux beyond its guard (max_flux_rel x rated).
TYPED_TEST(FaultCodes, EstimatorFluxTripsBeyondTheGuard) {
  using SE = typename TestFixture::TE;
  auto s = this->running();
  const float lam = std::sqrt(afo::num::to_float(afo::num::norm2(s.observer.lam_hat)));
  const float limit = std::sqrt(afo::num::to_float(this->p().observer.max_flux_sq));
  for (float ratio : {1.01f, 0.99f}) {
    const float scale = ratio * limit / lam;
    s.observer.lam_hat = afo::num::Complex<SE>(SE(afo::num::to_float(s.observer.lam_hat.re) * scale),
                                               SE(afo::num::to_float(s.observer.lam_hat.im) * scale));
    const auto r = this->step(s);
    if (ratio > 1.0f) this->expect_trip(r, afo::fw::kFaultEstimatorFlux);
    else this->expect_running(r);
    s = this->running();
  }
}

// 9: the speed estimate at its clamp (1.5 x max_speed): the estimator is lost. One LSB below is
// not (with the overspeed threshold moved above the clamp, which trips first otherwise).
TYPED_TEST(FaultCodes, EstimatorSpeedTripsAtTheClamp) {
  auto s = this->with_zero_innovation(this->running());
  const auto clamp = this->p().observer.speed.max_speed;
  auto p = this->p();
  p.overspeed = typename TestFixture::T(100.0f);
  s.observer.speed.integral = clamp;
  this->expect_trip(TestFixture::step(p, s, this->frame(), this->cmd()), afo::fw::kFaultEstimatorSpeed);
  s.observer.speed.integral = -clamp;
  this->expect_trip(TestFixture::step(p, s, this->frame(), this->cmd()), afo::fw::kFaultEstimatorSpeed);
  s.observer.speed.integral = one_lsb_below(clamp);
  this->expect_running(TestFixture::step(p, s, this->frame(), this->cmd()));
}

// 10: the filtered innovation ratio above divergence_ratio for more than divergence_steps ISRs.
TYPED_TEST(FaultCodes, EstimatorDivergedTripsAfterTheDivergenceTime) {
  using SE = typename TestFixture::TE;
  auto s = this->running();
  const SE high = SE(2.0f) * this->p().observer.divergence_ratio_sq;
  s.observer.innovation_ratio_sq = high;
  s.observer.divergence_count = this->p().observer.divergence_steps;
  this->expect_trip(this->step(s), afo::fw::kFaultEstimatorDiverged);
  s.observer.divergence_count = this->p().observer.divergence_steps - 1;  // one ISR short
  this->expect_running(this->step(s));
  s.observer.divergence_count = this->p().observer.divergence_steps;
  s.observer.innovation_ratio_sq = SE(0.5f) * this->p().observer.divergence_ratio_sq;  // converged
  this->expect_running(this->step(s));
}

// 11: the speed loop at its torque limit, far from and not approaching the reference, for longer
// than stall_time (counted in speed-loop steps).
TYPED_TEST(FaultCodes, StallTripsAfterTheStallTime) {
  using S = typename TestFixture::T;
  auto s = this->running();
  s.speed_divider = static_cast<int16_t>(this->p().speed_decimation - 1);  // the speed loop runs in this ISR
  // A reference far above the speed (1 pu, 157 rad/s): the PI is at its torque limit; the speed is
  // steady (not approaching it).
  DriveCommand c = this->cmd();
  c.speed_ref = (afo::num::to_float(s.omega_r) + 1.0f) * this->p().base.mech_speed;
  s.speed.speed_ref_limited = s.omega_r + S(1.0f);
  s.stall_accel = S(0.0f);
  s.stall_last_speed = s.omega_r;
  s.stall_count = this->p().stall_steps;
  this->expect_trip(TestFixture::step(this->p(), s, this->frame(), c), afo::fw::kFaultStall);
  s.stall_count = this->p().stall_steps - 1;
  this->expect_running(TestFixture::step(this->p(), s, this->frame(), c));
  // approaching the reference: the count restarts
  s.stall_count = this->p().stall_steps;
  s.stall_accel = S(2.0f) * this->p().stall_min_accel;
  s.stall_last_speed = s.omega_r - S(2.0f) * this->p().stall_min_accel;
  this->expect_running(TestFixture::step(this->p(), s, this->frame(), c));
}

// 12: a phase current near zero (below 0.2 of its delivered reference: the current reference through
// the current loop's response, DriveState::i_ref_delivered) while that reference is large, for
// open_phase_time of such samples; the phase is latched. The boundary is found on the phase with
// the largest current: moving its code from zero current towards the measured one, the last code
// whose current is below 0.2 of that ISR's reference (the reference itself depends on the
// sample, through the estimator) trips, the next one does not count and does not trip.
TYPED_TEST(FaultCodes, OpenPhaseTripsWithThePhase) {
  using S = typename TestFixture::T;
  auto s0 = this->running();
  // The open-phase rule is a slow task (firmware/drive.h): the next ISR is its slot.
  const int16_t n = this->p().speed_decimation;
  s0.speed_divider = static_cast<int16_t>((this->p().slow_task_slot[afo::fw::kSlowTaskOpenPhase] + n - 1) % n);
  int k = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(this->frame().current[j] - s0.offset[j]) > std::abs(this->frame().current[k] - s0.offset[k])) k = j;
  const int32_t measured = this->frame().current[k];
  const int32_t direction = measured > s0.offset[k] ? 1 : -1;
  // |i_ref projected on phase k| of the ISR that reads `code` on phase k (count at 0: no trip).
  const auto reference_on_phase = [&](int32_t code) {
    AdcFrame f = this->frame();
    f.current[k] = static_cast<uint16_t>(code);
    const auto probe = this->step(s0, f);
    S ref[3];
    afo::ctl::inverse_clarke(afo::ctl::inverse_park(probe.s.i_ref_delivered, afo::num::unit_vector(s0.theta_e)), ref[0],
                             ref[1], ref[2]);
    return afo::num::abs(ref[k]);
  };
  int32_t code = s0.offset[k];
  while (afo::num::abs(this->current_of(s0, k, code)) < S(0.2f) * reference_on_phase(code)) {
    ASSERT_NE(code, measured) << "the measured current itself counts as open";
    code += direction;
  }
  ASSERT_GT(reference_on_phase(code - direction), this->p().open_phase_current) << "a reference large enough to count";
  auto s = s0;
  s.open_phase_count[k] = this->p().open_phase_steps - 1;
  AdcFrame f = this->frame();
  f.current[k] = static_cast<uint16_t>(code - direction);
  this->expect_trip(this->step(s, f), afo::fw::kFaultOpenPhase, k);
  f.current[k] = static_cast<uint16_t>(code);
  this->expect_running(this->step(s, f));
}

// 13 and 14: |i_a + i_b + i_c| above current_sum_max + 5 % of the largest phase current for
// current_sum_time (a leaky count). With one channel's code frozen during the whole count it is
// that channel (13), otherwise a sensor offset or gain fault (14). Just below the threshold the
// count goes down, no trip.
TYPED_TEST(FaultCodes, CurrentSumTripsAsSensorFaultOrStuckChannel) {
  using S = typename TestFixture::T;
  const auto s0 = this->running();
  const int ch = 2;
  // The residual the rule sees for a shift of channel ch by n counts.
  const auto residual_exceeds = [&](int32_t n) {
    S i[3];
    S largest = S(0.0f);
    for (int k = 0; k < 3; ++k) {
      i[k] = this->current_of(s0, k, this->frame().current[k] + (k == ch ? n : 0));
      largest = afo::num::max_of(largest, afo::num::abs(i[k]));
    }
    return afo::num::abs(i[0] + i[1] + i[2]) > this->p().current_sum_max + this->p().current_sum_rel * largest;
  };
  int32_t n = 0;
  while (!residual_exceeds(n)) ++n;
  for (bool frozen : {false, true}) {
    auto s = s0;
    s.current_sum_count = this->p().current_sum_steps - 1;
    AdcFrame f = this->frame();
    f.current[ch] = static_cast<uint16_t>(f.current[ch] + n);
    if (frozen) {  // the channel has read this code for longer than the count
      s.last_code[ch] = f.current[ch];
      s.code_unchanged[ch] = this->p().current_sum_steps + 10;
    }
    this->expect_trip(this->step(s, f), frozen ? afo::fw::kFaultAdcStuck : afo::fw::kFaultCurrentSensor,
                      frozen ? ch : -1);
    f.current[ch] = static_cast<uint16_t>(f.current[ch] - 1);
    if (frozen) s.last_code[ch] = f.current[ch];
    this->expect_running(this->step(s, f));
  }
}

// 16: the Rs adaptation's integral at its clamp, with the adaptation enabled, for more than
// rs_clamp_time of consecutive ISRs.
TYPED_TEST(FaultCodes, RsAtClampTripsAfterTheClampTime) {
  auto s = this->with_zero_innovation(this->running());
  DriveCommand c = this->cmd();
  c.rs_adaptation = true;
  s.observer.rs.integral = this->p().observer.rs.rs_max;
  s.observer.rs.estimate = this->p().observer.rs.rs_max;
  s.observer.rs.at_limit = true;
  s.rs_clamp_count = this->p().rs_clamp_steps;
  this->expect_trip(TestFixture::step(this->p(), s, this->frame(), c), afo::fw::kFaultRsAtClamp);
  s.rs_clamp_count = this->p().rs_clamp_steps - 1;
  this->expect_running(TestFixture::step(this->p(), s, this->frame(), c));
  s.rs_clamp_count = this->p().rs_clamp_steps;
  c.rs_adaptation = false;  // the adaptation off: not a fault, the count restarts
  const auto r = TestFixture::step(this->p(), s, this->frame(), c);
  this->expect_running(r);
  EXPECT_EQ(r.s.rs_clamp_count, 0);
}

// 17: a non-finite command field, in any state (firmware/protection/command.h). A finite one
// beyond the limits is clamped (speed: the motor's max_speed), not a fault.
TYPED_TEST(FaultCodes, InvalidCommandTripsOnANonFiniteField) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int field = 0; field < 3; ++field)
    for (float bad : {nan, inf, -inf}) {
      DriveCommand c = this->cmd();
      (field == 0 ? c.speed_ref : field == 1 ? c.id_ref : c.iq_ref) = bad;
      this->expect_trip(TestFixture::step(this->p(), this->running(), this->frame(), c), afo::fw::kFaultInvalidCommand);
      c.run = false;
      const auto idle = TestFixture::step(this->p(), this->stopped(), this->frame(), c);
      EXPECT_EQ(idle.s.fault, afo::fw::kFaultInvalidCommand) << "in Idle too";
      EXPECT_FALSE(idle.pwm.enable);
    }
  auto s = this->running();
  s.speed_divider = static_cast<int16_t>(this->p().speed_decimation - 1);  // the speed loop reads the command now
  for (float big : {1.0e30f, -std::numeric_limits<float>::max()}) {
    DriveCommand c = this->cmd();
    c.speed_ref = big;
    const auto r = TestFixture::step(this->p(), s, this->frame(), c);
    this->expect_running(r);
    const float limit = this->p().speed_ref_max / this->p().base.mech_speed;
    EXPECT_NEAR(afo::num::to_float(r.s.speed_ref), big > 0 ? limit : -limit, 1e-5) << "clamped to max_speed";
  }
}

// 7 (float only: every Q24 bit pattern is a number): a non-finite estimator state.
class FaultCodesFloat : public FaultCodes<afo::host::HilSimulation> {};

TEST_F(FaultCodesFloat, EstimatorNonFiniteTrips) {
  for (float bad : {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()}) {
    auto s = running();
    s.observer.i_hat.re = bad;
    expect_trip(step(s), afo::fw::kFaultEstimatorNonFinite);
  }
  auto s = running();
  s.observer.i_hat.re = s.observer.i_hat.re + 1e-3f;  // finite: not this fault
  expect_running(step(s));
}

}  // namespace
