#include "hal_host/drive_config_io.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "firmware/config_fields.h"
#include "firmware/default_config.h"

namespace afo::host {

using afo::cfg::TableView;
using afo::fw::ConfigField;

namespace {
// Where the firmware's saturation table samples the motor file's curve, as fractions of the rated
// flux: from the field-weakening floor (0.2) to 1.2 x rated, densest around rated, where the curve
// bends most (docs/equations.md 8.11). With 12 knots the piecewise-linear i_m(lam) stays within
// 0.5 % of the curve up to rated flux on motors/motulator_2p2kw.toml, 2.5 % above (where the drive
// does not go: tests/estimator test_saturation_schedule.cpp).
constexpr float kSaturationKnots[afo::ctl::kMagnetisingCurvePoints] = {0.2f,  0.4f,   0.55f, 0.67f, 0.76f, 0.83f,
                                                                      0.89f, 0.945f, 1.0f,  1.06f, 1.13f, 1.2f};
static_assert(sizeof(kSaturationKnots) / sizeof(kSaturationKnots[0]) == afo::ctl::kMagnetisingCurvePoints,
              "one knot per table entry");
}  // namespace

void saturation_table(const afo::cfg::MagnetisingCurve& curve, double rated_flux, afo::fw::MotorConfig& c) {
  c.saturation_points = afo::ctl::kMagnetisingCurvePoints;
  for (int k = 0; k < afo::ctl::kMagnetisingCurvePoints; ++k) {
    const double lam = rated_flux * static_cast<double>(kSaturationKnots[k]);
    c.saturation_flux[k] = static_cast<float>(lam);
    c.saturation_current[k] = static_cast<float>(curve.i_m(lam));
  }
}

afo::fw::MotorConfig motor_config(const afo::cfg::MotorParams& m) {
  afo::fw::MotorConfig c{};
  c.rs = static_cast<float>(m.rs);
  c.rr = static_cast<float>(m.rr);
  c.ls = static_cast<float>(m.ls);
  c.lr = static_cast<float>(m.lr);
  c.lm = static_cast<float>(m.lm);
  c.pole_pairs = static_cast<int16_t>(m.pole_pairs);
  c.inertia = static_cast<float>(m.inertia);
  c.rated_torque = static_cast<float>(m.rated_torque);
  c.rated_frequency = static_cast<float>(m.rated_frequency);
  c.rated_voltage_ll_rms = static_cast<float>(m.rated_voltage_ll_rms);
  c.rated_flux = static_cast<float>(m.rated_flux);
  c.max_current = static_cast<float>(m.max_current);
  c.max_speed = static_cast<float>(m.max_speed);
  if (m.saturation) saturation_table(*m.saturation, m.rated_flux, c);
  return c;
}

afo::fw::BoardConfig board_config(const afo::plant::PlantConfig& plant) {
  const auto& inv = plant.inverter;
  const auto& sen = plant.sensors;
  afo::fw::BoardConfig b{};
  b.pwm_frequency = static_cast<float>(inv.pwm_frequency);
  b.pwm_period_counts = 5000;  // 100 MHz up-down counter at 10 kHz (C2000 ePWM)
  b.adc_bits = static_cast<int16_t>(sen.adc_bits);
  b.current_full_scale = static_cast<float>(sen.current_full_scale);
  b.vdc_full_scale = static_cast<float>(sen.vdc_full_scale);
  b.vdc_nominal = static_cast<float>(inv.dc.vdc_nominal);
  b.dead_time = static_cast<float>(inv.dead_time);
  b.device_drop = static_cast<float>(inv.device_drop);
  b.encoder_lines = static_cast<int16_t>(sen.encoder_lines);
  b.calibration_samples = 256;
  b.timer_frequency = 100e6f;  // the HAL's (simulated) tick counter: 100 MHz, as the C2000 ePWM time base
  return b;
}

afo::fw::DriveConfig product_drive_config(const afo::cfg::MotorParams& m, const afo::plant::PlantConfig& plant) {
  return afo::fw::default_drive_config(motor_config(m), board_config(plant));
}

bool is_design_table(const char* table) {
  return std::strcmp(table, "control") == 0 || std::strcmp(table, "estimator") == 0 ||
         std::strcmp(table, "protection") == 0;
}

namespace {

std::string range_text(const ConfigField& f) {
  char buf[96];
  if (f.min_exclusive && f.max >= 1e29f) return "must be positive";
  if (f.max >= 1e29f) {
    std::snprintf(buf, sizeof buf, "must be at least %g", static_cast<double>(f.min));
  } else {
    std::snprintf(buf, sizeof buf, "must be in %s%g, %g]", f.min_exclusive ? "(" : "[", static_cast<double>(f.min),
                  static_cast<double>(f.max));
  }
  return buf;
}

bool in_range(const ConfigField& f, double x) {
  const bool above = f.min_exclusive ? x > f.min : x >= f.min;
  return above && x <= f.max;
}

// Reads the fields of one table of a file into c.
struct TableReader {
  const TableView& t;
  const char* table;
  double value(const ConfigField& f) const {
    const double x = t.number(f.key);
    if (!std::isfinite(x) || !in_range(f, x))
      t.fail(f.key, range_text(f) + (f.unit[0] ? std::string(" [") + f.unit + "]" : std::string()));
    return x;
  }
  bool wanted(const ConfigField& f) const { return std::strcmp(f.table, table) == 0 && t.has(f.key); }
  void operator()(const ConfigField& f, float& x) const {
    if (wanted(f)) x = static_cast<float>(value(f));
  }
  void operator()(const ConfigField& f, int16_t& x) const {
    if (!wanted(f)) return;
    if (std::strcmp(f.key, "mode") == 0) {
      x = static_cast<int16_t>(mode_of(t, f.key));
      return;
    }
    const long long n = t.integer(f.key);
    if (!in_range(f, static_cast<double>(n))) t.fail(f.key, range_text(f));
    x = static_cast<int16_t>(n);
  }
  void operator()(const ConfigField& f, uint16_t& x) const {
    if (!wanted(f)) return;
    const long long n = t.integer(f.key);
    if (!in_range(f, static_cast<double>(n))) t.fail(f.key, range_text(f));
    x = static_cast<uint16_t>(n);
  }
  void operator()(const ConfigField& f, bool& x) const {
    if (wanted(f)) x = t.boolean_or(f.key, x);
  }
};

void read_table(const TableView& root, const char* table, afo::fw::DriveConfig& c) {
  if (auto t = root.optional_table(table)) {
    TableReader r{*t, table};
    afo::fw::visit_config_fields(r, c);
  }
}

// Writes the fields of one table.
struct TableWriter {
  std::ostream& out;
  const char* table;
  void key(const ConfigField& f) const { out << f.key << " = "; }
  void unit(const ConfigField& f) const {
    if (f.unit[0] && std::strcmp(f.unit, "count") != 0 && std::strcmp(f.unit, "bool") != 0) out << "  # [" << f.unit << "]";
    out << "\n";
  }
  bool mine(const ConfigField& f) const { return std::strcmp(f.table, table) == 0; }
  void operator()(const ConfigField& f, float& x) const {
    if (!mine(f)) return;
    key(f);
    // 9 significant digits: the float reads back bit for bit.
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(x));
    std::string s = buf;
    if (s.find_first_of(".en") == std::string::npos) s += ".0";  // a TOML float, not an integer
    out << s;
    unit(f);
  }
  void operator()(const ConfigField& f, int16_t& x) const {
    if (!mine(f)) return;
    key(f);
    if (std::strcmp(f.key, "mode") == 0) out << '"' << mode_name(x) << '"';
    else out << x;
    unit(f);
  }
  void operator()(const ConfigField& f, uint16_t& x) const {
    if (!mine(f)) return;
    key(f);
    out << x;
    unit(f);
  }
  void operator()(const ConfigField& f, bool& x) const {
    if (!mine(f)) return;
    key(f);
    out << (x ? "true" : "false");
    unit(f);
  }
};

}  // namespace

