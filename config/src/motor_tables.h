#pragma once
// Readers of the motor file's optional tables ([saturation], [iron_loss], [friction], [thermal]),
// each converting what a data sheet or paper gives to the one SI form in MotorParams
// (docs/file-formats.md, section 1). Private to config/: load_motor_file calls them after the
// required tables, whose values some conversions use.
#include "config/motor_params.h"
#include "config/toml_reader.h"

namespace afo::cfg::detail {

// Needs m.rs, m.ls, m.lm, m.rated_frequency and, for a no-load curve, m.iron_loss.
MagnetisingCurve read_saturation(const TableView& t, const MotorParams& m);
// Needs m.rs, m.ls, m.lm, m.rated_frequency.
IronLoss read_iron_loss(const TableView& t, const MotorParams& m);
// Needs m.rated_speed (for windage); sets m.viscous_friction if the table gives `viscous`
// (mechanics_has_viscous: mechanics.viscous_friction was in the file, so both is an error).
Friction read_friction(const TableView& t, MotorParams& m, bool mechanics_has_viscous);
// Needs m.rated_power and m.rated_efficiency (for a rated temperature rise).
Thermal read_thermal(const TableView& t, const MotorParams& m);

}  // namespace afo::cfg::detail
