#include <cstdio>
#include <string>
#include <vector>

#include "firmware/default_config.h"

#include "scenario_sections.h"

namespace afo::host::scenario_detail {

using afo::cfg::TableView;

namespace {

std::string amps(double v, const char* unit) {
  char b[48];
  std::snprintf(b, sizeof b, "%.4g %s", v, unit);
  return b;
}

// The sensors must measure what the drive can do to this motor (docs/reliability.md, "Bad
// input"): a current ADC whose full scale lies below the overcurrent trip level clips at its rail
// before the protection sees the current (it trips "ADC at rail" on a healthy load step instead),
// and a DC-link ADC whose full scale lies below the link's maximum cannot see an overvoltage. The
// levels are the product rules' (firmware/default_config.h, default_rules).
void check_sensors_measure_motor(const TableView& root, const Scenario& s) {
  const auto& sen = s.plant.sensors;
  const auto& m = s.plant.motor;
  // At the full-scale key if the file sets it; else at what the file sets instead (the link
  // voltage, or the motor).
  const auto fail_at = [&](const char* key, const char* table, const char* other, const std::string& why) {
    auto t = root.optional_table("sensors");
    if (t && t->has(key)) t->fail(key, why);
    auto o = root.optional_table(table);
    if (o && o->has(other)) o->fail(other, why + " (sensors." + key + " is its default)");
    root.table("scenario").fail("motor", why + " (sensors." + key + " is its default)");
  };
  const double i_trip = afo::fw::default_rules::overcurrent_trip(static_cast<float>(m.max_current));
  if (sen.current_full_scale < i_trip)
    fail_at("current_full_scale", "scenario", "motor",
            "the current ADC full scale " + amps(sen.current_full_scale, "A") + " is below the overcurrent trip level " +
                amps(i_trip, "A") + " (1.4 x the motor's max_current " + amps(m.max_current, "A") +
                "): it cannot measure the motor's currents");
  const double v_max = afo::fw::default_rules::dc_link_max(static_cast<float>(s.plant.inverter.dc.vdc_nominal));
  if (sen.vdc_full_scale < v_max)
    fail_at("vdc_full_scale", "inverter", "vdc", "the DC-link ADC full scale " + amps(sen.vdc_full_scale, "V") +
                                  " is below the link's maximum " + amps(v_max, "V") +
                                  " (1.4 x the nominal inverter.vdc, the overvoltage trip level)");
}

// [supply]: the ideal three-phase sine source drives the machine (no inverter, no firmware).
void read_supply(const TableView& root, Scenario& s) {
  auto t = root.optional_table("supply");
  if (!t) return;
  const afo::cfg::MotorParams& m = s.plant.motor;
  auto& sup = s.plant.sine_supply;
  sup.direct_on_line = true;
  sup.voltage_ll_rms = t->has("voltage_ll_rms") ? t->non_negative("voltage_ll_rms", "V") : m.rated_voltage_ll_rms;
  sup.frequency = t->has("frequency") ? t->non_negative("frequency", "Hz") : m.rated_frequency;
  sup.start = t->has("start") ? t->non_negative("start", "s") : 0.0;
  if (root.has("fault"))
    t->fail("", "with a [supply] the firmware is not in the loop: [[fault]] tables do not apply");
}

// A profile's temperatures [deg C]: one per time point, each in [-50, 250].
std::vector<double> profile_temperatures(const TableView& t, const char* key, size_t points) {
  std::vector<double> v = t.number_array(key);
  if (v.size() != points)
    t.fail(key, "has " + std::to_string(v.size()) + " points, time has " + std::to_string(points));
  for (size_t k = 0; k < v.size(); ++k)
    if (!(v[k] >= -50.0 && v[k] <= 250.0)) t.fail(key, "point " + std::to_string(k + 1) + ": must be in [-50, 250] deg C");
  return v;
}

// [winding_temperature]: a scripted profile or the initial temperature of the motor file's
// thermal model; both need the motor file's [thermal] table (its coefficients).
void read_winding_temperature(const TableView& root, Scenario& s) {
  auto t = root.optional_table("winding_temperature");
  if (!t) return;
  const afo::cfg::MotorParams& m = s.plant.motor;
  if (!m.thermal) t->fail("", "needs the motor file's [thermal] table (" + m.source_file + ")");
  auto& w = s.plant.temperature;
  if (t->has("initial")) {
    w.initial_given = true;
    w.initial_temperature = t->in_range("initial", -50.0, 250.0, "deg C");
  }
  if (!t->has("time")) {
    if (t->has("stator")) t->fail("stator", "a profile needs time too");
    if (t->has("rotor")) t->fail("rotor", "a profile needs time and stator");
    if (!w.initial_given) t->fail("", "give initial [deg C], or a profile: time [s] and stator [deg C]");
    return;
  }
  if (w.initial_given) t->fail("initial", "give initial or a profile (time, stator), not both");
  if (m.thermal->thermal_resistance)
    t->fail("time", "the motor file has a thermal model: a profile would replace it; give initial instead");
  w.profile_time = t->number_array("time");
  if (w.profile_time.empty()) t->fail("time", "needs at least one point");
  for (size_t k = 1; k < w.profile_time.size(); ++k)
    if (!(w.profile_time[k] > w.profile_time[k - 1]))
      t->fail("time", "point " + std::to_string(k + 1) + ": times must increase");
  if (!t->has("stator")) t->fail("", "a profile needs stator [deg C]");
  w.profile_stator = profile_temperatures(*t, "stator", w.profile_time.size());
  if (t->has("rotor")) w.profile_rotor = profile_temperatures(*t, "rotor", w.profile_time.size());
}

}  // namespace

void read_plant(const TableView& root, Scenario& s) {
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
    if (t->has("friction_speed_band"))
      s.plant.mechanics.friction_speed_band = t->positive("friction_speed_band", "rad/s");
  }
  for (const TableView& l : root.array_of_tables("load")) s.plant.mechanics.load.push_back(read_load(l));


  // Integrator: the plant's defaults (plant_sim/plant_config.h, IntegratorConfig), or the file's.
  if (auto t = root.optional_table("integrator")) {
    if (t->has("method")) {
      const std::string method = t->string("method");
      if (method == "exact") s.plant.integrator.method = afo::plant::Integrator::exact;
      else if (method == "cvode") s.plant.integrator.method = afo::plant::Integrator::cvode;
      else if (method == "rk4") s.plant.integrator.method = afo::plant::Integrator::rk4;
      else t->fail("method", "must be \"exact\", \"cvode\" or \"rk4\"");
    }
    if (t->has("rtol")) s.plant.integrator.rtol = t->in_range("rtol", 1e-12, 1e-2, "-");
    if (t->has("rk4_step")) s.plant.integrator.rk4_step = t->in_range("rk4_step", 1e-8, 1e-4, "s");
  }

  read_supply(root, s);
  read_winding_temperature(root, s);
  // The drive's sensors matter only with the firmware in the loop (not with a [supply]).
  if (!s.plant.sine_supply.direct_on_line) check_sensors_measure_motor(root, s);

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
}

}  // namespace afo::host::scenario_detail