void read_design_overrides(const TableView& root, afo::fw::DriveConfig& c) {
  for (const char* table : {"control", "estimator", "protection"}) read_table(root, table, c);
}

void write_drive_config(std::ostream& out, const afo::fw::DriveConfig& config) {
  afo::fw::DriveConfig c = config;
  out << "[scenario]\n";
  TableWriter mode{out, "scenario"};
  afo::fw::visit_config_fields(mode, c);
  for (const char* table : {"motor", "board", "control", "estimator", "protection"}) {
    out << "\n[" << table << "]\n";
    TableWriter w{out, table};
    afo::fw::visit_config_fields(w, c);
  }
}

namespace {
// Compares the fields of `table` in the file with those of c (bit for bit after the float
// conversion the reader does).
struct TableMatch {
  const TableView& t;
  const char* table;
  template <typename X>
  void operator()(const ConfigField& f, X& x) const {
    if (std::strcmp(f.table, table) != 0) return;
    X from_file = x;
    TableReader r{t, table};
    if (!t.has(f.key)) t.fail(f.key, "missing: a configuration file lists every field of its motor and board");
    r(f, from_file);
    if (!(from_file == x)) {
      std::ostringstream os;
      os << "differs from this scenario's (" << +from_file << " in the file, " << +x
         << "): the configuration was made for another motor or power stage";
      t.fail(f.key, os.str());
    }
  }
};
}  // namespace

