#pragma once
// The index of a trace column in the rows HilSimulation::run hands to its row callback (the
// order of trace_columns(), docs/trace-columns.md), by name.
#include <algorithm>
#include <stdexcept>
#include <string>

#include "hal_host/trace.h"

namespace afo::test {

inline size_t column(const std::string& name) {
  const auto& c = afo::host::trace_columns();
  const auto it = std::find(c.begin(), c.end(), name);
  if (it == c.end()) throw std::invalid_argument("no trace column '" + name + "'");
  return static_cast<size_t>(it - c.begin());
}

}  // namespace afo::test
