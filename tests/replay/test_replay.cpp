// Replay mode: the estimator alone on a trace's currents and voltages
// (hal_host/estimator_replay.h, tools/replay/afodrive_replay.cpp).
//  1. A full-rate trace of a sensorless run (paper_fig12_reversal_3_ideal, 4 s, every period
//     logged) replayed: the estimate follows omega_m and agrees with the firmware's own
//     omega_hat_obs (the same estimator fed almost the same inputs, see FirmwareAgreement).
//  2. Traces from elsewhere: a synthetic steady state written by hand with only the documented
//     columns (phase currents + v_alpha/v_beta, and alpha-beta currents + duties and vdc, other
//     column orders, '#' lines, CRLF), and a reordered copy of the recorded trace.
//  3. Rejections: decimated trace, missing columns, bad cells, a gap in t; the tool's exit codes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <array>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "../common/scratch_dir.h"
#include "config/config_error.h"
#include "config/motor_params.h"
#include "hal_host/drive_config_io.h"
#include "hal_host/estimator_replay.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "hal_host/trace.h"
#include "hal_host/trace_stats.h"

using namespace afo::host;
using afo::cfg::ConfigError;

namespace {

std::string src(const std::string& rel) { return std::string(AFO_SOURCE_DIR) + "/" + rel; }
// Per process (ctest runs the cases of this file in parallel processes), removed at exit.
std::string tmp(const std::string& name) { return afo::test::scratch_file("afo_replay_", name); }

const char* kScenario = "scenarios/paper_fig12_reversal_3_ideal.toml";

// The recorded full-rate trace (once per test program).
struct Recorded {
  Scenario sc;
  std::string path;
  Trace trace;
};
const Recorded& recorded() {
  static const Recorded r = [] {
    Recorded x;
    x.sc = load_scenario(src(kScenario));
    x.sc.duration = 4.0;
    x.sc.log_decimation = 1;
    x.path = tmp("fig12_full_rate.csv");
    HilSimulation sim(x.sc);
    TraceWriter w(x.path, trace_columns());
    sim.run(&w);
    w.close();
    x.trace = read_trace(x.path);
    return x;
  }();
  return r;
}

ReplayOptions scenario_options(const Scenario& sc) {
  ReplayOptions o;
  o.rs_adaptation = sc.rs_adaptation_start >= 0.0;
  o.rs_start = sc.rs_adaptation_start;
  o.control_period = 1.0 / sc.plant.inverter.pwm_frequency;
  return o;
}

// Writes the listed columns of `t` (in this order, optionally renamed) and every `step`-th row.
void write_columns(const Trace& t, const std::string& path, const std::vector<std::pair<std::string, std::string>>& cols,
                   size_t step = 1, const std::function<void(std::ostream&, size_t)>& before_row = {}) {
  std::ofstream f(path);
  f.precision(9);
  for (size_t k = 0; k < cols.size(); ++k) f << (k ? "," : "") << cols[k].second;
  f << "\n";
  for (size_t i = 0; i < t.rows(); i += step) {
    if (before_row) before_row(f, i);
    for (size_t k = 0; k < cols.size(); ++k) f << (k ? "," : "") << t.col(cols[k].first)[i];
    f << "\n";
  }
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// ---- 1. the project's own trace ----

TEST(Replay, FollowsMeasuredSpeedOnRecordedTrace) {
  const Recorded& rec = recorded();
  const ReplayInput in = replay_input(rec.trace, rec.path);
  EXPECT_EQ(in.current_columns, "i_a,i_b,i_c");
  EXPECT_EQ(in.voltage_columns, "v_alpha,v_beta");
  EXPECT_NEAR(in.dt, 1e-4, 1e-9);
  const ReplayResult r = run_replay(rec.sc.drive, in, scenario_options(rec.sc));
  ASSERT_EQ(r.fault, 0) << "estimator stopped at t = " << r.fault_time;
  ASSERT_EQ(r.t.size(), rec.trace.rows());
  const ReplayStats s = replay_stats(r, 1.0);
  std::printf("replay vs omega_m over [1, 4] s (10 ms means): max %.4g, mean %.4g rad/s; speed adaptation from %.4f s\n",
              s.max_abs_err, s.mean_abs_err, r.speed_adaptation_start);
  EXPECT_GT(s.samples, 29000u);
  EXPECT_LT(s.mean_abs_err, 0.1);
  // The 3 -> -3 rad/s reversal at t = 3 s is inside the window, and the estimator lags the
  // rotor through it by about 1.2 rad/s (10 ms mean) in the closed loop too: the replay cannot be
  // better than the estimator it runs, so its largest error is held to the closed loop's own plus
  // 0.1 rad/s (same statistic on the trace's omega_hat).
  const double closed_loop = window_stat(smooth_trace(rec.trace, 0.01), 1.0, rec.trace.col("t").back(),
                                         WindowExpr::abs_err_hat, WindowOp::max);
  std::printf("closed-loop estimate vs omega_m over the same window: max %.4g rad/s\n", closed_loop);
  EXPECT_LT(closed_loop, 1.5);
  EXPECT_LT(s.max_abs_err, closed_loop + 0.1);
}

// The replay is the firmware's estimator (same headers, same make_drive_params, float) on the
// same voltage, so it tracks the firmware's own estimate closely, but not bit for bit:
//  - the trace's i_a, i_b, i_c are the plant's true currents, the firmware's are 12-bit ADC codes
//    (2.44 mA per count at 5 A full scale) minus the calibrated offsets;
//  - the firmware switches speed adaptation on at half the magnetising time, the replay when
//    |lam_hat| first reaches half the rated flux (it knows no drive state);
//  - the Rs-adaptation gate sees the firmware's i_q and omega_e (its own frame, slip from the
//    reference) there, the estimate's frame and the flux rotation here;
//  - v_alpha, v_beta are printed with 9 digits (float -> double -> text -> double -> float).
TEST(Replay, AgreesWithFirmwareEstimate) {
  const Recorded& rec = recorded();
  const ReplayResult r = run_replay(rec.sc.drive, replay_input(rec.trace, rec.path), scenario_options(rec.sc));
  ASSERT_EQ(r.fault, 0);
  ASSERT_FALSE(r.omega_hat_obs.empty());
  const ReplayStats f = replay_stats(r, 1.0, true);
  // Raw (unsmoothed) largest difference, for the record.
  double raw_max = 0.0;
  for (size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] >= 1.0) raw_max = std::max(raw_max, std::fabs(r.omega_hat[k] - r.omega_hat_obs[k]));
  std::printf("replay vs firmware omega_hat_obs over [1, 4] s: 10 ms means max %.4g, mean %.4g rad/s; raw max %.4g rad/s\n",
              f.max_abs_err, f.mean_abs_err, raw_max);
  ReplayResult fw = r;
  fw.omega_hat = r.omega_hat_obs;
  const ReplayStats own = replay_stats(fw, 1.0);
  std::printf("firmware omega_hat_obs vs omega_m over [1, 4] s (10 ms means): max %.4g, mean %.4g rad/s\n", own.max_abs_err,
              own.mean_abs_err);
  EXPECT_LT(f.mean_abs_err, 0.02);
  EXPECT_LT(f.max_abs_err, 0.1);
  // psi_r_hat and rs_hat agree too.
  const auto& psi = rec.trace.col("psi_r_hat");
  const auto& rs = rec.trace.col("rs_hat");
  double psi_err = 0.0, rs_err = 0.0;
  for (size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] >= 1.0) {
      psi_err = std::max(psi_err, std::fabs(r.psi_r_hat[k] - psi[k]));
      rs_err = std::max(rs_err, std::fabs(r.rs_hat[k] - rs[k]));
    }
  std::printf("replay vs firmware over [1, 4] s: max |psi_r_hat| diff %.3g Wb, max |rs_hat| diff %.3g ohm\n", psi_err,
              rs_err);
  EXPECT_LT(psi_err, 0.01);
  EXPECT_LT(rs_err, 0.05 * rec.sc.drive.motor.rs);
}

