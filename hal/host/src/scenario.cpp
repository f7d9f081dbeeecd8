#include "hal_host/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "config/toml_reader.h"
#include "hal_host/fixed_point_check.h"

namespace afo::host {

using afo::cfg::TableView;
using afo::cfg::TomlReader;

double Profile::at(double t) const {
  if (points.empty()) return 0.0;
  if (t <= points.front().first) return interpolation == Interpolation::step && t < points.front().first ? 0.0 : points.front().second;
  for (size_t k = 1; k < points.size(); ++k) {
    if (t < points[k].first) {
      if (interpolation == Interpolation::step) return points[k - 1].second;
      const auto& [t0, v0] = points[k - 1];
      const auto& [t1, v1] = points[k];
      return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
    }
  }
  return points.back().second;
}

namespace {

constexpr double kPi = 3.14159265358979323846;

Profile read_profile(const TableView& t) {
  Profile p;
  std::string interp = t.string_or("interpolation", "step");
  if (interp == "linear") p.interpolation = Profile::Interpolation::linear;
  else if (interp != "step") t.fail("interpolation", "must be \"step\" or \"linear\"");
  // points = [[t, value], ...]
  auto times = t.number_array("times");
  auto values = t.number_array("values");
  if (times.size() != values.size() || times.empty())
    t.fail("values", "needs one value per entry of times (got " + std::to_string(values.size()) + " values for " +
                         std::to_string(times.size()) + " times)");
  for (size_t k = 0; k < times.size(); ++k) {
    if (k > 0 && !(times[k] > times[k - 1])) t.fail("times", "must be strictly increasing");
    p.points.emplace_back(times[k], values[k]);
  }
  return p;
}

afo::plant::LoadTerm read_load(const TableView& t) {
  afo::plant::LoadTerm l;
  using K = afo::plant::LoadTerm::Kind;
  std::string kind = t.string("kind");
  if (kind == "constant") {
    l.kind = K::constant;
    l.torque = t.number("torque");
  } else if (kind == "passive") {
    l.kind = K::passive;
    l.torque = t.non_negative("torque", "N m");
    l.speed_band = t.has("speed_band") ? t.positive("speed_band", "rad/s") : 0.05;
  } else if (kind == "step") {
    l.kind = K::step;
    l.torque = t.number("torque");
    l.t_start = t.non_negative("time", "s");
  } else if (kind == "ramp") {
    l.kind = K::ramp;
    l.torque = t.number("torque");
    l.t_start = t.non_negative("t_start", "s");
    l.t_end = t.number("t_end");
    if (!(l.t_end > l.t_start)) t.fail("t_end", "must be after t_start");
  } else if (kind == "viscous") {
    l.kind = K::viscous;
    l.coefficient = t.number("coefficient");
  } else {
    t.fail("kind", "must be one of constant, passive, step, ramp, viscous");
  }
  return l;
}

int read_phase(const TableView& t, const char* key) {
  const std::string ph = t.string(key);
  if (ph == "a") return 0;
  if (ph == "b") return 1;
  if (ph == "c") return 2;
  t.fail(key, "must be \"a\", \"b\" or \"c\"");
}

// One [[fault]] table. The plant configuration must be read already (sensor bits, DC link,
// duration); load_step and rs_drift go into it.
FaultEvent read_fault(const TableView& t, Scenario& s, bool& rs_drift_given) {
  using K = FaultEvent::Kind;
  FaultEvent f;
  const std::string kind = t.string("kind");
  f.time = t.non_negative("time", "s");
  if (!(f.time < s.duration)) t.fail("time", "must be before the end of the run (scenario.duration)");
  const double full_code = std::ldexp(1.0, s.plant.sensors.adc_bits) - 1.0;
  const auto& dc = s.plant.inverter.dc;
  if (kind == "open_phase") {
    f.kind = K::open_phase;
    f.channel = read_phase(t, "phase");
  } else if (kind == "current_offset_step") {
    f.kind = K::current_offset_step;
    f.channel = read_phase(t, "channel");
    f.value = t.number("counts");
    if (std::fabs(f.value) > full_code) t.fail("counts", "must be within the ADC range (+-" + std::to_string(static_cast<long long>(full_code)) + " counts)");
  } else if (kind == "current_gain_step") {
    f.kind = K::current_gain_step;
    f.channel = read_phase(t, "channel");
    f.value = t.in_range("gain_error", -1.0, 10.0, "relative");
  } else if (kind == "adc_stuck") {
    f.kind = K::adc_stuck;
    f.channel = read_phase(t, "channel");
    if (t.has("code")) {
      const long long c = t.integer("code");
      if (c < 0 || static_cast<double>(c) > full_code)
        t.fail("code", "must be in [0, " + std::to_string(static_cast<long long>(full_code)) + "] (sensors.adc_bits)");
      f.code = static_cast<int>(c);
    }
  } else if (kind == "dc_sag" || kind == "dc_surge") {
    f.kind = kind == "dc_sag" ? K::dc_sag : K::dc_surge;
    if (dc.stiff) t.fail("kind", "acts through the finite DC link: needs inverter.dc_link.stiff = false");
    f.value = t.positive("voltage", "V");
    if (f.kind == K::dc_sag && !(f.value < dc.vdc_nominal))
      t.fail("voltage", "a sag must be below the nominal DC link (inverter.vdc)");
    if (f.kind == K::dc_surge && !(f.value > dc.vdc_nominal))
      t.fail("voltage", "a surge must be above the nominal DC link (inverter.vdc)");
    if (f.kind == K::dc_surge && !(f.value < 2.0 * dc.vdc_nominal))
      t.fail("voltage", "a surge must be below twice the nominal DC link");
  } else if (kind == "load_step") {
    f.kind = K::load_step;
    f.value = t.number("torque");
    if (f.value == 0.0) t.fail("torque", "must not be zero");
    afo::plant::LoadTerm l;
    l.kind = afo::plant::LoadTerm::Kind::step;
    l.torque = f.value;
    l.t_start = f.time;
    s.plant.mechanics.load.push_back(l);
  } else if (kind == "rs_drift") {
    f.kind = K::rs_drift;
    if (rs_drift_given) t.fail("kind", "only one Rs drift per scenario ([motor_drift] or one [[fault]] rs_drift)");
    rs_drift_given = true;
    f.value = t.in_range("rs_rel", -0.9, 10.0, "relative");
    const double ramp = t.positive("ramp_time", "s");
    s.plant.rs_drift_rel = f.value;
    s.plant.rs_drift_t0 = f.time;
    s.plant.rs_drift_t1 = f.time + ramp;
  } else if (kind == "isr_overrun") {
    f.kind = K::isr_overrun;
    // The ISR at `time` takes this long on the HAL's simulated clock (hal_host/host_hal.h).
    f.value = t.positive("duration", "s");
    if (f.value > 1.0) t.fail("duration", "must be at most 1 s (the 32-bit tick counter of the ISR deadline)");
  } else if (kind == "dc_loss") {
    // The supply is lost: the source behind the rectifier goes to 0 V, the capacitor discharges
    // into the inverter.
    f.kind = K::dc_loss;
    if (dc.stiff) t.fail("kind", "acts through the finite DC link: needs inverter.dc_link.stiff = false");
    if (!dc.rectifier) t.fail("kind", "needs the rectifier (inverter.dc_link.rectifier = true): a 0 V source without it is a short");
  } else if (kind == "current_saturation") {
    // The channel's sensor saturates: its reading is limited to +-limit (the code of that current
    // around the converter's zero code).
    f.kind = K::current_saturation;
    f.channel = read_phase(t, "channel");
    f.value = t.positive("limit", "A");
    if (!(f.value < s.plant.sensors.current_full_scale))
      t.fail("limit", "must be below the current full scale (sensors.current_full_scale)");
  } else {
    t.fail("kind", "must be one of open_phase, current_offset_step, current_gain_step, adc_stuck, dc_sag, dc_surge, "
                   "dc_loss, current_saturation, load_step, rs_drift, isr_overrun");
  }
  return f;
}

}  // namespace

const char* fault_kind_name(FaultEvent::Kind kind) {
  switch (kind) {
    case FaultEvent::Kind::open_phase: return "open_phase";
    case FaultEvent::Kind::current_offset_step: return "current_offset_step";
    case FaultEvent::Kind::current_gain_step: return "current_gain_step";
    case FaultEvent::Kind::adc_stuck: return "adc_stuck";
    case FaultEvent::Kind::dc_sag: return "dc_sag";
    case FaultEvent::Kind::dc_surge: return "dc_surge";
    case FaultEvent::Kind::load_step: return "load_step";
    case FaultEvent::Kind::rs_drift: return "rs_drift";
    case FaultEvent::Kind::isr_overrun: return "isr_overrun";
    case FaultEvent::Kind::dc_loss: return "dc_loss";
    case FaultEvent::Kind::current_saturation: return "current_saturation";
  }
  return "unknown";
}

afo::fw::DriveConfig default_drive_config(const afo::cfg::MotorParams& m, const afo::plant::PlantConfig& plant) {
  afo::fw::DriveConfig c{};
  c.mode = afo::fw::kModeSensorless;
  c.motor.rs = static_cast<float>(m.rs);
  c.motor.rr = static_cast<float>(m.rr);
  c.motor.ls = static_cast<float>(m.ls);
  c.motor.lr = static_cast<float>(m.lr);
  c.motor.lm = static_cast<float>(m.lm);
  c.motor.pole_pairs = static_cast<int16_t>(m.pole_pairs);
  c.motor.inertia = static_cast<float>(m.inertia);
  c.motor.rated_torque = static_cast<float>(m.rated_torque);
  c.motor.rated_frequency = static_cast<float>(m.rated_frequency);
  c.motor.rated_voltage_ll_rms = static_cast<float>(m.rated_voltage_ll_rms);
  c.motor.rated_flux = static_cast<float>(m.rated_flux);
  c.motor.max_current = static_cast<float>(m.max_current);
  c.motor.max_speed = static_cast<float>(m.max_speed);

  const auto& inv = plant.inverter;
  const auto& sen = plant.sensors;
  c.board.pwm_frequency = static_cast<float>(inv.pwm_frequency);
  c.board.pwm_period_counts = 5000;  // 100 MHz up-down counter at 10 kHz (C2000 ePWM)
  c.board.adc_bits = static_cast<int16_t>(sen.adc_bits);
  c.board.current_full_scale = static_cast<float>(sen.current_full_scale);
  c.board.vdc_full_scale = static_cast<float>(sen.vdc_full_scale);
  c.board.vdc_nominal = static_cast<float>(inv.dc.vdc_nominal);
  c.board.dead_time = static_cast<float>(inv.dead_time);
  c.board.device_drop = static_cast<float>(inv.device_drop);
  c.board.encoder_lines = static_cast<int16_t>(sen.encoder_lines);
  c.board.calibration_samples = 256;
  c.board.timer_frequency = 100e6f;  // the HAL's (simulated) tick counter: 100 MHz, as the C2000 ePWM time base

  // Control design targets (docs/equations.md).
  c.control.current_bandwidth = static_cast<float>(2.0 * kPi * 250.0);
  c.control.speed_bandwidth = 20.0f;
  c.control.speed_decimation = 1;
  c.control.torque_limit = static_cast<float>(2.0 * m.rated_torque);
  c.control.max_accel = 0.0f;
  c.control.magnetise_time = static_cast<float>(std::max(0.1, 8.0 * m.t_r()));
  c.control.voltage_margin = 0.95f;
  // Width of the smooth dead-time characteristic: 5 mA for the paper motor (scaled with the
  // current rating). Measured on paper_fig12/13 (realistic): 2-15 mA give 0.22-0.28 rad/s worst
  // segment error at 3 rad/s, 25 mA 0.33, 50 mA 0.40, 100 mA 0.79 (docs/results.md).
  c.control.deadtime_current_band = static_cast<float>(0.005 * m.max_current / 2.5);
  c.control.deadtime_compensation = inv.dead_time > 0.0 || inv.device_drop > 0.0;
  c.control.encoder_bandwidth = 300.0f;
  c.control.fw_design_torque = static_cast<float>(0.5 * m.rated_torque);
  // Current-sensor gain mismatch learnt from i_a + i_b + i_c = 0 (control/current_balance.h):
  // 0.5 s, slow against the current loop and the estimator, a few electrical periods at 1 Hz.
  c.control.current_balance_time = 0.5f;
  // A faster speed loop near zero speed keeps the sensorless equilibrium stable under an observer
  // Rs error (docs/equations.md, "Speed loop"), blended to the design bandwidth between 20 and 40
  // rad/s mechanical. 5 / T_r: 121 rad/s on the paper's motor, inside the window (about 100..180
  // rad/s) where tools/analysis/fig11_equilibria.py finds its +20 % Rs equilibrium stable; 41
  // rad/s on motors/generic_2p2kw.toml, whose realistic estimate is noisier (60 rad/s lost
  // control in its Fig. 12 profile). A rule fitted on two motors, not a derivation.
  c.control.speed_bandwidth_low_speed = static_cast<float>(5.0 / m.t_r());
  c.control.low_speed_limit = 20.0f;
  c.control.low_speed_blend = 20.0f;

  // Estimator (docs/equations.md).
  // Stabilised (docs/equations.md 7.3) with the low-speed speed-loop bandwidth above: that pair
  // holds Fig. 11's zero-speed equilibrium under a 20 % Rs error and keeps the regenerating band
  // within 2 rad/s electrical on 5 s cases (not on 30-60 s runs: docs/sweep.md 2.6). The published
  // gain (7.4) has no such equilibrium at +20 % Rs.
  c.estimator.gain_design = 2;
  c.estimator.pole_factor = 1.0f;
  c.estimator.slip_margin = 1.2f;
  c.estimator.order = 3;
  c.estimator.speed_kp = 300.0f;
  c.estimator.speed_ki = 30000.0f;
  c.estimator.rs_law = 1;       // decoupled (estimator/include/estimator/rs_adaptation.h)
  c.estimator.rs_kp = 0.0f;
  c.estimator.rs_ki = 5.0f;     // [1/s]: Rs time constant 0.2 s, several times slower than speed
  c.estimator.rs_min_rel = 0.5f;
  c.estimator.rs_max_rel = 2.0f;
  c.estimator.rs_enable_torque_current = static_cast<float>(0.1 * m.rated_torque / (1.5 * m.pole_pairs * m.lm / m.lr * m.rated_flux));
  c.estimator.rs_enable_stator_frequency = 1.0f;
  c.estimator.rs_initial_rel = 1.0f;
  c.estimator.rs_max_accel = 20.0f;
  c.estimator.min_flux_rel = 0.2f;
  c.estimator.max_flux_rel = 3.0f;
  c.estimator.divergence_ratio = 0.5f;
  c.estimator.divergence_time = 0.2f;

  c.protection.overcurrent = static_cast<float>(1.4 * m.max_current);
  c.protection.vdc_max = static_cast<float>(std::min(0.95 * sen.vdc_full_scale, 1.4 * inv.dc.vdc_nominal));
  c.protection.vdc_min = static_cast<float>(0.5 * inv.dc.vdc_nominal);
  c.protection.overspeed = static_cast<float>(1.2 * m.max_speed);
  c.protection.stall_speed_error = static_cast<float>(0.05 * m.max_speed);
  c.protection.stall_min_accel = 20.0f;
  c.protection.stall_time = 0.5f;
  // Open phase: 0.4 x the rated magnetising current on a phase's reference, 3 ms (docs/reliability.md).
  c.protection.open_phase_current = static_cast<float>(0.4 * m.rated_flux / m.lm);
  c.protection.open_phase_time = 3e-3f;
  // Current-sum plausibility: 5 % of the current limit (+ 5 % of the largest phase current), 1 ms.
  c.protection.current_sum_max = static_cast<float>(0.05 * m.max_current);
  c.protection.current_sum_time = 1e-3f;
  // ISR deadline: the PWM period (docs/reliability.md).
  c.protection.isr_budget = static_cast<float>(1.0 / inv.pwm_frequency);
  // Rs adaptation at its clamp for 0.5 s (docs/reliability.md).
  c.protection.rs_clamp_time = 0.5f;
  return c;
}

Scenario load_scenario(const std::string& path) {
  TomlReader doc(path);
  TableView root = doc.root();
  Scenario s;
  s.source_file = path;

  TableView sc = root.table("scenario");
  s.name = sc.string("name");
  s.description = sc.string_or("description", "");
  s.duration = sc.positive("duration", "s");
  std::string motor_file = afo::cfg::resolve_relative(path, sc.string("motor"));
  afo::cfg::MotorParams motor;
  // A regular file only: a device or a directory named here must be an error, not a hang.
  if (!std::filesystem::is_regular_file(motor_file) || !std::ifstream(motor_file).good())
    sc.fail("motor", "cannot open motor file " + motor_file + " (must be a readable regular file)");
  motor = afo::cfg::load_motor_file(motor_file);  // its errors name the motor file, line and key
  s.plant.motor = motor;
  std::string mode = sc.string_or("mode", "sensorless");

  // Inverter and DC link.
  auto& inv = s.plant.inverter;
  if (auto t = root.optional_table("inverter")) {
    std::string model = t->string_or("model", "averaged");
    if (model == "switching") inv.model = afo::plant::InverterModel::switching;
    else if (model != "averaged") t->fail("model", "must be \"averaged\" or \"switching\"");
    inv.pwm_frequency = t->has("pwm_frequency") ? t->in_range("pwm_frequency", 1e3, 50e3, "Hz") : 10e3;
    inv.dead_time = t->has("dead_time") ? t->non_negative("dead_time", "s") : 0.0;
    if (inv.dead_time * inv.pwm_frequency >= 0.1)
      t->fail("dead_time", "must be well below the PWM period (dead time >= 10 % of the period)");
    inv.device_drop = t->has("device_drop") ? t->non_negative("device_drop", "V") : 0.0;
    inv.device_resistance = t->has("device_resistance") ? t->non_negative("device_resistance", "ohm") : 0.0;
    inv.dc.vdc_nominal = t->has("vdc") ? t->positive("vdc", "V") : 537.0;
    if (auto d = t->optional_table("dc_link")) {
      inv.dc.stiff = d->boolean_or("stiff", true);
      if (d->has("capacitance")) inv.dc.capacitance = d->positive("capacitance", "F");
      if (d->has("source_resistance")) inv.dc.source_resistance = d->positive("source_resistance", "ohm");
      inv.dc.rectifier = d->boolean_or("rectifier", true);
      if (d->has("brake_resistance")) inv.dc.brake_resistance = d->non_negative("brake_resistance", "ohm");
      if (d->has("brake_on_voltage")) inv.dc.brake_on_voltage = d->positive("brake_on_voltage", "V");
    }
  }

  // Sensors.
  auto& sen = s.plant.sensors;
  if (auto t = root.optional_table("sensors")) {
    sen.ideal = t->boolean_or("ideal", false);
    long long bits = t->integer_or("adc_bits", 12);
    if (bits < 8 || bits > 16) t->fail("adc_bits", "must be in [8, 16]");
    sen.adc_bits = static_cast<int>(bits);
    if (t->has("current_full_scale")) sen.current_full_scale = t->positive("current_full_scale", "A");
    if (t->has("vdc_full_scale")) sen.vdc_full_scale = t->positive("vdc_full_scale", "V");
    sen.current_noise_counts = t->has("current_noise_counts") ? t->non_negative("current_noise_counts", "counts") : 0.0;
    sen.vdc_noise_counts = t->has("vdc_noise_counts") ? t->non_negative("vdc_noise_counts", "counts") : 0.0;
    if (t->has("current_offset_counts")) {
      auto v = t->number_array("current_offset_counts");
      if (v.size() != 3) t->fail("current_offset_counts", "needs three values (phases a, b, c)");
      for (int k = 0; k < 3; ++k) sen.current[k].offset_counts = v[k];
    }
    if (t->has("current_gain_error")) {
      auto v = t->number_array("current_gain_error");
      if (v.size() != 3) t->fail("current_gain_error", "needs three values (phases a, b, c)");
      for (int k = 0; k < 3; ++k) sen.current[k].gain_error = v[k];
    }
    long long seed = t->integer_or("noise_seed", 1);
    sen.noise_seed = static_cast<uint64_t>(seed);
    long long lines = t->integer_or("encoder_lines", 1024);
    if (lines < 16 || lines > 16384) t->fail("encoder_lines", "must be in [16, 16384]");
    sen.encoder_lines = static_cast<int>(lines);
  }
  if (sen.vdc_full_scale <= inv.dc.vdc_nominal) {
    if (auto t = root.optional_table("sensors")) t->fail("vdc_full_scale", "must exceed the nominal DC-link voltage");
    root.table("inverter").fail("vdc", "must be below the DC-link ADC full scale (sensors.vdc_full_scale, default 800 V)");
  }

  // Mechanics and load.
  if (auto t = root.optional_table("mechanics")) {
    s.plant.mechanics.imposed_speed = t->boolean_or("imposed_speed", false);
    s.plant.mechanics.initial_speed = t->number_or("initial_speed", 0.0);
    if (t->has("brake_release")) s.plant.mechanics.brake_release = t->non_negative("brake_release", "s");
  }
  for (const TableView& l : root.array_of_tables("load")) s.plant.mechanics.load.push_back(read_load(l));

  // Closed-loop default: CVODE Adams, fixed-point iteration (no Jacobian), rtol 1e-4. Against a
  // rtol 1e-11 reference over 2 s at 100 rad/s (afo_bench_plant) it is within 5e-5 A and 2e-3
  // rad/s: a fiftieth of one ADC count and a hundredth of the tightest statistic the scenarios
  // are judged by, at about 1.4x the speed of rtol 1e-5 (3.3 instead of 4.2 steps per period).
  // Tighter runs: [integrator] rtol.
  s.plant.integrator.rtol = 1e-4;
  s.plant.integrator.atol_current = 1e-5;
  s.plant.integrator.atol_flux = 1e-5;
  s.plant.integrator.atol_speed = 1e-4;
  // The switching inverter restarts CVODE at every edge (6 edges per period without dead time,
  // 12 with). At the tolerances above the local error of the restarts repeats with the PWM
  // pattern and adds up to a systematic error of the sampled current of about 1 mA
  // (0.4 of a 12-bit count at 5 A), which the low-speed estimator takes for a voltage error: at
  // 8 rad/s and -50 % load (switching, no dead time, ideal sensors) the mean speed error was
  // +0.29 rad/s, against +0.005 at the tolerances below, the same as RK4 at 1 us and as rtol 1e-8
  // (docs/results.md, "Realistic low-speed error budget"). Cost: 15-25 % more solver steps.
  if (inv.model == afo::plant::InverterModel::switching) {
    s.plant.integrator.rtol = 1e-6;
    s.plant.integrator.atol_current = 1e-6;
    s.plant.integrator.atol_flux = 1e-6;
    s.plant.integrator.atol_speed = 1e-5;
  }
  if (auto t = root.optional_table("integrator")) {
    std::string method = t->string_or("method", "cvode");
    if (method == "rk4") s.plant.integrator.method = afo::plant::Integrator::rk4;
    else if (method != "cvode") t->fail("method", "must be \"cvode\" or \"rk4\"");
    if (t->has("rtol")) s.plant.integrator.rtol = t->in_range("rtol", 1e-12, 1e-2, "-");
    if (t->has("rk4_step")) s.plant.integrator.rk4_step = t->in_range("rk4_step", 1e-8, 1e-4, "s");
    if (t->has("max_order")) {
      const long long q = t->integer("max_order");
      if (q < 1 || q > 12) t->fail("max_order", "must be in [1, 12] (Adams)");
      s.plant.integrator.max_order = static_cast<int>(q);
    }
  }
  if (auto t = root.optional_table("motor_drift")) {
    s.plant.rs_drift_rel = t->number("rs_rel");
    s.plant.rs_drift_t0 = t->non_negative("t_start", "s");
    s.plant.rs_drift_t1 = t->number("t_end");
    if (!(s.plant.rs_drift_t1 > s.plant.rs_drift_t0)) t->fail("t_end", "must be after t_start");
  }
  // The host HAL's simulated clock (hal_host/host_hal.h): every ISR takes isr_time.
  s.isr_time = 0.25 / inv.pwm_frequency;
  if (auto t = root.optional_table("timing")) {
    if (t->has("isr_time")) {
      s.isr_time = t->positive("isr_time", "s");
      if (!(s.isr_time < 1.0 / inv.pwm_frequency))
        t->fail("isr_time", "must be below the PWM period (the ISR budget); inject an overrun with [[fault]] isr_overrun");
    }
    const std::string clock = t->string_or("clock", "simulated");
    if (clock == "wall") s.wall_clock = true;
    else if (clock != "simulated") t->fail("clock", "must be \"simulated\" or \"wall\"");
  }
  // Fault injection.
  {
    bool rs_drift_given = root.optional_table("motor_drift").has_value();
    for (const TableView& f : root.array_of_tables("fault")) s.faults.push_back(read_fault(f, s, rs_drift_given));
    std::stable_sort(s.faults.begin(), s.faults.end(),
                     [](const FaultEvent& a, const FaultEvent& b) { return a.time < b.time; });
  }

  // The firmware's configuration: designed defaults, then what the file says.
  s.drive = default_drive_config(motor, s.plant);
  if (mode == "vf") s.drive.mode = afo::fw::kModeVoltsPerHertz;
  else if (mode == "current") s.drive.mode = afo::fw::kModeCurrent;
  else if (mode == "sensored") s.drive.mode = afo::fw::kModeSensored;
  else if (mode == "sensorless") s.drive.mode = afo::fw::kModeSensorless;
  else sc.fail("mode", "must be one of vf, current, sensored, sensorless");

  if (auto t = root.optional_table("mismatch")) {
    // The firmware's belief = motor file value x factor.
    auto factor = [&](const char* key) { return t->has(key) ? t->in_range(key, 0.1, 10.0, "x") : 1.0; };
    double f_rs = factor("rs"), f_rr = factor("rr"), f_lm = factor("lm");
    s.drive.motor.rs *= static_cast<float>(f_rs);
    s.drive.motor.rr *= static_cast<float>(f_rr);
    // Lm enters Ls and Lr too (the leakages are unchanged).
    const float dl = s.drive.motor.lm * static_cast<float>(f_lm - 1.0);
    s.drive.motor.lm += dl;
    s.drive.motor.ls += dl;
    s.drive.motor.lr += dl;
    if (!(s.drive.motor.lm < s.drive.motor.ls)) t->fail("lm", "makes Lm >= Ls");
  }
  if (auto t = root.optional_table("control")) {
    auto& ctl = s.drive.control;
    if (t->has("current_bandwidth")) {
      // The delay-aware design (firmware/drive_params.h) needs alpha_c < 1/(1.5 h); keep margin.
      const double limit = 0.5 / (1.5 / inv.pwm_frequency);
      ctl.current_bandwidth = static_cast<float>(t->in_range("current_bandwidth", 1.0, limit, "rad/s"));
    }
    if (t->has("speed_bandwidth")) ctl.speed_bandwidth = static_cast<float>(t->positive("speed_bandwidth", "rad/s"));
    if (t->has("speed_bandwidth_low_speed"))
      ctl.speed_bandwidth_low_speed = static_cast<float>(t->non_negative("speed_bandwidth_low_speed", "rad/s"));
    if (t->has("low_speed_limit")) ctl.low_speed_limit = static_cast<float>(t->non_negative("low_speed_limit", "rad/s"));
    if (t->has("low_speed_blend")) ctl.low_speed_blend = static_cast<float>(t->positive("low_speed_blend", "rad/s"));
    if (t->has("torque_limit")) ctl.torque_limit = static_cast<float>(t->positive("torque_limit", "N m"));
    if (t->has("max_accel")) ctl.max_accel = static_cast<float>(t->non_negative("max_accel", "rad/s^2"));
    if (t->has("magnetise_time")) {
      ctl.magnetise_time = static_cast<float>(t->positive("magnetise_time", "s"));
      // make_drive_params counts it in ISR periods (int32_t), here and in the fixed-point check.
      if (ctl.magnetise_time > 100.0f) t->fail("magnetise_time", "must be at most 100 s");
    }
    if (t->has("deadtime_compensation")) ctl.deadtime_compensation = t->boolean_or("deadtime_compensation", true);
    if (t->has("deadtime_current_band"))
      ctl.deadtime_current_band = static_cast<float>(t->positive("deadtime_current_band", "A"));
    if (t->has("current_balance_time"))
      ctl.current_balance_time = static_cast<float>(t->non_negative("current_balance_time", "s"));
    if (t->has("speed_decimation")) {
      long long d = t->integer("speed_decimation");
      if (d < 1 || d > 100) t->fail("speed_decimation", "must be in [1, 100]");
      ctl.speed_decimation = static_cast<int16_t>(d);
    }
  }
  if (auto t = root.optional_table("estimator")) {
    auto& est = s.drive.estimator;
    std::string design = t->string_or("gain_design", "stabilised");  // the product default
    if (design == "zero") est.gain_design = 0;
    else if (design == "pole_placement") est.gain_design = 1;
    else if (design == "stabilised") est.gain_design = 2;
    else if (design == "published") est.gain_design = 3;
    else t->fail("gain_design", "must be one of zero, pole_placement, stabilised, published");
    if (t->has("pole_factor")) est.pole_factor = static_cast<float>(t->in_range("pole_factor", 1.0, 3.0, "-"));
    if (t->has("order")) {
      long long o = t->integer("order");
      if (o < 1 || o > 4) t->fail("order", "must be 1 (forward Euler) to 4");
      est.order = static_cast<int16_t>(o);
    }
    if (t->has("speed_kp")) est.speed_kp = static_cast<float>(t->non_negative("speed_kp", "rad/s per A/Wb"));
    if (t->has("speed_ki")) est.speed_ki = static_cast<float>(t->positive("speed_ki", "rad/s^2 per A/Wb"));
    if (t->has("rs_law")) {
      const std::string law = t->string("rs_law");
      if (law == "popov") {
        est.rs_law = 0;
        est.rs_kp = 0.0f;
        est.rs_ki = 200.0f;  // [ohm/s] on the normalised eq. (35) signal
      } else if (law == "decoupled") {
        est.rs_law = 1;
      } else {
        t->fail("rs_law", "must be \"popov\" (eq. (35)) or \"decoupled\"");
      }
    }
    if (t->has("rs_kp")) est.rs_kp = static_cast<float>(t->non_negative("rs_kp", est.rs_law ? "-" : "ohm"));
    if (t->has("rs_ki")) est.rs_ki = static_cast<float>(t->non_negative("rs_ki", est.rs_law ? "1/s" : "ohm/s"));
    // Gains written by `afodrive-design --emit-config` (the same file a target build consumes).
    if (t->has("gains_file")) {
      const std::string gf = afo::cfg::resolve_relative(path, t->string("gains_file"));
      if (!std::filesystem::is_regular_file(gf) || !std::ifstream(gf).good())
        t->fail("gains_file", "cannot open " + gf + " (must be a readable regular file)");
      TomlReader g(gf);
      TableView gr = g.root();
      TableView obs = gr.table("observer");
      const std::string gain_name = obs.string("gain");
      if (gain_name == "zero") est.gain_design = 0;
      else if (gain_name == "pole_placement") est.gain_design = 1;
      else if (gain_name == "stabilised") est.gain_design = 2;
      else if (gain_name == "published") est.gain_design = 3;
      else obs.fail("gain", "must be one of zero, pole_placement, stabilised, published");
      est.pole_factor = static_cast<float>(obs.in_range("k", 1.0, 3.0, "-"));
      // The file gives the slip margin in rad/s electrical; the firmware holds it as a factor on
      // the slip at its torque limit and rated flux.
      const double slip_at_limit = motor.rr * s.drive.control.torque_limit /
                                   (1.5 * motor.pole_pairs * motor.rated_flux * motor.rated_flux);
      est.slip_margin = static_cast<float>(obs.positive("slip_margin", "rad/s electrical") / slip_at_limit);
      TableView sa = gr.table("speed_adaptation");
      est.speed_kp = static_cast<float>(sa.positive("kp", "rad/s per A/Wb"));
      est.speed_ki = static_cast<float>(sa.positive("ki", "rad/s^2 per A/Wb"));
      if (!sa.boolean_or("normalised", true)) sa.fail("normalised", "the firmware normalises eps by |lam_hat|^2");
      if (auto rs = gr.optional_table("rs_adaptation")) rs->boolean_or("enabled", false);
      g.reject_unread_keys();
    }
    if (t->has("rs_max_accel")) est.rs_max_accel = static_cast<float>(t->positive("rs_max_accel", "rad/s^2"));
    s.rs_adaptation_start = t->number_or("rs_adaptation_start", -1.0);
  }
  if (auto t = root.optional_table("mismatch"); t && t->has("rs"))
    s.drive.estimator.rs_initial_rel = 1.0f;  // the belief already carries the factor

  if (auto t = root.optional_table("speed_reference")) s.speed_reference = read_profile(*t);
  if (auto t = root.optional_table("current_reference")) {
    s.id_reference = read_profile(t->table("id"));
    s.iq_reference = read_profile(t->table("iq"));
  }
  s.run_start = sc.number_or("run_start", 0.0);
  if (auto t = root.optional_table("log")) {
    long long d = t->integer_or("decimation", 1);
    if (d < 1 || d > 100000) t->fail("decimation", "must be in [1, 100000]");
    s.log_decimation = static_cast<int>(d);
  }
  doc.reject_unread_keys();
  // The firmware's coefficients must fit its fixed-point build (Q24) too: rejected before anything
  // runs, with the key that sets the quantity (hal_host/fixed_point_check.h).
  reject_fixed_point_unsafe(s.drive, root, motor_file);
  return s;
}

}  // namespace afo::host
