#pragma once
// Regression comparison of a trace against a committed reference trace: every reference sample
// must be matched, within a per-signal tolerance band, by the run at some time within
// +-time_shift (a transient whose timing legitimately moves by a sample or two does not fail).
#include <string>
#include <vector>

#include "hal_host/trace.h"

namespace afo::host {

struct SignalBand {
  std::string column;
  double abs_tol;   // [signal units]
  double rel_tol;   // fraction of |reference value|
};

struct CompareOptions {
  std::vector<SignalBand> bands;
  double time_shift = 2e-3;  // [s]
};

// The bands used for the committed regression traces (docs/trace-columns.md).
CompareOptions default_compare_options();

// The columns a committed regression trace keeps (tests/traces/*.csv.gz, docs/trace-columns.md):
// t, every column of the default bands, and omega_ref, torque_load and rs_true for the plots,
// in the order of trace_columns().
std::vector<std::string> regression_trace_columns();

struct CompareResult {
  bool ok = true;
  std::string first_signal;   // where the run first leaves its band
  double first_time = -1.0;
  double reference_value = 0.0, run_value = 0.0, tolerance = 0.0;
  size_t violations = 0;      // samples outside the band, all signals
  std::string message() const;
};

CompareResult compare_traces(const Trace& reference, const Trace& run, const CompareOptions& options);

}  // namespace afo::host