TEST(Replay, DutiesAndVdcGiveTheSameEstimate) {
  const Recorded& rec = recorded();
  const ReplayInput in = replay_input(rec.trace, rec.path, ReplayVoltage::duties);
  EXPECT_EQ(in.voltage_columns, "duty_a,duty_b,duty_c,vdc");
  const ReplayResult r = run_replay(rec.sc.drive, in, scenario_options(rec.sc));
  ASSERT_EQ(r.fault, 0);
  const ReplayStats s = replay_stats(r, 1.0);
  std::printf("replay from duties and vdc vs omega_m over [1, 4] s: max %.4g, mean %.4g rad/s\n", s.max_abs_err,
              s.mean_abs_err);
  EXPECT_LT(s.mean_abs_err, 0.1);
}

// ---- 2. traces from elsewhere ----

// Periodic steady state of the motor fed by an inverter, in the stationary frame: the voltage is
// held over each period (what the averaged inverter and a real PWM give: the row's v_alpha,
// v_beta is the period's average) and rotates by w_e h from one period to the next; rotor speed
// constant. State x = [i; psi_r], x' = A x + B v (docs/equations.md section 0). With v_k = V e^{j w_e k h}
// the sampled state is x_k = X e^{j w_e k h}, X = (e^{j w_e h} I - Phi)^-1 Gamma V, Phi = e^{A h},
// Gamma = int_0^h e^{A s} ds B. V is chosen from the continuous steady state at rated flux and
// torque `te` (docs/equations.md section 2, lam_qr = 0), so the flux and the torque are close to those.
// `held = false` gives instead the continuous-time sinusoidal steady state sampled at t_k with
// the voltage averaged over [t_k, t_k + h]: a smooth supply, not an inverter.
struct Synthetic {
  std::vector<double> t, ia, ib, ic, ialpha, ibeta, valpha, vbeta, da, db, dc, vdc, omega_m;
};
Synthetic steady_state(const afo::cfg::MotorParams& m, double omega_mech, double te, double h, size_t rows,
                       bool held = true) {
  using C = std::complex<double>;
  using M2 = std::array<std::array<C, 2>, 2>;
  const double pp = m.pole_pairs, psi = m.rated_flux, ls = m.l_sigma(), tr = m.t_r(), wr = omega_mech * pp;
  const double id = psi / m.lm, iq = te / (1.5 * pp * m.lm / m.lr * psi);
  const double ws = m.lm * iq / (tr * psi), we = wr + ws;
  const C i_dq(id, iq);
  const C v_dq = m.rs * i_dq + C(0, we) * (ls * i_dq + m.lm / m.lr * psi);
  const C hold = (std::exp(C(0, we * h)) - 1.0) / C(0, we * h);  // average of e^{j we s} over [0, h]
  const C v0 = v_dq * hold;                                      // the first period's average voltage
  C i0 = i_dq;
  if (held) {
    const double n = m.n();
    const M2 a = {{{C(-(m.rs / ls + m.lm * m.lm * m.rr / (m.lr * m.lr * ls)), 0.0), C(n / tr, -n * wr)},
                   {C(m.lm / tr, 0.0), C(-1.0 / tr, wr)}}};
    const auto mul = [](const M2& x, const M2& y) {
      M2 z{};
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) z[r][c] = x[r][0] * y[0][c] + x[r][1] * y[1][c];
      return z;
    };
    // Phi = sum (A h)^k / k!, Psi = sum (A h)^k / (k+1)!  (Gamma = Psi h B); |A h| < 0.1.
    M2 term = {{{1.0, 0.0}, {0.0, 1.0}}}, phi = term, psi_m = term;
    for (int k = 1; k < 30; ++k) {
      term = mul(term, a);
      for (auto& row : term)
        for (auto& e : row) e *= h / k;
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) {
          phi[r][c] += term[r][c];
          psi_m[r][c] += term[r][c] / static_cast<double>(k + 1);
        }
    }
    const C g0 = psi_m[0][0] * h / ls * v0, g1 = psi_m[1][0] * h / ls * v0;  // Gamma V
    const C z = std::exp(C(0, we * h));
    const C m00 = z - phi[0][0], m01 = -phi[0][1], m10 = -phi[1][0], m11 = z - phi[1][1];
    const C det = m00 * m11 - m01 * m10;
    i0 = (m11 * g0 - m01 * g1) / det;
  }
  const C a(-0.5, -std::sqrt(3.0) / 2.0);  // e^{-j 2 pi / 3}
  Synthetic s;
  const double vdc = 537.0;
  for (size_t k = 0; k < rows; ++k) {
    const double t = static_cast<double>(k) * h;
    const C rot = std::exp(C(0, we * t));
    const C i = i0 * rot, v = v0 * rot;
    s.t.push_back(t);
    s.ia.push_back(i.real());
    s.ib.push_back((i * a).real());
    s.ic.push_back((i * std::conj(a)).real());
    s.ialpha.push_back(i.real());
    s.ibeta.push_back(i.imag());
    s.valpha.push_back(v.real());
    s.vbeta.push_back(v.imag());
    // Centred duties: d_x = 0.5 + v_x / vdc.
    s.da.push_back(0.5 + v.real() / vdc);
    s.db.push_back(0.5 + (v * a).real() / vdc);
    s.dc.push_back(0.5 + (v * std::conj(a)).real() / vdc);
    s.vdc.push_back(vdc);
    s.omega_m.push_back(omega_mech);
  }
  return s;
}

