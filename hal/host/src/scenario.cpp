#include "hal_host/scenario.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "config/toml_reader.h"
#include "hal_host/fixed_point_check.h"
#include "scenario_sections.h"

namespace afo::host {

using afo::cfg::TableView;
using afo::cfg::TomlReader;
using namespace scenario_detail;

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
  // A regular file only: a device or a directory named here must be an error, not a hang.
  if (!std::filesystem::is_regular_file(motor_file) || !std::ifstream(motor_file).good())
    sc.fail("motor", "cannot open motor file " + motor_file + " (must be a readable regular file)");
  s.plant.motor = afo::cfg::load_motor_file(motor_file);  // its errors name the motor file, line and key

  read_plant(root, s);
  {
    bool rs_drift_given = root.optional_table("motor_drift").has_value();
    for (const TableView& f : root.array_of_tables("fault")) s.faults.push_back(read_fault(f, s, rs_drift_given));
    std::stable_sort(s.faults.begin(), s.faults.end(),
                     [](const FaultEvent& a, const FaultEvent& b) { return a.time < b.time; });
  }
  read_firmware(root, path, s);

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
  // Whether the firmware's coefficients fit its fixed-point build, with the key that sets the
  // quantity (hal_host/fixed_point_check.h): only a fixed-point run is refused for it. (Not
  // with a [supply]: the firmware is not in the loop.)
  if (!s.plant.sine_supply.direct_on_line) {
    try {
      reject_fixed_point_unsafe(s.drive, root, motor_file);
    } catch (const afo::cfg::ConfigError& e) {
      s.fixed_point_error = e;
    }
  }
  return s;
}

}  // namespace afo::host
