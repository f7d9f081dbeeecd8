#include "hal_host/trace_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace afo::host {

Trace smooth_trace(const Trace& in, double w) {
  if (w <= 0.0 || in.rows() < 2) return in;
  Trace out = in;
  const std::vector<double>& t = in.col("t");
  for (auto& [name, v] : out.cols) {
    if (name == "t" || name == "fault") continue;
    const std::vector<double>& src = in.cols.at(name);
    double acc = 0.0;
    size_t j = 0;
    for (size_t i = 0; i < t.size(); ++i) {
      acc += src[i];
      while (t[i] - t[j] >= w - 1e-12 && j < i) {
        acc -= src[j];
        ++j;
      }
      v[i] = acc / static_cast<double>(i - j + 1);
    }
  }
  return out;
}

double window_stat(const Trace& c, double t0, double t1, WindowExpr expr, WindowOp op) {
  const auto& t = c.col("t");
  const auto& wm = c.col("omega_m");
  const auto& wh = c.col("omega_hat");
  const auto& wr = c.col("omega_ref");
  double acc = op == WindowOp::max ? -std::numeric_limits<double>::infinity() : 0.0;
  size_t n = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1) continue;
    double v = 0.0;
    switch (expr) {
      case WindowExpr::abs_err_hat: v = std::fabs(wh[i] - wm[i]); break;
      case WindowExpr::abs_track: v = std::fabs(wm[i] - wr[i]); break;
      case WindowExpr::abs_omega: v = std::fabs(wm[i]); break;
      case WindowExpr::rs_rel_err: v = std::fabs(c.col("rs_hat")[i] - c.col("rs_true")[i]) / c.col("rs_true")[i]; break;
    }
    acc = op == WindowOp::max ? std::max(acc, v) : acc + v;
    ++n;
  }
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  return op == WindowOp::max ? acc : acc / static_cast<double>(n);
}

SegmentStats segment_stats(const Trace& c, double settle) {
  const auto& t = c.col("t");
  const auto& ref = c.col("omega_ref");
  const auto& wm = c.col("omega_m");
  const auto& wh = c.col("omega_hat");
  SegmentStats s;
  size_t start = 0;
  for (size_t i = 1; i <= t.size(); ++i) {
    if (i < t.size() && std::fabs(ref[i] - ref[start]) <= 1e-9) continue;
    const size_t a = start, b = i - 1;
    start = i;
    const double ts = t[a] + settle;
    double e_hat = 0.0, mean_w = 0.0;
    size_t n = 0;
    for (size_t k = a; k <= b; ++k)
      if (t[k] >= ts) {
        e_hat += std::fabs(wh[k] - wm[k]);
        mean_w += wm[k];
        ++n;
      }
    if (n < 10) continue;
    ++s.segments;
    s.worst_mean_err_hat = std::max(s.worst_mean_err_hat, e_hat / static_cast<double>(n));
    s.worst_track = std::max(s.worst_track, std::fabs(mean_w / static_cast<double>(n) - ref[a]));
  }
  return s;
}

double time_above(const Trace& c, double t0, double t1, double limit) {
  const auto& t = c.col("t");
  const auto& wm = c.col("omega_m");
  const auto& wh = c.col("omega_hat");
  double total = 0.0;
  for (size_t i = 1; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1 && std::fabs(wh[i] - wm[i]) > limit) total += t[i] - t[i - 1];
  return total;
}

double first_fault_time(const Trace& c) {
  const auto& t = c.col("t");
  const auto& f = c.col("fault");
  for (size_t i = 0; i < t.size(); ++i)
    if (f[i] != 0.0) return t[i];
  return -1.0;
}

}  // namespace afo::host