afo::fw::DriveConfig paper_config() {
  afo::plant::PlantConfig plant;
  plant.motor = afo::cfg::paper_motor();
  return afo::host::product_drive_config(plant.motor, plant);
}

TEST(Replay, AcceptsHandWrittenTraceWithPhaseCurrentsAndVoltages) {
  const afo::cfg::MotorParams m = afo::cfg::paper_motor();
  const Synthetic s = steady_state(m, 50.0, 0.75, 1e-4, 15000);
  const std::string path = tmp("elsewhere_v.csv");
  {
    // Only the documented columns, in another order, with comment lines and CRLF line ends.
    std::ofstream f(path, std::ios::binary);
    f.precision(9);
    f << "omega_m,v_beta,i_c,t,v_alpha,i_b,i_a\r\n# logged by another board\r\n";
    for (size_t k = 0; k < s.t.size(); ++k) {
      if (k == 100) f << "# a comment between rows\r\n";
      f << s.omega_m[k] << "," << s.vbeta[k] << "," << s.ic[k] << "," << s.t[k] << "," << s.valpha[k] << ","
        << s.ib[k] << "," << s.ia[k] << "\r\n";
    }
  }
  const ReplayInput in = read_replay_input(path);
  EXPECT_EQ(in.current_columns, "i_a,i_b,i_c");
  EXPECT_EQ(in.voltage_columns, "v_alpha,v_beta");
  EXPECT_TRUE(in.omega_hat_obs.empty());
  const ReplayResult r = run_replay(paper_config(), in, ReplayOptions());
  ASSERT_EQ(r.fault, 0) << r.fault_time;
  const ReplayStats st = replay_stats(r, 1.0);
  std::printf("hand-written steady state (50 rad/s, 0.75 N m): replay vs omega_m over [1, 1.5] s: max %.4g, mean %.4g rad/s, "
              "psi_r_hat %.4f Wb (true %.4f)\n", st.max_abs_err, st.mean_abs_err, r.psi_r_hat.back(), m.rated_flux);
  EXPECT_LT(st.mean_abs_err, 0.05);
  EXPECT_NEAR(r.psi_r_hat.back(), m.rated_flux, 0.01 * m.rated_flux);
}

