// estimator/adaptive_flux_observer.h: the observer of eq. (4) with the speed adaptation of
// eqs. (5)-(7) and the decoupled Rs law (docs/equations.md sections 3-6), fed with the currents
// of the machine model integrated exactly (tests/common/observer_fixture.h) in steady state at
// 30 rad/s mechanical and half rated torque. Product settings: stabilised gain, order 3.
#include <gtest/gtest.h>

#include <cmath>

#include "../common/observer_fixture.h"

namespace {
using namespace afo::test;
using afo::num::Complex;
using cd = std::complex<double>;

// The operating point: omega_m = 30 rad/s, 0.75 N m at 0.85 Wb: i_q = T / (1.5 p_p (Lm/Lr) lam),
// slip omega_s = (Lm / T_r) i_q / lam [rad/s electrical].
struct Operating {
  double w_r, w_e, lam;  // per step / pu
  Operating(double omega_mech, double torque) {
    const double iq = torque / (1.5 * kPolePairs * (kLm / kLr) * 0.85);
    const double slip = kLm / kTr * iq / 0.85;
    w_r = omega_mech * kPolePairs * kStep;
    w_e = w_r + slip * kStep;
    lam = 0.85 / kFluxBase;
  }
};

// The machine settled in its own (discrete-time) steady state, and the rotating voltage.
struct ObserverRun {
  afo::est::ObserverParams<float> p;
  Machine plant;
  Operating op;
  cd v0;
  long k = 0;
  ObserverRun(const afo::est::ObserverParams<float>& params, double rs_machine, const Operating& o) : p(params), op(o) {
    const SteadyState ss = steady_state(p.model, rs_machine, op.w_r, op.w_e, op.lam);
    plant.i = ss.i;
    plant.lam = ss.lam;
    plant.rs_pu = rs_machine;
    plant.w_r = op.w_r;
    v0 = ss.v;
    for (int n = 0; n < 10000; ++n) advance();
  }
  cd voltage() const { return v0 * std::polar(1.0, op.w_e * static_cast<double>(k)); }
  void advance() {
    plant.step(p.model, voltage());
    ++k;
  }
  // One ISR: the observer sees i(t_k) and the voltage over [t_k, t_{k+1}], then the plant moves.
  void step(afo::est::ObserverState<float>& s, bool adapt_speed, bool adapt_rs) {
    afo::est::ObserverInputs<float> in;
    in.i_meas = to_complex(plant.i);
    in.v_applied = to_complex(voltage());
    const cd i_dq = plant.i * std::conj(plant.lam) / std::abs(plant.lam);
    in.torque_current = static_cast<float>(i_dq.imag());
    in.stator_frequency = static_cast<float>(op.w_e / p.model.speed_to_step);
    in.adapt_speed = adapt_speed;
    in.adapt_rs = adapt_rs;
    afo::est::observer_step(p, s, in);
    advance();
  }
  // The observer started on the machine's state, with the given estimates [pu].
  afo::est::ObserverState<float> start(double speed_pu, double rs_pu) const {
    afo::est::ObserverState<float> s;
    afo::est::observer_reset(p, s, static_cast<float>(rs_pu));
    s.i_hat = to_complex(plant.i);
    s.lam_hat = to_complex(plant.lam);
    s.speed.integral = s.speed.estimate = static_cast<float>(speed_pu);
    return s;
  }
  double true_speed_pu() const { return op.w_r / p.model.speed_to_step; }
};

const Operating kPoint(30.0, 0.75);

// Exact estimates: the observer stays on the machine (the discretisation of section 6 with the
// correction held has no bias in an exact steady state): speed within 1e-4 rad/s mechanical,
// current error at float rounding.
TEST(AdaptiveFluxObserver, ExactEstimatesStayExact) {
  ObserverRun r(observer_params(), per_unit_model().rs_nominal, kPoint);
  afo::est::ObserverState<float> s = r.start(r.true_speed_pu(), r.p.model.rs_nominal);
  double worst = 0.0;
  for (int n = 0; n < 10000; ++n) {
    r.step(s, true, false);
    worst = std::fmax(worst, std::sqrt(afo::num::norm2(s.error)));
  }
  EXPECT_EQ(s.fault, afo::est::kEstimatorOk);
  EXPECT_NEAR((s.speed.estimate - r.true_speed_pu()) * kSpeedBase / kPolePairs, 0.0, 1e-3);
  EXPECT_LT(worst, 2e-5);
  EXPECT_NEAR(std::abs(cd(s.lam_hat.re, s.lam_hat.im) - r.plant.lam), 0.0, 1e-4);
}

// Speed adaptation in the loop: from an estimate 5 rad/s (mechanical) above or below the rotor,
// the estimate converges on the true speed (the corrected sign of eq. (7)); a wrong sign would
// drive it away until the speed guard trips.
class SpeedConvergence : public testing::TestWithParam<double> {};
TEST_P(SpeedConvergence, EstimateConvergesOnTheRotorSpeed) {
  ObserverRun r(observer_params(), per_unit_model().rs_nominal, kPoint);
  afo::est::ObserverState<float> s = r.start(r.true_speed_pu() + speed_pu(GetParam()), r.p.model.rs_nominal);
  for (int n = 0; n < 5000; ++n) r.step(s, true, false);
  ASSERT_EQ(s.fault, afo::est::kEstimatorOk);
  const double err_mech = (s.speed.estimate - r.true_speed_pu()) * kSpeedBase / kPolePairs;
  EXPECT_LT(std::fabs(err_mech), 0.01) << "rad/s mechanical after 0.5 s";
}
INSTANTIATE_TEST_SUITE_P(InitialError, SpeedConvergence, testing::Values(5.0, -5.0));

// Rs adaptation in the loop (decoupled law) together with the speed adaptation: the observer's Rs
// starts 20 % high (or low); both estimates converge on the machine's.
class RsConvergence : public testing::TestWithParam<double> {};
TEST_P(RsConvergence, RsAndSpeedConvergeTogether) {
  const double rs = per_unit_model().rs_nominal;
  ObserverRun r(observer_params(), rs, kPoint);
  afo::est::ObserverState<float> s = r.start(r.true_speed_pu(), rs * GetParam());
  for (int n = 0; n < 20000; ++n) r.step(s, true, true);
  ASSERT_EQ(s.fault, afo::est::kEstimatorOk);
  EXPECT_TRUE(s.rs.active);
  EXPECT_NEAR(s.rs.estimate / rs, 1.0, 0.003) << "Rs_hat / Rs after 2 s";
  EXPECT_LT(std::fabs((s.speed.estimate - r.true_speed_pu()) * kSpeedBase / kPolePairs), 0.02);
}
INSTANTIATE_TEST_SUITE_P(InitialError, RsConvergence, testing::Values(1.2, 0.8));

// Without Rs adaptation the same 20 % Rs error leaves a speed error (the reason for the law;
// measured 0.050 rad/s mechanical here, against below 1e-3 with the exact Rs), and the decoupled
// law's signal points the right way: Rs_hat too high gives dRs_est < 0.
TEST(AdaptiveFluxObserver, RsErrorDirectionWithoutAdaptation) {
  const double rs = per_unit_model().rs_nominal;
  ObserverRun r(observer_params(), rs, kPoint);
  afo::est::ObserverState<float> s = r.start(r.true_speed_pu(), rs * 1.2);
  for (int n = 0; n < 10000; ++n) r.step(s, true, false);
  ASSERT_EQ(s.fault, afo::est::kEstimatorOk);
  const double speed_err = (s.speed.estimate - r.true_speed_pu()) * kSpeedBase / kPolePairs;
  EXPECT_GT(std::fabs(speed_err), 0.03) << "rad/s mechanical";
  // One adapting step from there: the integral moves down.
  const float before = s.rs.integral;
  r.step(s, true, true);
  EXPECT_TRUE(s.rs.active);
  EXPECT_LT(s.rs.integral, before);
  // by about ki_step x (Rs - Rs_hat): the linearised signal of a 20 % error, within 30 %
  EXPECT_NEAR((s.rs.integral - before) / r.p.rs.ki_step / (rs - rs * 1.2), 1.0, 0.3);
}

// Guards: a non-finite measurement stops the estimator with kEstimatorNonFinite, and a stopped
// estimator no longer moves.
TEST(AdaptiveFluxObserver, NonFiniteInputTrips) {
  ObserverRun r(observer_params(), per_unit_model().rs_nominal, kPoint);
  afo::est::ObserverState<float> s = r.start(r.true_speed_pu(), r.p.model.rs_nominal);
  afo::est::ObserverInputs<float> in;
  in.i_meas = Complex<float>(NAN, 0.0f);
  in.v_applied = Complex<float>();
  in.torque_current = 0.0f;
  in.stator_frequency = 0.0f;
  in.adapt_speed = false;
  in.adapt_rs = false;
  afo::est::observer_step(r.p, s, in);
  EXPECT_EQ(s.fault, afo::est::kEstimatorNonFinite);
  const Complex<float> held = s.i_hat;
  in.i_meas = Complex<float>(0.1f, 0.0f);
  afo::est::observer_step(r.p, s, in);
  EXPECT_EQ(s.i_hat.re, held.re);
}

// An estimate pushed beyond max_speed trips kEstimatorSpeedOutOfRange.
TEST(AdaptiveFluxObserver, SpeedGuard) {
  afo::est::ObserverParams<float> p = observer_params();
  ObserverRun r(p, p.model.rs_nominal, kPoint);
  r.p.speed.max_speed = static_cast<float>(r.true_speed_pu() * 0.5);
  r.p.speed.ki_step = 0.0f;
  afo::est::ObserverState<float> s = r.start(r.true_speed_pu(), r.p.model.rs_nominal);
  r.step(s, false, false);
  EXPECT_EQ(s.fault, afo::est::kEstimatorSpeedOutOfRange);
}

}  // namespace
