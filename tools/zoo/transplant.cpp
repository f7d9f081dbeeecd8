#include "transplant.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <toml++/toml.h>

#include "config/config_error.h"
#include "hal_host/scenario.h"

namespace afo::zoo {

namespace {

// Multiplies a number (integer or float) in place; absent keys are left alone.
void scale(toml::table& t, const char* key, double k) {
  if (auto* n = t.get(key)) {
    if (auto v = n->value<double>()) t.insert_or_assign(key, *v * k);
  }
}
void shift(toml::table& t, const char* key, double dt) {
  if (auto* n = t.get(key)) {
    if (auto v = n->value<double>(); v && *v > 0.0) t.insert_or_assign(key, *v + dt);
  }
}
toml::table* sub(toml::table& t, const char* key) { return t.get_as<toml::table>(key); }
// Replaces a number array by f(x) of each element (times: the start, 0, stays).
template <class F>
void map_array(toml::table& t, const char* key, F f) {
  auto* v = t.get_as<toml::array>(key);
  if (!v) return;
  toml::array out;
  for (auto& x : *v) out.push_back(f(x.value<double>().value_or(0.0)));
  t.insert_or_assign(key, std::move(out));
}

}  // namespace

Transplant transplant_scenario(const std::string& scenario_path, const MotorRatings& target, const std::string& out_dir) {
  const afo::host::Scenario src = afo::host::load_scenario(scenario_path);
  const MotorRatings source = motor_ratings(src.plant.motor.source_file);
  toml::table doc = toml::parse_file(scenario_path);

  // The target's magnetising time, from a probe of the target with the source's board.
  Transplant tp;
  const double ks = target.speed / source.speed, kt = target.torque / source.torque;
  const double ki = target.motor.max_current / source.motor.max_current;
  const double kv = target.vdc / src.plant.inverter.dc.vdc_nominal;
  const double kp = ks * kt;
  // Magnetising currents: what a low-load operating current scales with.
  const double km = (target.motor.rated_flux / target.motor.lm) / (source.motor.rated_flux / source.motor.lm);
  tp.speed_ratio = ks;
  tp.torque_ratio = kt;

  toml::table& sc = *sub(doc, "scenario");
  const std::string name = sc["name"].value_or(std::string("x")) + "_on_" + target.name;
  sc.insert_or_assign("name", name);
  sc.insert_or_assign("motor", target.path);
  if (auto* t = sub(doc, "inverter")) {
    t->insert_or_assign("vdc", target.vdc);
    if (auto* d = sub(*t, "dc_link")) {
      scale(*d, "capacitance", kp / (kv * kv));
      scale(*d, "source_resistance", kv * kv / kp);
      scale(*d, "brake_resistance", kv * kv / kp);
      scale(*d, "brake_on_voltage", kv);
    }
  }
  if (auto* t = sub(doc, "sensors")) {
    scale(*t, "current_full_scale", ki);
    scale(*t, "vdc_full_scale", kv);
  }
  if (auto* t = sub(doc, "speed_reference")) map_array(*t, "values", [&](double w) { return w * ks; });
  if (auto* t = sub(doc, "mechanics")) scale(*t, "initial_speed", ks);
  for (const char* arr : {"load", "fault"})
    if (auto* a = doc.get_as<toml::array>(arr))
      for (auto& e : *a)
        if (auto* t = e.as_table()) {
          scale(*t, "torque", kt);
          scale(*t, "voltage", kv);
          scale(*t, "limit", km);  // a sensor saturating within the operating currents
        }
  if (auto* t = sub(doc, "control")) scale(*t, "torque_limit", kt);

  // Times: the target magnetises for longer or shorter; everything after the start moves with it.
  {
    const std::string probe = out_dir + "/" + name + ".toml";
    std::filesystem::create_directories(out_dir);
    std::ofstream(probe) << doc;
    tp.time_shift = afo::host::load_scenario(probe).drive.control.magnetise_time - src.drive.control.magnetise_time;
  }
  const double dt = tp.time_shift;
  shift(sc, "duration", dt);
  if (auto* t = sub(doc, "speed_reference")) map_array(*t, "times", [&](double x) { return x > 0.0 ? x + dt : x; });
  if (auto* t = sub(doc, "mechanics")) shift(*t, "brake_release", dt);
  if (auto* t = sub(doc, "estimator")) shift(*t, "rs_adaptation_start", dt);
  if (auto* t = sub(doc, "motor_drift")) {
    shift(*t, "t_start", dt);
    shift(*t, "t_end", dt);
  }
  for (const char* arr : {"load", "fault"})
    if (auto* a = doc.get_as<toml::array>(arr))
      for (auto& e : *a)
        if (auto* t = e.as_table()) shift(*t, "time", dt);
  tp.path = out_dir + "/" + name + ".toml";
  std::ofstream(tp.path) << "# " << scenario_path << " moved to " << target.path
                         << " by afodrive-zoo's scaling rules (tools/zoo/transplant.h)\n"
                         << doc << "\n";
  return tp;
}

}  // namespace afo::zoo