TEST(Replay, AcceptsHandWrittenTraceWithAlphaBetaCurrentsAndDuties) {
  const afo::cfg::MotorParams m = afo::cfg::paper_motor();
  const Synthetic s = steady_state(m, -20.0, -0.5, 1.25e-4, 12000);  // 8 kHz, reverse motoring
  const std::string path = tmp("elsewhere_duty.csv");
  {
    std::ofstream f(path);
    f.precision(9);
    f << "t,duty_c,duty_b,duty_a,vdc,i_beta,i_alpha\n";
    for (size_t k = 0; k < s.t.size(); ++k)
      f << s.t[k] << "," << s.dc[k] << "," << s.db[k] << "," << s.da[k] << "," << s.vdc[k] << "," << s.ibeta[k] << ","
        << s.ialpha[k] << "\n";
  }
  const ReplayInput in = read_replay_input(path);
  EXPECT_EQ(in.current_columns, "i_alpha,i_beta");
  EXPECT_EQ(in.voltage_columns, "duty_a,duty_b,duty_c,vdc");
  EXPECT_TRUE(in.omega_m.empty());
  const ReplayResult r = run_replay(paper_config(), in, ReplayOptions());
  ASSERT_EQ(r.fault, 0) << r.fault_time;
  EXPECT_EQ(replay_stats(r, 0.0).samples, 0u);  // no omega_m: estimate only
  double mean = 0.0;
  size_t n = 0;
  for (size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] >= 1.0) {
      mean += r.omega_hat[k];
      ++n;
    }
  mean /= static_cast<double>(n);
  std::printf("hand-written steady state at 8 kHz from duties (-20 rad/s): mean replayed estimate over [1, 1.5] s %.4f rad/s\n",
              mean);
  // 0.25: the stabilised gain's O(h) bias (SyntheticSteadyStateBiasByGainDesign); the zero gain
  // must hit the speed.
  EXPECT_NEAR(mean, -20.0, 0.25);
  ReplayOptions zero;
  zero.gain_design = 0;
  const ReplayResult rz = run_replay(paper_config(), in, zero);
  ASSERT_EQ(rz.fault, 0);
  EXPECT_NEAR(rz.omega_hat.back(), -20.0, 0.005);
  // Without omega_m the output has no omega_m column.
  const std::string out = tmp("elsewhere_duty_out.csv");
  write_replay(r, out);
  const Trace o = read_trace(out);
  EXPECT_EQ(o.names, (std::vector<std::string>{"t", "omega_hat_replay", "psi_r_hat", "rs_hat"}));
}

