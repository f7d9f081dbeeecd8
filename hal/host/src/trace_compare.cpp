#include "hal_host/trace_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace afo::host {

CompareOptions default_compare_options() {
  CompareOptions o;
  o.time_shift = 2e-3;
  o.bands = {{"omega_m", 0.02, 0.002},   {"omega_hat", 0.02, 0.002}, {"torque_e", 0.01, 0.01},
             {"i_sd", 0.005, 0.01},      {"i_sq", 0.005, 0.01},      {"psi_r_hat", 0.002, 0.002},
             {"rs_hat", 0.05, 0.001},    {"vdc", 0.5, 0.0},          {"fault", 0.0, 0.0}};
  return o;
}

std::vector<std::string> regression_trace_columns() {
  const CompareOptions o = default_compare_options();
  auto kept = [&](const std::string& name) {
    if (name == "t" || name == "omega_ref" || name == "torque_load" || name == "rs_true") return true;
    return std::any_of(o.bands.begin(), o.bands.end(), [&](const SignalBand& b) { return b.column == name; });
  };
  std::vector<std::string> out;
  for (const std::string& name : trace_columns())
    if (kept(name)) out.push_back(name);
  return out;
}

std::string CompareResult::message() const {
  if (ok) return "traces agree within their bands";
  char buf[256];
  std::snprintf(buf, sizeof buf, "first leaves its band at t = %.4f s in '%s': reference %.6g, run %.6g, band %.3g; %zu samples outside",
                first_time, first_signal.c_str(), reference_value, run_value, tolerance, violations);
  return buf;
}

CompareResult compare_traces(const Trace& ref, const Trace& run, const CompareOptions& o) {
  CompareResult r;
  const auto& tr = ref.col("t");
  const auto& tu = run.col("t");
  for (const SignalBand& b : o.bands) {
    if (!ref.has(b.column)) continue;
    if (!run.has(b.column)) {
      r.ok = false;
      if (r.first_time < 0) {
        r.first_signal = b.column + " (missing in run)";
        r.first_time = 0.0;
      }
      continue;
    }
    const auto& xr = ref.col(b.column);
    const auto& xu = run.col(b.column);
    size_t j0 = 0;
    for (size_t i = 0; i < tr.size(); ++i) {
      const double tol = b.abs_tol + b.rel_tol * std::fabs(xr[i]);
      while (j0 < tu.size() && tu[j0] < tr[i] - o.time_shift - 1e-12) ++j0;
      double best = INFINITY, best_value = NAN;
      for (size_t j = j0; j < tu.size() && tu[j] <= tr[i] + o.time_shift + 1e-12; ++j) {
        const double d = std::fabs(xu[j] - xr[i]);
        if (d < best || std::isnan(best_value)) {
          best = d;
          best_value = xu[j];
        }
      }
      const bool both_nan = std::isnan(xr[i]) && std::isnan(best_value);
      if (!both_nan && !(best <= tol)) {
        ++r.violations;
        if (r.ok || tr[i] < r.first_time) {
          r.first_time = tr[i];
          r.first_signal = b.column;
          r.reference_value = xr[i];
          r.run_value = best_value;
          r.tolerance = tol;
        }
        r.ok = false;
      }
    }
  }
  return r;
}

}  // namespace afo::host
