#include "hal_host/estimator_replay.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>

#include "config/config_error.h"
#include "estimator_research/research_laws.h"
#include "control/transforms.h"
#include "estimator/adaptive_flux_observer.h"
#include "hal_host/trace_stats.h"

namespace afo::host {

using afo::cfg::ConfigError;

namespace {

// File line of each data row (read_trace skips '#' lines and empty lines); row + 2 if unreadable.
class LineMap {
 public:
  explicit LineMap(const std::string& path) : path_(path) {}
  int line(size_t row) {
    if (!loaded_) load();
    return row < lines_.size() ? lines_[row] : static_cast<int>(row) + 2;
  }

 private:
  void load() {
    loaded_ = true;
    std::ifstream in(path_);
    std::string s;
    int n = 0;
    if (!std::getline(in, s)) return;
    n = 1;
    while (std::getline(in, s)) {
      ++n;
      if (s.empty() || s[0] == '#') continue;
      lines_.push_back(n);
    }
  }
  std::string path_;
  bool loaded_ = false;
  std::vector<int> lines_;
};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

ReplayInput replay_input(const Trace& trace, const std::string& path, ReplayVoltage voltage) {
  ReplayInput in;
  in.source = path;
  LineMap lines(path);
  const auto missing = [&](const std::string& what) {
    std::string have;
    for (const auto& n : trace.names) have += (have.empty() ? "" : ",") + n;
    return ConfigError(path, 1, "", "missing column " + what + " (the header has: " + have +
                                         "; required columns: docs/tools.md, afodrive-replay)");
  };
  // A required column, every cell finite.
  const auto column = [&](const std::string& name) -> const std::vector<double>& {
    if (!trace.has(name)) throw missing("'" + name + "'");
    const std::vector<double>& v = trace.col(name);
    for (size_t k = 0; k < v.size(); ++k)
      if (!std::isfinite(v[k])) throw ConfigError(path, lines.line(k), name, "empty or non-finite cell");
    return v;
  };

  in.t = column("t");
  const size_t n = in.t.size();
  if (n < 3) throw ConfigError(path, 0, "", "trace has " + std::to_string(n) + " data rows; replay needs at least 3");

  // Currents.
  if (trace.has("i_a") && trace.has("i_b")) {
    const auto& a = column("i_a");
    const auto& b = column("i_b");
    const bool three = trace.has("i_c");
    const std::vector<double> none;
    const auto& c = three ? column("i_c") : none;
    in.current_columns = three ? "i_a,i_b,i_c" : "i_a,i_b (i_c = -i_a - i_b)";
    in.i_alpha.resize(n);
    in.i_beta.resize(n);
    for (size_t k = 0; k < n; ++k) {
      const double ic = three ? c[k] : -a[k] - b[k];
      in.i_alpha[k] = (2.0 / 3.0) * (a[k] - 0.5 * (b[k] + ic));
      in.i_beta[k] = (b[k] - ic) / std::sqrt(3.0);
    }
  } else if (trace.has("i_alpha") && trace.has("i_beta")) {
    in.i_alpha = column("i_alpha");
    in.i_beta = column("i_beta");
    in.current_columns = "i_alpha,i_beta";
  } else {
    throw missing(trace.has("i_a") ? "'i_b' (currents: i_a,i_b[,i_c] or i_alpha,i_beta)"
                                   : "'i_a' (currents: i_a,i_b[,i_c] or i_alpha,i_beta)");
  }

  // Voltages: the average over [t, t + dt].
  const bool have_ab = trace.has("v_alpha") && trace.has("v_beta");
  const bool use_ab = voltage == ReplayVoltage::alpha_beta || (voltage == ReplayVoltage::automatic && have_ab);
  if (use_ab) {
    if (voltage == ReplayVoltage::automatic || have_ab) {
      in.v_alpha = column("v_alpha");
      in.v_beta = column("v_beta");
    } else {
      throw missing(trace.has("v_alpha") ? "'v_beta'" : "'v_alpha'");
    }
    in.voltage_columns = "v_alpha,v_beta";
  } else {
    if (voltage == ReplayVoltage::automatic) {
      for (const char* c : {"duty_a", "duty_b", "duty_c", "vdc"})
        if (!trace.has(c))
          throw missing(std::string("'") + (trace.has("v_alpha") ? "v_beta" : "v_alpha") +
                        "' (voltages: v_alpha,v_beta or duty_a,duty_b,duty_c with vdc; no '" + c + "' either)");
    }
    const auto& da = column("duty_a");
    const auto& db = column("duty_b");
    const auto& dc = column("duty_c");
    const auto& vdc = column("vdc");
    in.voltage_columns = "duty_a,duty_b,duty_c,vdc";
    in.v_alpha.resize(n);
    in.v_beta.resize(n);
    for (size_t k = 0; k < n; ++k) {
      for (const auto* d : {&da, &db, &dc})
        if ((*d)[k] < -1e-6 || (*d)[k] > 1.0 + 1e-6)
          throw ConfigError(path, lines.line(k), d == &da ? "duty_a" : d == &db ? "duty_b" : "duty_c",
                            "duty " + fmt("%g", (*d)[k]) + " outside [0, 1]");
      // Pole voltages d vdc; the common mode drops out of the Clarke transform.
      const double va = da[k] * vdc[k], vb = db[k] * vdc[k], vc = dc[k] * vdc[k];
      in.v_alpha[k] = (2.0 / 3.0) * (va - 0.5 * (vb + vc));
      in.v_beta[k] = (vb - vc) / std::sqrt(3.0);
    }
  }

  // Speeds, optional.
  if (trace.has("omega_m")) in.omega_m = column("omega_m");
  if (trace.has("omega_hat_obs")) {
    const auto& v = trace.col("omega_hat_obs");
    if (std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) in.omega_hat_obs = v;
  }

  // Uniform sample period.
  in.dt = (in.t.back() - in.t.front()) / static_cast<double>(n - 1);
  for (size_t k = 1; k < n; ++k) {
    const double d = in.t[k] - in.t[k - 1];
    if (!(d > 0.0)) throw ConfigError(path, lines.line(k), "t", "time not strictly increasing (" + fmt("%.9g", in.t[k - 1]) +
                                                                    " then " + fmt("%.9g", in.t[k]) + ")");
    if (std::fabs(d - in.dt) > 0.01 * in.dt)
      throw ConfigError(path, lines.line(k), "t",
                        "sample period " + fmt("%.6g", d) + " s differs by more than 1 % from the trace's mean " +
                            fmt("%.6g", in.dt) + " s: replay needs one row per control period, without gaps or a "
                            "changing rate");
  }
  return in;
}

ReplayInput read_replay_input(const std::string& path, ReplayVoltage voltage) {
  return replay_input(read_trace(path), path, voltage);
}

double observer_step_norm(const afo::fw::DriveParams<float>& p, const afo::fw::DriveConfig& c) {
  const float speed = c.motor.max_speed * static_cast<float>(c.motor.pole_pairs) / p.base.speed;
  double worst = 0.0;
  for (float s : {speed, 0.0f, -speed}) {
    // The series of observer_step propagates the model part A_hat alone (the correction is held
    // over the step), so its accuracy is set by A_hat's eigenvalues, not by those of A_hat + K C
    // (a gain that places the error poles at real values, as the published design does, would
    // hide the rotation omega_r h).
    const auto f = afo::est::detail::observer_matrix(p.observer, s, p.rs_nominal);
    using C = std::complex<double>;
    const C f11(f.f11.re - f.gain.current_row.re, f.f11.im - f.gain.current_row.im), f12(f.f12.re, f.f12.im),
        f21(f.f21.re - f.gain.flux_row.re, f.f21.im - f.gain.flux_row.im), f22(f.f22.re, f.f22.im);
    const C tr = f11 + f22, det = f11 * f22 - f12 * f21;
    const C root = std::sqrt(tr * tr / 4.0 - det);
    worst = std::max({worst, std::abs(tr / 2.0 + root), std::abs(tr / 2.0 - root)});
  }
  return worst;
}

afo::fw::DriveParams<float> make_replay_params(const afo::fw::DriveConfig& config, const ReplayInput& in,
                                                const ReplayOptions& o, double* step_norm) {
  afo::fw::DriveConfig c = config;
  c.board.pwm_frequency = static_cast<float>(1.0 / in.dt);
  const afo::fw::DriveParams<float> p = afo::fw::make_drive_params<float>(c);
  const double norm = observer_step_norm(p, c);
  if (step_norm) *step_norm = norm;
  if (o.allow_slow) return p;
  const std::string full_rate =
      ": the estimator needs a full-rate trace, one row per control period, whose v_alpha/v_beta (or duties) are the "
      "average over [t, t + dt] (a trace decimated by the logger, e.g. the 1 ms traces of tests/traces, cannot be "
      "replayed); --allow-slow runs it anyway";
  if (o.control_period > 0.0 && in.dt > 1.01 * o.control_period)
    throw ConfigError(in.source, 0, "t",
                      "sample period " + fmt("%.6g", in.dt * 1e3) + " ms is longer than the drive's control period " +
                          fmt("%.6g", o.control_period * 1e3) + " ms (trace decimated by " +
                          fmt("%.3g", in.dt / o.control_period) + ")" + full_rate);
  if (norm > o.max_step_norm)
    throw ConfigError(in.source, 0, "t",
                      "sample period " + fmt("%.6g", in.dt * 1e3) + " ms (" + fmt("%.6g", 1.0 / in.dt) +
                          " Hz) is too long for the estimator's discretisation (|lambda h| = " + fmt("%.3g", norm) +
                          " at the top speed, limit " + fmt("%.3g", o.max_step_norm) + ")" + full_rate);
  return p;
}

ReplayResult run_replay(const afo::fw::DriveConfig& config, const ReplayInput& in, const ReplayOptions& o) {
  namespace est = afo::est;
  namespace num = afo::num;
  using Cf = num::Complex<float>;
  ReplayResult r;
  const afo::fw::DriveParams<float> p = make_replay_params(config, in, o, &r.step_norm);
  const afo::fw::PerUnitBase& b = p.base;
  r.dt = in.dt;

  // The product's estimator laws, or the gain design the options select (estimator/research/).
  est::research::ResearchOptions research;
  if (o.gain_design >= 0) research.gain_design = static_cast<int16_t>(o.gain_design);
  const float i_mag = config.motor.rated_flux / config.motor.lm / b.current;
  const est::research::SelectableLaws<float> laws =
      est::research::make_selectable_laws<float>(research, static_cast<float>(in.dt), b.impedance, 0.01f * i_mag * i_mag);
  est::ObserverState<float> s;
  est::observer_reset(p.observer, s, p.rs_initial);
  const float flux_on = static_cast<float>(o.speed_start_flux_rel * config.motor.rated_flux / b.flux);
  const float filter = static_cast<float>(std::min(1.0, in.dt / std::max(o.stator_frequency_filter, 1e-9)));
  bool speed_on = false;
  float omega_e = 0.0f;  // stator frequency from the rotation of lam_hat, filtered [pu]
  float i_q = 0.0f;      // measured current orthogonal to lam_hat [pu]
  const size_t n = in.t.size();
  r.t.reserve(n);
  r.omega_hat.reserve(n);
  r.psi_r_hat.reserve(n);
  r.rs_hat.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    est::ObserverInputs<float> oin;
    oin.i_meas = Cf(static_cast<float>(in.i_alpha[k] / b.current), static_cast<float>(in.i_beta[k] / b.current));
    oin.v_applied = Cf(static_cast<float>(in.v_alpha[k] / b.voltage), static_cast<float>(in.v_beta[k] / b.voltage));
    // Rs gate inputs of the previous period, as the firmware gives them (drive.h, control_step).
    oin.torque_current = i_q;
    oin.stator_frequency = omega_e;
    oin.adapt_speed = speed_on;
    oin.adapt_rs = o.rs_adaptation && speed_on && in.t[k] >= o.rs_start;
    const Cf lam_before = s.lam_hat;
    est::observer_step_with(laws, p.observer, s, oin);
    if (s.fault != est::kEstimatorOk) {
      r.fault = static_cast<int>(s.fault);
      r.fault_time = in.t[k];
      break;
    }
    const float lam2 = num::norm2(s.lam_hat);
    if (!speed_on && lam2 >= flux_on * flux_on) {
      speed_on = true;
      r.speed_adaptation_start = in.t[k];
    }
    if (speed_on) {
      const float lam_abs = std::sqrt(num::norm2(lam_before));
      if (lam_abs > 0.0f) i_q = num::cross(oin.i_meas, lam_before) / lam_abs;
      const float turn = std::atan2(num::cross(s.lam_hat, lam_before), num::dot(s.lam_hat, lam_before));
      omega_e += filter * (turn / p.observer.model.speed_to_step - omega_e);
    }
    r.t.push_back(in.t[k]);
    r.omega_hat.push_back(static_cast<double>(s.speed.estimate) * b.mech_speed);
    r.psi_r_hat.push_back(std::sqrt(static_cast<double>(lam2)) * b.flux);
    r.rs_hat.push_back(static_cast<double>(s.rs.estimate) * b.impedance);
  }
  const size_t m = r.t.size();
  if (!in.omega_m.empty()) r.omega_m.assign(in.omega_m.begin(), in.omega_m.begin() + static_cast<long>(m));
  if (!in.omega_hat_obs.empty())
    r.omega_hat_obs.assign(in.omega_hat_obs.begin(), in.omega_hat_obs.begin() + static_cast<long>(m));
  return r;
}

ReplayStats replay_stats(const ReplayResult& r, double from, bool against_firmware, double window) {
  ReplayStats st;
  const std::vector<double>& ref = against_firmware ? r.omega_hat_obs : r.omega_m;
  if (ref.empty() || r.t.empty()) return st;
  Trace tr;
  tr.names = {"t", "ref", "hat"};
  tr.cols["t"] = r.t;
  tr.cols["ref"] = ref;
  tr.cols["hat"] = r.omega_hat;
  const Trace c = smooth_trace(tr, window);
  const auto& t = c.col("t");
  const auto& a = c.col("ref");
  const auto& h = c.col("hat");
  double sum = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < from) continue;
    const double e = std::fabs(h[k] - a[k]);
    st.max_abs_err = std::max(st.max_abs_err, e);
    sum += e;
    ++st.samples;
  }
  if (st.samples) st.mean_abs_err = sum / static_cast<double>(st.samples);
  return st;
}

void write_replay(const ReplayResult& r, const std::string& path) {
  const bool ref = !r.omega_m.empty();
  std::vector<std::string> cols = {"t"};
  if (ref) cols.push_back("omega_m");
  for (const char* c : {"omega_hat_replay", "psi_r_hat", "rs_hat"}) cols.push_back(c);
  TraceWriter w(path, cols);
  for (size_t k = 0; k < r.t.size(); ++k) {
    std::vector<double> row = {r.t[k]};
    if (ref) row.push_back(r.omega_m[k]);
    row.push_back(r.omega_hat[k]);
    row.push_back(r.psi_r_hat[k]);
    row.push_back(r.rs_hat[k]);
    w.row(row);
  }
  w.close();
}

}  // namespace afo::host
