#include "sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "hal_host/hil_simulation.h"
#include "hal_host/trace.h"
#include "hal_host/trace_stats.h"

namespace afo::sweep {
namespace {

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

size_t column(const std::string& name) {
  const auto& c = afo::host::trace_columns();
  const auto it = std::find(c.begin(), c.end(), name);
  if (it == c.end()) throw std::logic_error("trace column missing: " + name);
  return static_cast<size_t>(it - c.begin());
}

// Mean rotation rate of an angle sampled every period (unwrapped), [rad/s].
double mean_rate(const std::vector<double>& t, const std::vector<double>& angle) {
  if (t.size() < 2) return 0.0;
  double total = 0.0;
  for (size_t i = 1; i < angle.size(); ++i) {
    double d = angle[i] - angle[i - 1];
    d -= 2.0 * M_PI * std::floor((d + M_PI) / (2.0 * M_PI));
    total += d;
  }
  return total / (t.back() - t.front());
}

}  // namespace

double Axis::at(int i) const {
  if (points <= 1) return first;
  return first + (last - first) * static_cast<double>(i) / static_cast<double>(points - 1);
}

std::string Axis::text() const { return fmt(first) + ":" + fmt(last) + ":" + std::to_string(points); }

Axis parse_axis(const std::string& text) {
  Axis a;
  const size_t p1 = text.find(':'), p2 = p1 == std::string::npos ? p1 : text.find(':', p1 + 1);
  try {
    if (p1 == std::string::npos) {  // a single value
      size_t used = 0;
      a.first = a.last = std::stod(text, &used);
      if (used != text.size()) throw std::invalid_argument("");
      a.points = 1;
      return a;
    }
    if (p2 == std::string::npos) throw std::invalid_argument("");
    size_t u1 = 0, u2 = 0, u3 = 0;
    const std::string s1 = text.substr(0, p1), s2 = text.substr(p1 + 1, p2 - p1 - 1), s3 = text.substr(p2 + 1);
    a.first = std::stod(s1, &u1);
    a.last = std::stod(s2, &u2);
    a.points = std::stoi(s3, &u3);
    if (u1 != s1.size() || u2 != s2.size() || u3 != s3.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("axis '" + text + "': expected FIRST:LAST:POINTS (or one value)");
  }
  if (a.points < 1 || a.points > 100000) throw std::invalid_argument("axis '" + text + "': POINTS must be in [1, 100000]");
  if (!std::isfinite(a.first) || !std::isfinite(a.last)) throw std::invalid_argument("axis '" + text + "': not finite");
  return a;
}

SweepSpec make_spec(const std::string& base_path, const std::string& speeds, const std::string& loads,
                    double duration, double settle, const std::string& gain_design, double pole_factor) {
  SweepSpec s;
  s.base = afo::host::load_scenario(base_path);
  s.base_path = base_path;
  s.speeds = parse_axis(speeds);
  s.loads = parse_axis(loads);
  if (!(duration > s.brake_release)) throw std::invalid_argument("--duration must exceed the brake release (0.4 s)");
  s.duration = duration;
  s.settle = settle;
  if (!(s.stats_start() >= 0.0 && s.stats_start() < duration - 0.05))
    throw std::invalid_argument("--settle must lie in [0, duration - 0.05] s");
  if (!gain_design.empty() && gain_design != "zero" && gain_design != "pole_placement" && gain_design != "stabilised" &&
      gain_design != "published")
    throw std::invalid_argument("--gain-design must be zero, pole_placement, stabilised or published");
  s.gain_design = gain_design;
  if (pole_factor >= 0.0 && (pole_factor < 1.0 || pole_factor > 3.0))
    throw std::invalid_argument("--pole-factor must lie in [1, 3]");
  s.pole_factor = pole_factor;
  return s;
}

afo::host::Scenario case_scenario(const SweepSpec& spec, int k) {
  afo::host::Scenario s = spec.base;
  s.name = spec.base.name + "_case" + std::to_string(k);
  s.duration = spec.duration;
  s.speed_reference = afo::host::Profile{};
  s.speed_reference.points = {{0.0, spec.speed_of(k)}};
  afo::plant::LoadTerm l;
  l.kind = afo::plant::LoadTerm::Kind::constant;
  l.torque = spec.load_of(k);
  s.plant.mechanics.load = {l};
  s.plant.mechanics.brake_release = spec.brake_release;
  namespace r = afo::est::research;
  if (spec.gain_design == "zero") s.research.gain_design = r::kGainZero;
  else if (spec.gain_design == "pole_placement") s.research.gain_design = r::kGainPolePlacement;
  else if (spec.gain_design == "stabilised") s.research.gain_design = r::kGainStabilised;
  else if (spec.gain_design == "published") s.research.gain_design = r::kGainPublished;
  if (spec.pole_factor >= 0.0) s.drive.estimator.pole_factor = static_cast<float>(spec.pole_factor);
  s.log_decimation = 1;  // every period (the statistics and the angle unwrapping need them)
  return s;
}

double commanded_stator_frequency(const SweepSpec& spec, double speed, double load) {
  const afo::cfg::MotorParams& m = spec.base.plant.motor;
  const double torque = load + m.viscous_friction * speed;  // electromagnetic torque in steady state
  const double flux = spec.base.drive.motor.rated_flux;
  return m.pole_pairs * speed + m.rr * torque / (1.5 * m.pole_pairs * flux * flux);
}

bool stable_rule(const CaseResult& r) {
  return r.fault == 0 && r.mean_err_hat < kStableErrHat && r.abs_mean_track < kStableTrack;
}

CaseResult run_case(const SweepSpec& spec, int k) {
  CaseResult r;
  r.index = k;
  r.speed = spec.speed_of(k);
  r.load = spec.load_of(k);
  r.omega_e_cmd = commanded_stator_frequency(spec, r.speed, r.load);
  const auto t0 = std::chrono::steady_clock::now();
  const double ts = spec.stats_start();
  const size_t c_t = column("t"), c_ref = column("omega_ref"), c_m = column("omega_m"), c_hat = column("omega_hat"),
               c_th = column("theta_e"), c_ia = column("i_alpha"), c_ib = column("i_beta"), c_f = column("fault");
  afo::host::Trace tr;  // from 20 ms before the window (the 10 ms means need a history)
  tr.names = {"t", "omega_ref", "omega_m", "omega_hat", "fault"};
  for (const auto& n : tr.names) tr.cols[n];
  std::vector<double> tw, th, ti;  // window: t, theta_e, angle of the stator current
  try {
    afo::host::HilSimulation sim(case_scenario(spec, k));
    const afo::host::RunSummary sum = sim.run(nullptr, [&](const std::vector<double>& row) {
      const double t = row[c_t];
      if (t < ts - 0.02) return;
      tr.cols["t"].push_back(t);
      tr.cols["omega_ref"].push_back(row[c_ref]);
      tr.cols["omega_m"].push_back(row[c_m]);
      tr.cols["omega_hat"].push_back(row[c_hat]);
      tr.cols["fault"].push_back(row[c_f]);
      if (t >= ts) {
        tw.push_back(t);
        th.push_back(row[c_th]);
        ti.push_back(std::atan2(row[c_ib], row[c_ia]));
      }
    });
    r.fault = sum.fault;
    r.fault_time = sum.fault_time;
    const afo::host::Trace c = afo::host::smooth_trace(tr, 0.01);
    using afo::host::WindowExpr;
    using afo::host::WindowOp;
    const double end = spec.duration + 1.0;
    r.mean_err_hat = afo::host::window_stat(c, ts, end, WindowExpr::abs_err_hat, WindowOp::mean);
    r.max_err_hat = afo::host::window_stat(c, ts, end, WindowExpr::abs_err_hat, WindowOp::max);
    double sm = 0.0, sr = 0.0;
    size_t n = 0;
    const auto& t = tr.col("t");
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i] >= ts) {
        sm += tr.col("omega_m")[i];
        sr += tr.col("omega_ref")[i];
        ++n;
      }
    r.abs_mean_track = n ? std::fabs(sm - sr) / static_cast<double>(n) : NAN;
    r.omega_e = mean_rate(tw, ti);
    r.omega_e_hat = mean_rate(tw, th);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "afodrive-sweep: case %d (speed %g, load %g): %s\n", k, r.speed, r.load, e.what());
    r.fault = -1;
    r.mean_err_hat = r.max_err_hat = r.abs_mean_track = r.omega_e = r.omega_e_hat = NAN;
  }
  r.stable = stable_rule(r);
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::vector<CaseResult> run_sweep(const SweepSpec& spec, int shard_index, int shard_count, int jobs,
                                  const std::function<void(int, int, const CaseResult&)>& progress) {
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw std::invalid_argument("shard must be i/N with 0 <= i < N");
  std::vector<int> ks;
  for (int k = shard_index; k < spec.cases(); k += shard_count) ks.push_back(k);
  std::vector<CaseResult> out(ks.size());
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  jobs = std::min<int>(jobs, static_cast<int>(std::max<size_t>(1, ks.size())));
  std::atomic<size_t> next{0};
  std::mutex mu;
  int done = 0;
  auto worker = [&] {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= ks.size()) return;
      out[i] = run_case(spec, ks[i]);
      std::lock_guard<std::mutex> lock(mu);
      ++done;
      if (progress) progress(done, static_cast<int>(ks.size()), out[i]);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  return out;
}