TEST(Replay, AcceptsReorderedRenamedCopyOfRecordedTrace) {
  const Recorded& rec = recorded();
  const std::string path = tmp("reordered.csv");
  write_columns(rec.trace, path,
                {{"v_beta", "v_beta"}, {"i_beta", "i_beta"}, {"omega_m", "omega_m"}, {"v_alpha", "v_alpha"},
                 {"i_alpha", "i_alpha"}, {"t", "t"}});
  const ReplayInput in = read_replay_input(path);
  EXPECT_EQ(in.current_columns, "i_alpha,i_beta");
  const ReplayResult r = run_replay(rec.sc.drive, in, scenario_options(rec.sc));
  ASSERT_EQ(r.fault, 0);
  const ReplayStats s = replay_stats(r, 1.0);
  EXPECT_LT(s.mean_abs_err, 0.1);
  // The same as replaying the original (alpha-beta from the phase currents equals i_alpha, i_beta).
  const ReplayStats o = replay_stats(run_replay(rec.sc.drive, replay_input(rec.trace, rec.path), scenario_options(rec.sc)), 1.0);
  EXPECT_NEAR(s.mean_abs_err, o.mean_abs_err, 0.01);
}

// The synthetic inverter-fed steady state is exact for the observer's model, so the replayed
// estimate must have no bias with either gain. This test found the bias the stabilised gain had
// when the correction K (i_hat - i) was applied inside the exponential series with the measured
// current held while i_hat rotated (-0.18 rad/s at 30 rad/s, 10 kHz); the correction is now held
// over the step like the voltage (estimator/adaptive_flux_observer.h).
TEST(Replay, SyntheticSteadyStateBiasByGainDesign) {
  const afo::cfg::MotorParams m = afo::cfg::paper_motor();
  for (double w : {30.0, 70.0})
    for (double h : {1e-4, 2.5e-5}) {
      const Synthetic s = steady_state(m, w, 0.75, h, static_cast<size_t>(1.5 / h));
      ReplayInput in;
      in.source = "synthetic";
      in.dt = h;
      in.t = s.t;
      in.i_alpha = s.ialpha;
      in.i_beta = s.ibeta;
      in.v_alpha = s.valpha;
      in.v_beta = s.vbeta;
      in.omega_m = s.omega_m;
      double bias[3] = {0, 0, 0};
      for (int g : {0, 2}) {
        ReplayOptions o;
        o.gain_design = g;
        const ReplayResult r = run_replay(paper_config(), in, o);
        ASSERT_EQ(r.fault, 0) << g;
        double sum = 0.0;
        size_t n = 0;
        for (size_t k = 0; k < r.t.size(); ++k)
          if (r.t[k] >= 1.0) {
            sum += r.omega_hat[k] - r.omega_m[k];
            ++n;
          }
        bias[g] = sum / static_cast<double>(n);
      }
      std::printf("exact steady state %g rad/s, 0.75 N m, h = %g us: bias zero gain %+.5f, stabilised %+.5f rad/s\n", w,
                  h * 1e6, bias[0], bias[2]);
      RecordProperty("bias_stabilised_" + std::to_string(static_cast<int>(w)) + "_" + std::to_string(static_cast<int>(h * 1e6)) + "us",
                     std::to_string(bias[2]));
      EXPECT_LT(std::fabs(bias[0]), 0.002);
      EXPECT_LT(std::fabs(bias[2]), 0.002);
    }
}

// ---- 3. rejections ----

