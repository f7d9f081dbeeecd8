#pragma once
// A run against its committed regression trace, tests/traces/NAME.csv.gz (docs/trace-columns.md,
// "Regression traces"), with the default bands. A run logged more often than the reference (a
// full-rate trace against the 1 ms reference) is first thinned to the reference's row spacing,
// so that every reference sample is matched among the same few run samples as a 1 ms run gives.
#include <cmath>
#include <string>

#include "hal_host/trace.h"
#include "hal_host/trace_compare.h"
#include "source_path.h"

namespace afo::test {

inline std::string committed_trace_path(const std::string& name) { return source_path("tests/traces/" + name + ".csv.gz"); }

// Every n-th row of `run`, n = the reference's row spacing over the run's.
inline afo::host::Trace at_spacing_of(const afo::host::Trace& run, const afo::host::Trace& reference) {
  const auto& tr = reference.col("t");
  const auto& tu = run.col("t");
  if (tr.size() < 2 || tu.size() < 2) return run;
  const long n = std::lround((tr[1] - tr[0]) / (tu[1] - tu[0]));
  if (n <= 1) return run;
  afo::host::Trace out;
  out.names = run.names;
  for (const auto& [name, values] : run.cols) {
    auto& kept = out.cols[name];
    for (size_t i = 0; i < values.size(); i += static_cast<size_t>(n)) kept.push_back(values[i]);
  }
  return out;
}

inline afo::host::CompareResult compare_with_committed(const std::string& name, const afo::host::Trace& run) {
  const afo::host::Trace reference = afo::host::read_trace(committed_trace_path(name));
  return afo::host::compare_traces(reference, at_spacing_of(run, reference), afo::host::default_compare_options());
}

}  // namespace afo::test
