// afodrive-trace: statistics and checks on trace files, with the definitions the issues state
// their "must show" figures in (10 ms trailing moving means by default).
//   afodrive-trace check TRACE segments LIMIT_HAT LIMIT_TRACK SETTLE
//   afodrive-trace check TRACE window T0 T1 EXPR OP LIMIT     EXPR: abs_err_hat abs_track abs_omega rs_rel_err
//   afodrive-trace check TRACE nofault
//   afodrive-trace check TRACE above T0 T1 LIMIT MAX_SECONDS  time with |omega_hat - omega_m| > LIMIT
//   afodrive-trace compare REFERENCE RUN [--plot OUT.png]    regression bands (docs/trace-columns.md)
//   afodrive-trace pack TRACE OUT                              the regression-trace columns of TRACE to OUT
// Every TRACE may be plain CSV or gzip-compressed (NAME.csv.gz, the committed regression traces).
// Exit code 0 when the check holds, 1 when it does not, 2 for bad input, 3 when OUT cannot be written.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "config/config_error.h"
#include "hal_host/trace.h"
#include "hal_host/trace_compare.h"
#include "hal_host/trace_stats.h"

using namespace afo::host;

int main(int argc, char** argv) {
  CLI::App app{"afodrive-trace: checks and statistics on afodrive trace files"};
  app.require_subcommand(1);
  double smooth = 0.01;
  std::string path;
  std::vector<std::string> args;
  auto* check = app.add_subcommand("check", "evaluate one statistic against its limit");
  check->add_option("--smooth", smooth, "moving-mean window [s], 0 = none");
  check->add_option("trace", path, "trace (CSV, plain or gzip-compressed)")->required();
  check->add_option("args", args, "check and its arguments")->required();
  std::string ref_path, run_path, plot_path;
  auto* compare = app.add_subcommand("compare", "compare a run with a reference trace within tolerance bands");
  compare->add_option("reference", ref_path, "reference trace (e.g. tests/traces/NAME.csv.gz)")->required();
  compare->add_option("run", run_path, "trace to check")->required();
  compare->add_option("--plot", plot_path, "also plot the run over the reference (PNG)");
  std::string pack_in, pack_out;
  auto* pack = app.add_subcommand(
      "pack", "write the regression-trace columns of a trace, gzip-compressed when OUT ends in .gz (docs/trace-columns.md)");
  pack->add_option("trace", pack_in, "trace to read (plain or compressed)")->required();
  pack->add_option("out", pack_out, "file to write, e.g. tests/traces/NAME.csv.gz")->required();
  CLI11_PARSE(app, argc, argv);

  if (pack->parsed()) {
    Trace t;
    try {
      t = read_trace(pack_in);
      for (const std::string& name : regression_trace_columns())
        if (!t.has(name)) throw afo::cfg::ConfigError(pack_in, 1, name, "missing column (a regression trace keeps it)");
    } catch (const afo::cfg::ConfigError& e) {
      std::cerr << "afodrive-trace: " << e.what() << "\n";
      return 2;
    }
    try {
      write_trace(t, regression_trace_columns(), pack_out);
    } catch (const std::exception& e) {
      std::cerr << "afodrive-trace: " << e.what() << "\n";
      return 3;
    }
    std::printf("%s: %zu rows, %zu columns\n", pack_out.c_str(), t.rows(), regression_trace_columns().size());
    return 0;
  }

  if (compare->parsed()) {
    try {
      const CompareResult r = compare_traces(read_trace(ref_path), read_trace(run_path), default_compare_options());
      std::printf("%s\n", r.message().c_str());
      if (!plot_path.empty()) {
        const std::string cmd = "/usr/bin/python3 " + std::string(AFO_SOURCE_DIR) + "/tools/plot_trace.py '" + run_path +
                                "' '" + plot_path + "' --overlay '" + ref_path + "' --title 'run (solid) vs reference (dashed)'";
        if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "afodrive-trace: plot failed\n");
      }
      return r.ok ? 0 : 1;
    } catch (const afo::cfg::ConfigError& e) {
      std::cerr << "afodrive-trace: " << e.what() << "\n";
      return 2;
    }
  }

  Trace raw;
  try {
    raw = read_trace(path);
  } catch (const afo::cfg::ConfigError& e) {
    std::cerr << "afodrive-trace: " << e.what() << "\n";
    return 2;
  }
  const Trace c = smooth_trace(raw, smooth);
  auto num = [&](size_t i) {
    if (i >= args.size()) throw std::invalid_argument("missing argument " + std::to_string(i));
    return std::stod(args[i]);
  };
  try {
    const std::string& what = args[0];
    if (what == "segments") {
      const SegmentStats s = segment_stats(c, num(3));
      if (s.segments == 0) {
        std::printf("no steady segments found\n");
        return 1;
      }
      std::printf("%d steady segments: worst mean|omega_hat-omega_m| = %.4g (limit %g), worst |mean omega_m - ref| = %.4g (limit %g)\n",
                  s.segments, s.worst_mean_err_hat, num(1), s.worst_track, num(2));
      return s.worst_mean_err_hat <= num(1) && s.worst_track <= num(2) ? 0 : 1;
    }
    if (what == "window") {
      const std::string expr = args.at(3), op = args.at(4);
      WindowExpr e;
      if (expr == "abs_err_hat") e = WindowExpr::abs_err_hat;
      else if (expr == "abs_track") e = WindowExpr::abs_track;
      else if (expr == "abs_omega") e = WindowExpr::abs_omega;
      else if (expr == "rs_rel_err") e = WindowExpr::rs_rel_err;
      else throw std::invalid_argument("unknown expression " + expr);
      if (op != "max" && op != "mean") throw std::invalid_argument("unknown op " + op);
      const double v = window_stat(c, num(1), num(2), e, op == "max" ? WindowOp::max : WindowOp::mean);
      if (std::isnan(v)) {
        std::printf("no samples in window\n");
        return 1;
      }
      std::printf("%s %s over [%g, %g] = %.4g (limit %g)\n", op.c_str(), expr.c_str(), num(1), num(2), v, num(5));
      return v <= num(5) ? 0 : 1;
    }
    if (what == "nofault") {
      const double t = first_fault_time(raw);
      if (t >= 0) std::printf("fault from t=%.4f\n", t);
      else std::printf("no fault\n");
      return t >= 0 ? 1 : 0;
    }
    if (what == "above") {
      const double s = time_above(c, num(1), num(2), num(3));
      std::printf("time with |omega_hat - omega_m| > %g over [%g, %g] = %.4g s (limit %g s)\n", num(3), num(1), num(2), s, num(4));
      return s <= num(4) ? 0 : 1;
    }
    throw std::invalid_argument("unknown check " + what);
  } catch (const std::exception& e) {
    std::cerr << "afodrive-trace: " << e.what() << "\n";
    return 2;
  }
}
