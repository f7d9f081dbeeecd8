#pragma once
// Everything a reader produces, as text, so that two files can be compared for "reads the same":
// a key set to its documented default must give the same text as the key left out, and a key
// set to another value a different text (so the comparison sees the key at all).
#include <string>

#include "config/motor_params.h"
#include "design/design_file.h"
#include "hal_host/scenario.h"

namespace afo::docs_test {

std::string fingerprint(const afo::cfg::MotorParams& m);
std::string fingerprint(const afo::host::Scenario& s);
std::string fingerprint(const afo::design::DesignSpec& d);

}  // namespace afo::docs_test