TEST(Replay, RejectsDecimatedTrace) {
  const Recorded& rec = recorded();
  const std::string path = tmp("decimated_1ms.csv");
  write_columns(rec.trace, path,
                {{"t", "t"}, {"i_a", "i_a"}, {"i_b", "i_b"}, {"i_c", "i_c"}, {"v_alpha", "v_alpha"},
                 {"v_beta", "v_beta"}, {"omega_m", "omega_m"}},
                10);
  const ReplayInput in = read_replay_input(path);  // the columns are fine
  EXPECT_NEAR(in.dt, 1e-3, 1e-9);
  // Known control period (from the scenario): decimated by 10.
  const std::string e1 = error_of([&] { run_replay(rec.sc.drive, in, scenario_options(rec.sc)); });
  std::printf("decimated, scenario given: %s\n", e1.c_str());
  EXPECT_NE(e1.find(path), std::string::npos) << e1;
  EXPECT_NE(e1.find("decimated by 10"), std::string::npos) << e1;
  EXPECT_NE(e1.find("full-rate"), std::string::npos) << e1;
  // Motor only: the period is too long for the discretisation.
  const std::string e2 = error_of([&] { run_replay(paper_config(), in, ReplayOptions()); });
  std::printf("decimated, motor only: %s\n", e2.c_str());
  EXPECT_NE(e2.find(path), std::string::npos) << e2;
  EXPECT_NE(e2.find("too long"), std::string::npos) << e2;
  EXPECT_NE(e2.find("full-rate"), std::string::npos) << e2;
  // --allow-slow runs it (whatever the estimate does).
  ReplayOptions slow = scenario_options(rec.sc);
  slow.allow_slow = true;
  EXPECT_EQ(error_of([&] { run_replay(rec.sc.drive, in, slow); }), "");
  // The full-rate trace passes both checks, and so do 8 kHz and 5 kHz traces.
  double norm = 0.0;
  ReplayInput fast = in;
  for (double dt : {1e-4, 1.25e-4, 2e-4}) {
    fast.dt = dt;
    EXPECT_EQ(error_of([&] { make_replay_params(paper_config(), fast, ReplayOptions(), &norm); }), "") << dt;
    std::printf("|lambda h| at top speed, dt = %g ms: %.3g\n", dt * 1e3, norm);
  }
}

TEST(Replay, RejectsMissingColumnsNamingFileAndColumn) {
  const Recorded& rec = recorded();
  struct Case {
    std::vector<std::pair<std::string, std::string>> cols;
    const char* column;  // what the message must name
  };
  const std::vector<Case> cases = {
      {{{"t", "t"}, {"i_a", "i_a"}, {"i_b", "i_b"}, {"i_c", "i_c"}, {"v_beta", "v_beta"}, {"omega_m", "omega_m"}}, "'v_alpha'"},
      {{{"t", "t"}, {"v_alpha", "v_alpha"}, {"v_beta", "v_beta"}, {"omega_m", "omega_m"}}, "'i_a'"},
      {{{"t", "t"}, {"i_a", "current_a"}, {"i_b", "i_b"}, {"i_c", "i_c"}, {"v_alpha", "v_alpha"}, {"v_beta", "v_beta"}}, "'i_a'"},
      {{{"t", "time"}, {"i_alpha", "i_alpha"}, {"i_beta", "i_beta"}, {"v_alpha", "v_alpha"}, {"v_beta", "v_beta"}}, "'t'"},
  };
  for (size_t k = 0; k < cases.size(); ++k) {
    const std::string path = tmp("missing_" + std::to_string(k) + ".csv");
    write_columns(rec.trace, path, cases[k].cols, 100);
    const std::string e = error_of([&] { read_replay_input(path); });
    std::printf("missing column: %s\n", e.c_str());
    EXPECT_EQ(e.rfind(path + ":1: missing column " + cases[k].column, 0), 0u) << e;
  }
  // Forcing duties on a trace without them names the first absent duty column.
  const std::string path = tmp("missing_duties.csv");
  write_columns(rec.trace, path, {{"t", "t"}, {"i_a", "i_a"}, {"i_b", "i_b"}, {"v_alpha", "v_alpha"}, {"v_beta", "v_beta"}}, 100);
  const std::string e = error_of([&] { read_replay_input(path, ReplayVoltage::duties); });
  EXPECT_NE(e.find("'duty_a'"), std::string::npos) << e;
}

