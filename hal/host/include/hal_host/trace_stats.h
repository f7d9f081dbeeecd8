#pragma once
// The statistics the issues' "must show" columns are stated in, with exactly the definitions of
// the project's reference script (steady segments of omega_ref, windows, 10 ms trailing moving
// means of every signal except t and fault). Mechanical speeds [rad/s].
#include <string>

#include "hal_host/trace.h"

namespace afo::host {

// Every signal but t and fault replaced by its trailing moving mean over `window` seconds
// (samples j..i with t[i] - t[j] < window); window <= 0 leaves the trace unchanged.
Trace smooth_trace(const Trace& in, double window = 0.01);

enum class WindowExpr { abs_err_hat, abs_track, abs_omega, rs_rel_err };
enum class WindowOp { max, mean };

// max or mean of the expression over t in [t0, t1]; NaN if no sample lies in the window.
double window_stat(const Trace& smoothed, double t0, double t1, WindowExpr expr, WindowOp op);

struct SegmentStats {
  int segments = 0;             // steady segments with >= 10 samples after `settle`
  double worst_mean_err_hat = 0;// max over segments of mean |omega_hat - omega_m|
  double worst_track = 0;       // max over segments of |mean omega_m - omega_ref|
};
// Steady segments: maximal stretches where (smoothed) omega_ref stays within 1e-9 of its first
// value; statistics from `settle` seconds after each segment's start.
SegmentStats segment_stats(const Trace& smoothed, double settle);

// Seconds during which the predicate |omega_hat - omega_m| > limit holds (sum of sample spacings).
double time_above(const Trace& smoothed, double t0, double t1, double limit);

// First t at which fault != 0, or -1.
double first_fault_time(const Trace& trace);

}  // namespace afo::host