std::string csv_comment(const SweepSpec& spec) {
  const afo::host::Scenario c = case_scenario(spec, 0);
  const afo::fw::DriveConfig& d = c.drive;
  static const char* designs[] = {"zero", "pole_placement", "stabilised", "published"};
  const int g = c.research.gain_design;
  return "# afodrive-sweep base=" + spec.base_path + " speeds=" + spec.speeds.text() + " loads=" + spec.loads.text() +
         " duration=" + fmt(spec.duration) + " stats_from=" + fmt(spec.stats_start()) +
         " gain_design=" + (g >= 0 && g <= 3 ? designs[g] : "?") + " pole_factor=" + fmt(d.estimator.pole_factor) +
         " cases=" + std::to_string(spec.cases());
}

std::string csv_header() {
  return "case,speed_ref,load,omega_e_cmd,omega_e,omega_e_hat,mean_abs_err_hat,max_abs_err_hat,abs_mean_track,fault,"
         "fault_time,stable";
}

std::string csv_row(const CaseResult& r) {
  return std::to_string(r.index) + "," + fmt(r.speed) + "," + fmt(r.load) + "," + fmt(r.omega_e_cmd) + "," +
         fmt(r.omega_e) + "," +
         fmt(r.omega_e_hat) + "," + fmt(r.mean_err_hat) + "," + fmt(r.max_err_hat) + "," + fmt(r.abs_mean_track) +
         "," + std::to_string(r.fault) + "," + fmt(r.fault_time) + "," + (r.stable ? "1" : "0");
}