TEST(Replay, RejectsBadCellsAndGapsNamingLineAndColumn) {
  const afo::cfg::MotorParams m = afo::cfg::paper_motor();
  const Synthetic s = steady_state(m, 10.0, 0.3, 1e-4, 300);
  const auto write = [&](const std::string& name, size_t bad_row, const std::string& bad_cell, bool skip_row) {
    const std::string path = tmp(name);
    std::ofstream f(path);
    f.precision(9);
    f << "t,i_a,i_b,i_c,v_alpha,v_beta\n";
    for (size_t k = 0; k < s.t.size(); ++k) {
      if (skip_row && k == bad_row) continue;
      f << s.t[k] << "," << s.ia[k] << "," << (k == bad_row && !bad_cell.empty() ? bad_cell : std::to_string(s.ib[k]))
        << "," << s.ic[k] << "," << s.valpha[k] << "," << s.vbeta[k] << "\n";
    }
    return path;
  };
  // Row 41 (0-based 40) is file line 42.
  const std::string p1 = write("bad_cell.csv", 40, "abc", false);
  const std::string e1 = error_of([&] { read_replay_input(p1); });
  EXPECT_EQ(e1.rfind(p1 + ":42: key 'i_b': ", 0), 0u) << e1;
  const std::string p2 = write("empty_cell.csv", 40, " ", false);
  const std::string e2 = error_of([&] { read_replay_input(p2); });
  EXPECT_EQ(e2, p2 + ":42: key 'i_b': empty or non-finite cell") << e2;
  const std::string p3 = write("gap.csv", 40, "", true);
  const std::string e3 = error_of([&] { read_replay_input(p3); });
  std::printf("gap: %s\n", e3.c_str());
  EXPECT_EQ(e3.rfind(p3 + ":42: key 't': sample period", 0), 0u) << e3;
}

// ---- the command-line tool ----

int run_tool(const std::string& args, std::string* output = nullptr) {
  const std::string log = tmp("tool_output.txt");
  const std::string cmd = std::string(AFO_REPLAY_BIN) + " " + args + " > '" + log + "' 2>&1";
  const int status = std::system(cmd.c_str());
  if (output) {
    std::ifstream f(log);
    std::stringstream ss;
    ss << f.rdbuf();
    *output = ss.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Replay, ToolRunsAndRejects) {
  const afo::cfg::MotorParams m = afo::cfg::paper_motor();
  const Synthetic s = steady_state(m, 70.0, 0.75, 1e-4, 12000);
  const std::string path = tmp("tool_in.csv");
  {
    std::ofstream f(path);
    f.precision(9);
    f << "t,i_a,i_b,i_c,v_alpha,v_beta,omega_m\n";
    for (size_t k = 0; k < s.t.size(); ++k)
      f << s.t[k] << "," << s.ia[k] << "," << s.ib[k] << "," << s.ic[k] << "," << s.valpha[k] << "," << s.vbeta[k] << ","
        << s.omega_m[k] << "\n";
  }
  const std::string out = tmp("tool_out.csv");
  std::string text;
  EXPECT_EQ(run_tool("'" + path + "' --motor '" + src("motors/paper_250w.toml") + "' --out '" + out + "' --from 0.8", &text), 0)
      << text;
  std::printf("%s", text.c_str());
  EXPECT_NE(text.find("max |omega_hat_replay - omega_m|"), std::string::npos) << text;
  const Trace o = read_trace(out);
  EXPECT_EQ(o.names, (std::vector<std::string>{"t", "omega_m", "omega_hat_replay", "psi_r_hat", "rs_hat"}));
  EXPECT_EQ(o.rows(), s.t.size());
  EXPECT_NEAR(o.col("omega_hat_replay").back(), 70.0, 0.05);

  // Missing column: exit 2, message names file and column.
  const std::string bad = tmp("tool_bad.csv");
  {
    std::ofstream f(bad);
    f << "t,i_a,i_b,i_c,v_alpha\n0,0,0,0,0\n0.0001,0,0,0,0\n0.0002,0,0,0,0\n";
  }
  EXPECT_EQ(run_tool("'" + bad + "' --motor '" + src("motors/paper_250w.toml") + "'", &text), 2);
  EXPECT_NE(text.find(bad + ":1: missing column 'v_beta'"), std::string::npos) << text;
  // Neither --motor nor --scenario.
  EXPECT_EQ(run_tool("'" + path + "'", &text), 2) << text;
}

}  // namespace
