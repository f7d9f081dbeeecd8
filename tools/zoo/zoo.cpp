#include "zoo.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "firmware/drive_params.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "hal_host/trace_stats.h"

namespace afo::zoo {

namespace {

std::string fmt(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

std::string fmt4(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// A speed-reference profile built segment by segment: ramps at a stated acceleration, holds.
struct ProfileBuilder {
  std::vector<double> times{0.0}, values{0.0};
  double t = 0.0, w = 0.0;
  std::vector<double>* changes;
  // Ramp to w1 at |accel| [rad/s^2], the ramp's end is a change.
  void ramp(double w1, double accel) {
    const double dt = std::max(0.02, std::fabs(w1 - w) / accel);
    if (times.back() != t) {
      times.push_back(t);
      values.push_back(w);
    }
    t += dt;
    times.push_back(t);
    values.push_back(w1);
    w = w1;
    changes->push_back(t);
  }
  std::string toml() const {
    std::string s = "[speed_reference]\ninterpolation = \"linear\"\ntimes = [";
    for (size_t k = 0; k < times.size(); ++k) s += (k ? ", " : "") + fmt(times[k]);
    s += "]\nvalues = [";
    for (size_t k = 0; k < values.size(); ++k) s += (k ? ", " : "") + fmt(values[k]);
    return s + "]\n";
  }
};

double round_up(double v, double step) { return std::ceil(v / step - 1e-9) * step; }

}  // namespace

const std::vector<Kind>& all_kinds() {
  static const std::vector<Kind> k = {Kind::fig12_reversal,  Kind::fig14_load_step, Kind::rated_reversal,
                                      Kind::regen_low_speed, Kind::field_weakening, Kind::loaded_start};
  return k;
}

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::fig12_reversal: return "fig12_reversal";
    case Kind::fig14_load_step: return "fig14_load_step";
    case Kind::rated_reversal: return "rated_reversal";
    case Kind::regen_low_speed: return "regen_low_speed";
    case Kind::field_weakening: return "field_weakening";
    case Kind::loaded_start: return "loaded_start";
  }
  return "?";
}

const char* variant_name(Variant v) { return v == Variant::ideal ? "ideal" : "realistic"; }

MotorRatings motor_ratings(const std::string& motor_path) {
  MotorRatings r;
  r.path = std::filesystem::absolute(motor_path).lexically_normal().string();
  r.name = std::filesystem::path(motor_path).stem().string();
  r.motor = afo::cfg::load_motor_file(r.path);
  r.torque = r.motor.rated_torque;
  // Rated speed: the nameplate's, else synchronous speed less the slip of the rated torque at
  // rated flux (omega_slip = Rr T / (1.5 p lam^2), docs/equations.md 8.4): the nameplate power
  // over the torque is not used, since a file may round them inconsistently (the paper's 250 W
  // and 1.5 N m would give 167 rad/s, above its 157 rad/s synchronous speed).
  const auto& mp = r.motor;
  const double slip_e = mp.rr * mp.rated_torque / (1.5 * mp.pole_pairs * mp.rated_flux * mp.rated_flux);
  r.speed = mp.rated_speed ? *mp.rated_speed
                           : (2.0 * 3.14159265358979323846 * mp.rated_frequency - slip_e) / mp.pole_pairs;
  r.vdc = std::sqrt(2.0) * r.motor.rated_voltage_ll_rms;
  r.current_full_scale = 2.0 * r.motor.max_current;
  r.vdc_full_scale = round_up(1.5 * r.vdc, 50.0);
  return r;
}

// The scaling rules (docs/results.md, "Motor zoo"). Speeds mechanical.
//  - The brake is released, and the reference starts, when the drive has calibrated (256 ISRs)
//    and magnetised (the firmware's magnetise_time), plus 0.1 s.
//  - A reference change is a ramp at half the rated torque's acceleration, T_rated / (2 J) (the
//    torque limit is 2 T_rated, so the loaded ramps keep a margin of at least T_rated / 2), and
//    at a quarter of it in field weakening, where the current limit leaves less torque; at least
//    20 ms. A load step is a step.
//  - After each change the reference holds for 2 s: 1 s to settle, then 1 s of statistics.
Case make_case(const MotorRatings& m, Kind kind, Variant variant, int seed, const std::string& dir,
               double magnetise_time, const std::vector<std::string>& overrides) {
  Case c;
  c.motor = &m;
  c.kind = kind;
  c.variant = variant;
  c.seed = seed;
  c.name = m.name + "_" + kind_name(kind) + "_" + variant_name(variant);
  if (variant == Variant::realistic) c.name += "_s" + std::to_string(seed);
  c.scenario_path = dir + "/" + c.name + ".toml";

  const double pwm = 10e3;
  const double t0 = 256.0 / pwm + magnetise_time + 0.1;
  const double hold = 2.0;
  const double wr = m.speed, tr = m.torque, j = m.motor.inertia;
  const double accel = 0.5 * tr / j;
  ProfileBuilder p;
  p.changes = &c.changes;
  p.t = t0;
  std::string loads;
  const auto constant_load = [&](double torque) {
    loads += "[[load]]\nkind = \"constant\"\ntorque = " + fmt(torque) + "\n\n";
  };
  std::string description;
  switch (kind) {
    case Kind::fig12_reversal: {
      const double w = 0.02 * wr;
      description = "Fig. 12 scaled: +2 % -> -2 % -> +2 % of rated speed, 50 % rated load";
      constant_load(0.5 * tr);
      p.ramp(w, accel);
      p.t += hold;
      p.ramp(-w, accel);
      p.t += hold;
      p.ramp(w, accel);
      p.t += hold;
      break;
    }
    case Kind::fig14_load_step: {
      description = "Fig. 14 scaled: zero speed, load 20 % -> 100 % of rated torque";
      constant_load(0.2 * tr);
      c.changes.push_back(t0);
      const double t_step = t0 + hold;
      loads += "[[load]]\nkind = \"step\"\ntorque = " + fmt(0.8 * tr) + "\ntime = " + fmt(t_step) + "\n\n";
      c.changes.push_back(t_step);
      p.t = t_step + hold;
      break;
    }
    case Kind::rated_reversal: {
      description = "rated-load reversal through zero: +100 % -> -100 % of rated speed, rated load";
      constant_load(tr);
      p.ramp(wr, accel);
      p.t += hold;
      const double t_rev = p.t;
      p.ramp(-wr, accel);
      // |omega_ref| <= 10 % of rated speed on the way through zero
      const double dt = p.t - t_rev;
      c.zero_crossing_t0 = t_rev + dt * 0.45;
      c.zero_crossing_t1 = t_rev + dt * 0.55;
      p.t += hold;
      break;
    }
    case Kind::regen_low_speed: {
      description = "regeneration at 5 % of rated speed, overhauling rated load";
      constant_load(-tr);
      p.ramp(0.05 * wr, accel);
      p.t += hold;
      break;
    }
    case Kind::field_weakening: {
      description = "field weakening to 1.5 x rated speed at rated power (load 2/3 rated torque)";
      constant_load(tr / 1.5);
      p.ramp(1.5 * wr, 0.5 * accel);
      p.t += hold;
      break;
    }
    case Kind::loaded_start: {
      description = "start with rated load applied at brake release, to 50 % of rated speed";
      constant_load(tr);
      p.ramp(0.5 * wr, accel);
      p.t += hold;
      break;
    }
  }
  c.duration = p.t;

  std::ostringstream s;
  s << "# Generated by afodrive-zoo from " << m.path << " (scaling rules: docs/results.md, \"Motor zoo\").\n"
    << "# Rerun: afodrive-hil " << c.scenario_path << "\n"
    << "[scenario]\nname = \"" << c.name << "\"\ndescription = \"" << description << "\"\n"
    << "motor = \"" << m.path << "\"\nduration = " << fmt(c.duration) << "\nmode = \"sensorless\"\n\n";
  s << "[inverter]\n";
  if (variant == Variant::ideal) s << "model = \"averaged\"\n";
  else s << "model = \"switching\"\ndead_time = 1.0e-6\n";
  s << "pwm_frequency = " << fmt(pwm) << "\nvdc = " << fmt(m.vdc) << "\n\n";
  s << "[sensors]\n";
  if (variant == Variant::ideal) s << "ideal = true\n";
  s << "adc_bits = 12\ncurrent_full_scale = " << fmt(m.current_full_scale) << "\nvdc_full_scale = " << fmt(m.vdc_full_scale)
    << "\n";
  if (variant == Variant::realistic)
    s << "current_noise_counts = 1.0\ncurrent_offset_counts = [3.0, -2.0, 1.5]\ncurrent_gain_error = [0.002, -0.001, 0.0]\n"
      << "noise_seed = " << seed << "\n";
  s << "\n[mechanics]\nbrake_release = " << fmt(t0) << "\n\n";
  s << p.toml() << "\n" << loads;
  s << "[estimator]\ngain_design = \"stabilised\"\nrs_adaptation_start = " << fmt(t0) << "\n\n";
  s << "[log]\ndecimation = 10\n";
  std::string text = s.str();
  for (const std::string& o : overrides) {
    const size_t dot = o.find('.'), eq = o.find('=');
    if (dot == std::string::npos || eq == std::string::npos || eq < dot)
      throw std::invalid_argument("override '" + o + "' must read table.key=value");
    const std::string table = "[" + o.substr(0, dot) + "]\n", line = o.substr(dot + 1, eq - dot - 1) + " = " + o.substr(eq + 1) + "\n";
    const size_t at = text.find(table);
    if (at == std::string::npos) text += "\n" + table + line;
    else text.insert(at + table.size(), line);
  }
  std::filesystem::create_directories(dir);
  std::ofstream(c.scenario_path) << text;
  if (kind == Kind::field_weakening) {
    // The flux that puts the steady voltage at 1.5 x rated speed and the load on the flux
    // reference's target (flux_reference.h: voltage_margin of the circle), by bisection.
    const afo::host::Scenario sc = afo::host::load_scenario(c.scenario_path);
    const afo::fw::DriveParams<float> dp = afo::fw::make_drive_params<float>(sc.drive);
    const afo::fw::MotorConfig& fm = sc.drive.motor;
    c.fw_voltage = m.vdc / std::sqrt(3.0) * sc.drive.control.voltage_margin * static_cast<double>(dp.flux_ref.voltage_margin);
    const double te = tr / 1.5 + m.motor.friction_torque(1.5 * wr);
    // |v|(lam) falls (less torque current) then rises (more back-EMF): the design is the largest
    // flux with |v| on the target, between the minimum of |v| and rated flux.
    const auto v_of = [&](double lam) {
      const double slip = fm.rr * te / (1.5 * fm.pole_pairs * lam * lam);
      const double we = fm.pole_pairs * 1.5 * wr + slip;
      return static_cast<double>(
          afo::fw::detail::steady_voltage(fm, static_cast<float>(lam), static_cast<float>(te), static_cast<float>(we)));
    };
    double a = 0.05 * fm.rated_flux, b = fm.rated_flux;
    for (int it = 0; it < 80; ++it) {  // golden-section search of the minimum
      const double x1 = b - 0.618 * (b - a), x2 = a + 0.618 * (b - a);
      if (v_of(x1) < v_of(x2)) b = x2;
      else a = x1;
    }
    double lo = 0.5 * (a + b), hi = fm.rated_flux;
    for (int it = 0; it < 60; ++it) {
      const double lam = 0.5 * (lo + hi);
      if (v_of(lam) < c.fw_voltage) lo = lam;
      else hi = lam;
    }
    c.fw_flux_design = 0.5 * (lo + hi);
  }
  return c;
}

Limits limits_for(const Case& c) {
  Limits l;
  const double w = c.motor->speed;
  l.steady = (c.variant == Variant::ideal ? 0.002 : 0.005) * w;
  l.zero_crossing = 0.005 * w;
  l.zero_hold = 0.005 * w;
  return l;
}

Row run_case(const Case& c, bool fixed_point) {
  Row r;
  r.motor = c.motor->name;
  r.scenario = kind_name(c.kind);
  r.variant = variant_name(c.variant);
  r.seed = c.variant == Variant::realistic ? c.seed : 0;
  r.fixed_point = fixed_point;
  r.rated_speed = c.motor->speed;
  r.limits = limits_for(c);
  const auto t_start = std::chrono::steady_clock::now();
  afo::host::Trace tr;
  try {
    afo::host::Scenario s = afo::host::load_scenario(c.scenario_path);
    s.log_decimation = 1;  // full-rate samples for the statistics
    const auto& names = afo::host::trace_columns();
    const auto col = [&](const char* n) {
      return static_cast<size_t>(std::find(names.begin(), names.end(), n) - names.begin());
    };
    const size_t c_t = col("t"), c_ref = col("omega_ref"), c_m = col("omega_m"), c_hat = col("omega_hat"),
                 c_f = col("fault"), c_psi = col("psi_r_true"), c_va = col("v_alpha"), c_vb = col("v_beta");
    std::vector<double>*t = &tr.cols["t"], *ref = &tr.cols["omega_ref"], *wm = &tr.cols["omega_m"],
                       *wh = &tr.cols["omega_hat"], *f = &tr.cols["fault"], *psi = &tr.cols["psi_r_true"],
                       *vm = &tr.cols["v_mag"];
    tr.cols["rs_hat"];
    tr.cols["rs_true"];
    const auto on_row = [&](const std::vector<double>& row) {
      t->push_back(row[c_t]);
      ref->push_back(row[c_ref]);
      wm->push_back(row[c_m]);
      wh->push_back(row[c_hat]);
      f->push_back(row[c_f]);
      psi->push_back(row[c_psi]);
      vm->push_back(std::hypot(row[c_va], row[c_vb]));
    };
    afo::host::RunSummary sum;
    if (fixed_point) {
      afo::host::FixedHilSimulation sim(s);
      sum = sim.run(nullptr, on_row);
    } else {
      afo::host::HilSimulation sim(s);
      sum = sim.run(nullptr, on_row);
    }
    r.fault = sum.fault;
    r.fault_time = sum.fault_time;
    tr.cols["rs_hat"].assign(t->size(), 1.0);
    tr.cols["rs_true"].assign(t->size(), 1.0);
  } catch (const std::exception& e) {
    r.fault = -1;
    r.error = e.what();
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::string miss;
  const auto add_miss = [&](const std::string& m) { miss += (miss.empty() ? "" : "; ") + m; };
  if (r.fault != 0) add_miss(r.fault < 0 ? "run failed: " + r.error : "trip " + std::to_string(r.fault));
  if (r.fault == 0) {
    using afo::host::WindowExpr;
    using afo::host::WindowOp;
    const afo::host::Trace sm = afo::host::smooth_trace(tr, 0.01);
    const auto& t = sm.col("t");
    const auto mean_in = [&](const std::string& name, double a, double b) {
      double s = 0.0;
      size_t n = 0;
      const auto& v = sm.col(name);
      for (size_t i = 0; i < t.size(); ++i)
        if (t[i] >= a && t[i] <= b) {
          s += v[i];
          ++n;
        }
      return n ? s / static_cast<double>(n) : NAN;
    };
    for (size_t k = 0; k < c.changes.size(); ++k) {
      const double a = c.changes[k] + 1.0;
      const double b = k + 1 < c.changes.size() ? c.changes[k + 1] : c.duration;
      if (!(b > a)) continue;
      // only windows where the reference holds: a change ends a ramp, the next begins after the hold
      const double b_hold = std::min(b, c.changes[k] + 2.0);
      r.err_hat = std::max(r.err_hat, window_stat(sm, a, b_hold, WindowExpr::abs_err_hat, WindowOp::mean));
      r.track = std::max(r.track, std::fabs(mean_in("omega_m", a, b_hold) - mean_in("omega_ref", a, b_hold)));
      if (c.kind == Kind::fig14_load_step)
        r.zero_hold = std::max(r.zero_hold, window_stat(sm, a, b_hold, WindowExpr::abs_omega, WindowOp::max));
    }
    if (c.kind == Kind::rated_reversal)
      r.zero_crossing = window_stat(sm, c.zero_crossing_t0, c.zero_crossing_t1, WindowExpr::abs_err_hat, WindowOp::max);
    if (c.kind == Kind::field_weakening) {
      const double a = c.changes.back() + 1.0, b = c.duration;
      r.fw_flux_rel = mean_in("psi_r_true", a, b) / c.fw_flux_design;
      r.fw_voltage_rel = mean_in("v_mag", a, b) / c.fw_voltage;
    }
    const Limits& l = r.limits;
    if (!(r.err_hat <= l.steady)) add_miss("estimate error " + fmt4(r.err_hat) + " > " + fmt4(l.steady));
    if (!(r.track <= l.steady)) add_miss("tracking error " + fmt4(r.track) + " > " + fmt4(l.steady));
    if (c.kind == Kind::rated_reversal && !(r.zero_crossing <= l.zero_crossing))
      add_miss("zero-crossing estimate error " + fmt4(r.zero_crossing) + " > " + fmt4(l.zero_crossing));
    if (c.kind == Kind::fig14_load_step && !(r.zero_hold <= l.zero_hold))
      add_miss("zero-speed hold " + fmt4(r.zero_hold) + " > " + fmt4(l.zero_hold));
    if (c.kind == Kind::field_weakening) {
      if (!(std::fabs(r.fw_flux_rel - 1.0) <= l.flux_rel))
        add_miss("flux " + fmt4(r.fw_flux_rel) + " x design (limit +-" + fmt4(l.flux_rel) + ")");
      if (!(r.fw_voltage_rel >= l.voltage_rel))
        add_miss("voltage " + fmt4(r.fw_voltage_rel) + " x the limit (< " + fmt4(l.voltage_rel) + ")");
    }
  }
  r.misses = miss;
  return r;
}

std::string csv_header() {
  return "motor,scenario,variant,seed,arithmetic,rated_speed,err_hat,track,steady_limit,zero_crossing,zero_crossing_limit,"
         "zero_hold,zero_hold_limit,fw_flux_rel,fw_voltage_rel,trip,trip_time,wall,result";
}

namespace {
std::string opt(double v) { return v < 0.0 ? "" : fmt4(v); }
const char* arith(const Row& r) { return r.fixed_point ? "fixed" : "float"; }
}  // namespace

std::string csv_row(const Row& r) {
  std::string res = r.pass() ? "pass" : "MISS: " + r.misses;
  std::replace(res.begin(), res.end(), ',', ';');
  return r.motor + "," + r.scenario + "," + r.variant + "," + std::to_string(r.seed) + "," + arith(r) + "," +
         fmt4(r.rated_speed) + "," + fmt4(r.err_hat) + "," + fmt4(r.track) + "," + fmt4(r.limits.steady) + "," +
         opt(r.zero_crossing) + "," + fmt4(r.limits.zero_crossing) + "," + opt(r.zero_hold) + "," +
         fmt4(r.limits.zero_hold) + "," + opt(r.fw_flux_rel) + "," + opt(r.fw_voltage_rel) + "," +
         std::to_string(r.fault) + "," + (r.fault > 0 ? fmt4(r.fault_time) : "") + "," + fmt4(r.wall) + "," + res;
}

std::string markdown_header() {
  return "| motor | scenario | variant | seed | arith | rated speed [rad/s] | est. error [rad/s] | tracking [rad/s] | "
         "limit [rad/s] | zero crossing [rad/s] | zero hold [rad/s] | FW flux / design | FW voltage / limit | trip | "
         "wall [s] | result |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|";
}

std::string markdown_row(const Row& r) {
  const auto dash = [](double v) { return v < 0.0 ? std::string("-") : fmt4(v); };
  return "| " + r.motor + " | " + r.scenario + " | " + r.variant + " | " + (r.seed ? std::to_string(r.seed) : "-") +
         " | " + arith(r) + " | " + fmt4(r.rated_speed) + " | " + fmt4(r.err_hat) + " | " + fmt4(r.track) + " | " +
         fmt4(r.limits.steady) + " | " + dash(r.zero_crossing) + " | " + dash(r.zero_hold) + " | " +
         dash(r.fw_flux_rel) + " | " + dash(r.fw_voltage_rel) + " | " +
         (r.fault ? std::to_string(r.fault) + " at " + fmt4(r.fault_time) + " s" : "none") + " | " + fmt4(r.wall) +
         " | " + (r.pass() ? "pass" : "**" + r.misses + "**") + " |";
}

}  // namespace afo::zoo
