#pragma once
// The paper figures' acceptance limits ("must show", docs/results.md) per paper scenario, computed
// from a trace with the documented definitions (10 ms means, steady segments from 1 s after each reference change).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hal_host/trace.h"
#include "hal_host/trace_stats.h"

namespace afo::test {

using afo::host::SegmentStats;
using afo::host::Trace;
using afo::host::WindowExpr;
using afo::host::WindowOp;
using afo::host::first_fault_time;
using afo::host::segment_stats;
using afo::host::smooth_trace;
using afo::host::window_stat;

struct Check {
  std::string what;
  double value;
  double limit;
};

// The acceptance limits per scenario; `ideal` selects the first limit of "a / b".
inline std::vector<Check> must_show(const std::string& name, bool ideal, const Trace& raw) {
  const Trace c = smooth_trace(raw, 0.01);
  std::vector<Check> out;
  auto win = [&](double t0, double t1, WindowExpr e) { return window_stat(c, t0, t1, e, WindowOp::max); };
  if (name == "paper_fig11_zero_speed_rs_mismatch") {
    out.push_back({"max rs_rel_err over [5, 8]", win(5, 8, WindowExpr::rs_rel_err), 0.03});
    out.push_back({"max |omega_hat - omega_m| over [5, 8]", win(5, 8, WindowExpr::abs_err_hat), ideal ? 0.3 : 0.6});
    out.push_back({"max |omega_m| over [5, 8]", win(5, 8, WindowExpr::abs_omega), ideal ? 0.3 : 0.4});
  } else if (name == "paper_fig12_reversal_3" || name == "paper_fig13_reversal_1" ||
             name == "paper_fig15_reversal_250_fw") {
    const double lim = name == "paper_fig12_reversal_3" ? 0.3 : name == "paper_fig13_reversal_1" ? 0.2 : 2.5;
    const SegmentStats s = segment_stats(c, 1.0);
    out.push_back({"steady segments found", static_cast<double>(-s.segments), -3.0});
    out.push_back({"worst mean |omega_hat - omega_m| in steady segments", s.worst_mean_err_hat, lim});
    out.push_back({"worst |mean omega_m - omega_ref| in steady segments", s.worst_track, lim});
  } else if (name == "paper_fig14_zero_speed_load_step") {
    out.push_back({"max |omega_m| over [4, 8]", win(4, 8, WindowExpr::abs_omega), ideal ? 0.5 : 1.0});
    out.push_back({"max |omega_hat - omega_m| over [4, 8]", win(4, 8, WindowExpr::abs_err_hat), ideal ? 0.3 : 1.0});
  }
  out.push_back({"first fault time (none = -1)", first_fault_time(raw), -1.0});
  return out;
}

// One line per check, "NOT MET" where the value exceeds its limit; `all` tells whether every
// check is met.
inline std::string report(const std::vector<Check>& checks, bool& all) {
  all = true;
  std::string out;
  for (const Check& k : checks) {
    const bool ok = k.value <= k.limit + 1e-12 && !std::isnan(k.value);
    all = all && ok;
    char line[256];
    std::snprintf(line, sizeof line, "  %-55s %10.4g (limit %g)%s\n", k.what.c_str(), k.value, k.limit, ok ? "" : "  NOT MET");
    out += line;
  }
  return out;
}


}  // namespace afo::test