void apply_drive_config_file(const std::string& path, afo::fw::DriveConfig& c) {
  afo::cfg::TomlReader doc(path);
  TableView root = doc.root();
  afo::fw::DriveConfig expected = c;
  for (const char* table : {"motor", "board"}) {
    if (auto t = root.optional_table(table)) {
      TableMatch m{*t, table};
      afo::fw::visit_config_fields(m, expected);
    }
  }
  if (auto t = root.optional_table("scenario")) {
    TableReader r{*t, "scenario"};
    afo::fw::visit_config_fields(r, c);
  }
  read_design_overrides(root, c);
  doc.reject_unread_keys();
}

namespace {
// A field's member expression: a key ending in "_N" of an array field names element N - 1
// (config_fields.h: motor.saturation_flux_1 is saturation_flux[0]).
std::string member(const std::string& key) {
  for (const char* array : {"saturation_flux_", "saturation_current_"}) {
    const std::string prefix = array;
    if (key.rfind(prefix, 0) == 0)
      return prefix.substr(0, prefix.size() - 1) + "[" + std::to_string(std::stoi(key.substr(prefix.size())) - 1) + "]";
  }
  return key;
}

// The motor table as C++ assignments.
struct MotorAssignments {
  std::ostream& out;
  void operator()(const ConfigField& f, float& x) const {
    if (std::strcmp(f.table, "motor") != 0) return;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(x));
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    out << "  m." << member(f.key) << " = " << s << "f;";
    if (f.unit[0]) out << "  // [" << f.unit << "]";
    out << "\n";
  }
  void operator()(const ConfigField& f, int16_t& x) const {
    if (std::strcmp(f.table, "motor") == 0) out << "  m." << member(f.key) << " = " << x << ";\n";
  }
  template <typename X>
  void operator()(const ConfigField& f, X&) const {
    if (std::strcmp(f.table, "motor") == 0) throw std::logic_error(std::string("motor field of an unexpected type: ") + f.key);
  }
};
}  // namespace

void write_motor_header(std::ostream& out, const afo::fw::MotorConfig& m, const std::string& source,
                        const std::string& motor_name) {
  afo::fw::DriveConfig c{};
  c.motor = m;
  out << "#ifndef AFODRIVE_HAL_C2000_MOTOR_CONFIG_H\n#define AFODRIVE_HAL_C2000_MOTOR_CONFIG_H\n"
      << "// GENERATED by `afodrive-design --motor-header` from " << source << "\n// (" << motor_name
      << "). Do not edit: regenerate it from the motor file (docs/target-c2000.md).\n"
      << "#include \"firmware/drive_config.h\"\n\nnamespace afo {\nnamespace c2000 {\n\n"
      << "inline fw::MotorConfig motor_config() {\n  fw::MotorConfig m;\n";
  MotorAssignments a{out};
  afo::fw::visit_config_fields(a, c);
  out << "  return m;\n}\n\n}  // namespace c2000\n}  // namespace afo\n\n#endif\n";
}

const char* mode_name(int mode) {
  switch (mode) {
    case afo::fw::kModeVoltsPerHertz: return "vf";
    case afo::fw::kModeCurrent: return "current";
    case afo::fw::kModeSensored: return "sensored";
    case afo::fw::kModeSensorless: return "sensorless";
    default: return "?";
  }
}

int mode_of(const TableView& t, const char* key) {
  const std::string m = t.string(key);
  if (m == "vf") return afo::fw::kModeVoltsPerHertz;
  if (m == "current") return afo::fw::kModeCurrent;
  if (m == "sensored") return afo::fw::kModeSensored;
  if (m == "sensorless") return afo::fw::kModeSensorless;
  t.fail(key, "must be one of vf, current, sensored, sensorless");
}

}  // namespace afo::host