std::string format_csv(const SweepSpec& spec, const std::vector<CaseResult>& results) {
  std::vector<const CaseResult*> v;
  for (const auto& r : results) v.push_back(&r);
  std::sort(v.begin(), v.end(), [](const CaseResult* a, const CaseResult* b) { return a->index < b->index; });
  std::string s = csv_comment(spec) + "\n" + csv_header() + "\n";
  for (const CaseResult* r : v) s += csv_row(*r) + "\n";
  return s;
}

std::string merge_csv(const std::vector<std::string>& paths) {
  if (paths.empty()) throw std::runtime_error("merge: no shard files");
  std::string comment;
  std::map<long, std::string> rows;
  long cases = -1;
  for (const std::string& p : paths) {
    std::ifstream in(p);
    if (!in) throw std::runtime_error(p + ":0: cannot be read");
    std::string line;
    int ln = 0;
    while (std::getline(in, line)) {
      ++ln;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (ln == 1) {
        if (line.rfind("# afodrive-sweep ", 0) != 0) throw std::runtime_error(p + ":1: not an afodrive-sweep CSV");
        if (comment.empty()) comment = line;
        else if (line != comment)
          throw std::runtime_error(p + ":1: a different grid or settings than " + paths[0] + "\n  " + line + "\n  " + comment);
        const size_t c = line.rfind(" cases=");
        if (c == std::string::npos) throw std::runtime_error(p + ":1: no cases= in the comment line");
        cases = std::stol(line.substr(c + 7));
        continue;
      }
      if (ln == 2) {
        if (line != csv_header()) throw std::runtime_error(p + ":2: unexpected header '" + line + "'");
        continue;
      }
      if (line.empty()) continue;
      char* end = nullptr;
      const long k = std::strtol(line.c_str(), &end, 10);
      if (end == line.c_str() || *end != ',') throw std::runtime_error(p + ":" + std::to_string(ln) + ": bad case index");
      if (k < 0 || k >= cases) throw std::runtime_error(p + ":" + std::to_string(ln) + ": case " + std::to_string(k) + " outside the grid");
      if (!rows.emplace(k, line).second)
        throw std::runtime_error(p + ":" + std::to_string(ln) + ": case " + std::to_string(k) + " is in two shards");
    }
    if (ln < 2) throw std::runtime_error(p + ":" + std::to_string(ln) + ": truncated (no header)");
  }
  if (static_cast<long>(rows.size()) != cases) {
    std::string missing;
    int shown = 0;
    for (long k = 0; k < cases && shown < 10; ++k)
      if (!rows.count(k)) {
        missing += " " + std::to_string(k);
        ++shown;
      }
    throw std::runtime_error("merge: " + std::to_string(cases - static_cast<long>(rows.size())) + " of " +
                             std::to_string(cases) + " cases missing (first:" + missing + ")");
  }
  std::string s = comment + "\n" + csv_header() + "\n";
  for (const auto& [k, line] : rows) s += line + "\n";
  return s;
}

}  // namespace afo::sweep
