#pragma once
// What every analysis of afodrive-design writes with: CSV tables, the progress line on stderr,
// complex numbers in the summary, the plot scripts, and the design context (motor, spec, flux).
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <string>
#include <vector>

#include "design/analysis.h"
#include "design/design_file.h"

namespace afo::design::tool {

namespace fs = std::filesystem;

// One CSV file: the header, then one row per call.
struct Csv {
  std::ofstream f;
  Csv(const fs::path& p, const std::string& header);
  template <typename... A>
  void row(const A&... a) {
    bool first = true;
    ((f << (first ? "" : ",") << a, first = false), ...);
    f << "\n";
  }
};

// Largest real part first, then largest imaginary part.
std::vector<cd> sorted(std::vector<cd> z);
// "re + imj" with six significant digits.
std::string cstr(cd z);
// "  WHAT  PCT % (DONE/TOTAL)" on stderr, every 5 % on a terminal, every 25 % otherwise.
void progress(const char* what, int done, int total);
// Runs /usr/bin/python3 SCRIPT OUT; a missing interpreter, script or matplotlib is reported on
// stderr ("WHAT skipped: ...") and is not an error.
void run_plot_script(const std::string& script, const fs::path& out, const char* what);

// The design being analysed: its file, its motor and the rotor flux of the analysis [Wb peak].
struct Ctx {
  const DesignSpec& d;
  const afo::cfg::MotorParams& m;
  double lam;
  // Field-oriented steady state at w [rad/s mech] and load t [N m].
  OperatingPoint op(double w, double t) const { return field_oriented(m, w, t, lam); }
  Gains gains(GainDesign g, const OperatingPoint& o) const {
    return observer_gains(m, g, d.k, o.omega_r, m.rs);
  }
  Linearised lin(GainDesign g, const OperatingPoint& o) const { return linearise(m, o, gains(g, o)); }
};

}  // namespace afo::design::tool
