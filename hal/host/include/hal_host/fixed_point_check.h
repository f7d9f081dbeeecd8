#pragma once
// Can the fixed-point build of the firmware (Q24 = afo::num::Fixed<24>: |x| < 128, resolution
// 2^-24 = 6.0e-8) hold what a configuration implies? make_drive_params turns the SI DriveConfig
// into per-unit, per-step coefficients once at init (firmware/drive_params.h); the Q24 build
// converts each to Fixed<24>, which saturates above 128 and truncates below 2^-24 to zero. This
// check recomputes those coefficients in float and rejects a configuration where one of them, or
// one of the products the ISR forms from the configuration's limits, does not fit
// (docs/reliability.md, "Bad input"). Run by load_scenario for every scenario, which keeps the
// result in Scenario::fixed_point_error: only a fixed-point run (FixedHilSimulation,
// afodrive-hil --fixed-point) is refused, and only for what its mode runs (V/f: no controllers,
// no observer; sensored and current modes: no estimator group).
#include <string>
#include <vector>

#include "config/toml_reader.h"
#include "firmware/drive_config.h"

namespace afo::host {

// A configuration key that sets (part of) a quantity: in the scenario file or in the motor file.
struct ConfigKey {
  enum class File { scenario, motor } file = File::scenario;
  std::string table;  // dotted table path, e.g. "sensors"
  std::string key;    // e.g. "current_full_scale"
};

struct FixedPointIssue {
  std::string quantity;        // what overflows or vanishes, with its formula
  double value = 0.0;          // its value (float)
  bool overflow = true;        // |value| >= 2^(31-q) (else: non-zero but below 2^-q: truncates to 0)
  std::vector<ConfigKey> keys; // the keys that set it, most direct first
  int q = 24;                  // Q format of its signal group (firmware/scalar_groups.h)
  std::string reason() const;  // the message: value, limit, what to change
  bool fits() const;           // representable in its Q (not saturated, not truncated to 0)
};

// Every quantity of the Q24 firmware that `c` makes unrepresentable, in a fixed order (the
// measurement scaling first, then limits and products, then controller, estimator and
// protection coefficients).
std::vector<FixedPointIssue> fixed_point_issues(const afo::fw::DriveConfig& c);
// All the quantities checked, fitting or not, with their values (for reports and tests).
std::vector<FixedPointIssue> fixed_point_quantities(const afo::fw::DriveConfig& c);

// Throws afo::cfg::ConfigError for the first issue, naming the first of its keys that the
// scenario file (scenario_root) or the motor file sets, with its line; a quantity set only by
// defaults is reported at the [scenario] table.
void reject_fixed_point_unsafe(const afo::fw::DriveConfig& c, const afo::cfg::TableView& scenario_root,
                               const std::string& motor_file);

// Q24's largest value (2^31 - 1) / 2^24 and its resolution.
constexpr double kQ24Max = 2147483647.0 / 16777216.0;
constexpr double kQ24Lsb = 1.0 / 16777216.0;

}  // namespace afo::host
