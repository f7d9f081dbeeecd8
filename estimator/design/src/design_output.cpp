#include "design_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace afo::design::tool {

Csv::Csv(const fs::path& p, const std::string& header) : f(p) {
  if (!f) throw std::runtime_error("cannot write " + p.string());
  f << std::setprecision(10) << header << "\n";
}

std::vector<cd> sorted(std::vector<cd> z) {
  std::sort(z.begin(), z.end(), [](cd a, cd b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return z;
}

std::string cstr(cd z) {
  std::ostringstream s;
  s << std::setprecision(6) << z.real() << (z.imag() < 0 ? " - " : " + ") << std::abs(z.imag()) << "j";
  return s.str();
}

void progress(const char* what, int done, int total) {
  if (total <= 0) return;
  const int pct = 100 * done / total;
  const int prev = 100 * (done - 1) / total;
  const bool tty = isatty(2);
  const int step = tty ? 5 : 25;
  if (done != total && pct / step == prev / step && done != 1) return;
  std::fprintf(stderr, tty ? "\r  %-24s %3d %% (%d/%d)" : "  %-24s %3d %% (%d/%d)\n", what, pct, done, total);
  if (tty && done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

void run_plot_script(const std::string& script, const fs::path& out, const char* what) {
  const char* py = "/usr/bin/python3";
  if (!fs::exists(py) || !fs::exists(script)) {
    std::cerr << "  " << what << " skipped: " << (fs::exists(py) ? script : std::string(py)) << " not found\n";
    return;
  }
  const std::string cmd = std::string(py) + " '" + script + "' '" + out.string() + "'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) std::cerr << "  " << what << " skipped: the plot script failed (matplotlib missing?), rc=" << rc << "\n";
}

}  // namespace afo::design::tool
