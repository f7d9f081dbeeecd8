#include "design/design_file.h"

#include <stdexcept>

#include "config/toml_reader.h"

namespace afo::design {

namespace {
GainDesign gain_of(const cfg::TableView& t, std::string_view key, const std::string& s) {
  try {
    return parse_gain_design(s);
  } catch (const std::invalid_argument& e) {
    t.fail(key, e.what());
  }
}

std::vector<double> positive_array(const cfg::TableView& t, std::string_view key,
                                   std::vector<double> fallback, bool allow_zero) {
  if (!t.has(key)) return fallback;
  std::vector<double> v = t.number_array(key);
  if (v.empty()) t.fail(key, "must not be empty");
  for (double x : v)
    if (allow_zero ? x < 0.0 : !(x > 0.0))
      t.fail(key, allow_zero ? "every element must be >= 0" : "every element must be > 0");
  return v;
}

int points(const cfg::TableView& t, std::string_view key, int fallback) {
  const long long v = t.integer_or(key, fallback);
  if (v < 3 || v > 2001) t.fail(key, "must be an integer in [3, 2001]");
  return static_cast<int>(v);
}
}  // namespace

DesignSpec default_design(const cfg::MotorParams& motor) {
  DesignSpec d;
  d.motor = motor;
  d.flux = motor.rated_flux;
  d.map_load_max = motor.rated_torque;
  d.gain_table_max_speed = motor.max_speed;
  d.map_speed_max = motor.max_speed;
  return d;
}

DesignSpec load_design_file(const std::string& path) {
  cfg::TomlReader doc(path);
  cfg::TableView root = doc.root();
  cfg::TableView top = root.table("design");
  const std::string motor_rel = top.string("motor");
  const std::string motor_path = cfg::resolve_relative(path, motor_rel);
  cfg::MotorParams motor = cfg::load_motor_file(motor_path);
  DesignSpec d = default_design(motor);
  d.source_file = path;
  d.motor_file = motor_path;
  if (top.has("flux")) d.flux = top.in_range("flux", 1e-3, 100.0, "Wb peak");

  if (auto t = root.optional_table("observer")) {
    if (t->has("gain")) d.gain = gain_of(*t, "gain", t->string("gain"));
    if (t->has("k")) d.k = t->in_range("k", 1.0, 10.0, "(pole factor)");
  }
  if (auto t = root.optional_table("adaptation")) {
    if (t->has("bandwidth")) d.bandwidth = t->positive("bandwidth", "rad/s");
    if (t->has("ki_over_kp")) d.ki_over_kp = t->positive("ki_over_kp", "1/s");
    if (t->has("kp") || t->has("ki")) {
      d.given_kp = t->positive("kp", "rad/s per A/Wb");
      d.given_ki = t->positive("ki", "rad/s^2 per A/Wb");
    }
    if (t->has("reference_speed")) d.reference_speed = t->positive("reference_speed", "rad/s mech");
    if (t->has("reference_load")) d.reference_load = t->number("reference_load");
  }
  if (auto t = root.optional_table("analysis")) {
    d.speeds = positive_array(*t, "speeds", d.speeds, false);
    d.loads = positive_array(*t, "loads", d.loads, true);
    if (t->has("gain_table_max_speed"))
      d.gain_table_max_speed = t->positive("gain_table_max_speed", "rad/s mech");
    d.gain_table_points = points(*t, "gain_table_points", d.gain_table_points);
    d.region_points = points(*t, "region_points", d.region_points);
    if (t->has("region_scale")) d.region_scale = t->in_range("region_scale", 1.0, 1e6, "");
  }
  if (auto t = root.optional_table("stability_map")) {
    if (t->has("speed_max")) d.map_speed_max = t->positive("speed_max", "rad/s mech");
    d.map_speed_points = points(*t, "speed_points", d.map_speed_points);
    if (t->has("load_max")) d.map_load_max = t->positive("load_max", "N m");
    d.map_load_points = points(*t, "load_points", d.map_load_points);
    if (t->has("compare")) {
      d.compare.clear();
      const cfg::TableView& tv = *t;
      // TableView has no string-array accessor: accept a comma-separated string instead.
      const std::string s = tv.string("compare");
      size_t p = 0;
      while (p <= s.size()) {
        size_t q = s.find(',', p);
        if (q == std::string::npos) q = s.size();
        std::string name = s.substr(p, q - p);
        name.erase(0, name.find_first_not_of(' '));
        name.erase(name.find_last_not_of(' ') + 1);
        if (!name.empty()) d.compare.push_back(gain_of(tv, "compare", name));
        p = q + 1;
      }
      if (d.compare.empty()) tv.fail("compare", "must name at least one gain design");
    }
  }
  if (auto t = root.optional_table("sensitivity")) {
    d.sens_speeds = positive_array(*t, "speeds", d.sens_speeds, false);
    d.sens_loads_fraction = positive_array(*t, "load_fractions", d.sens_loads_fraction, true);
    if (t->has("rs_ratio_min")) d.rs_ratio_min = t->in_range("rs_ratio_min", 0.0, 1.0, "");
    if (t->has("rs_ratio_max")) d.rs_ratio_max = t->in_range("rs_ratio_max", 1.0, 20.0, "");
    d.rs_points = points(*t, "rs_points", d.rs_points);
  }
  doc.reject_unread_keys();
  return d;
}

}  // namespace afo::design
