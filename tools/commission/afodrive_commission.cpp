// afodrive-commission --motor FILE [--variant realistic|ideal] [--no-rotation] --out DIR
// The drive identifies its motor and inverter from the nameplate (docs/commissioning.md). Prints
// the identified values against the truth (the motor file, which builds the plant); writes
// DIR/NAME_identified.toml, the trace DIR/NAME_commission.csv and its plot. Exit code 0 when every
// identified value is within the documented accuracy, 1 when not, 2 on bad input.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

#include "commission.h"
#include "config/config_error.h"

int main(int argc, char** argv) {
  CLI::App app{"afodrive-commission: the drive identifies its motor and inverter (docs/commissioning.md)"};
  afo::commission::Options o;
  std::string variant = "realistic";
  app.add_option("--motor", o.motor_path, "motor file: the plant's truth; the firmware is given its nameplate only")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--variant", variant, "realistic (switching inverter, dead time, ADC noise and offsets) or ideal")
      ->check(CLI::IsMember({"realistic", "ideal"}));
  app.add_flag("--no-rotation", o.no_rotation, "the load is coupled: only standstill steps");
  app.add_option("--out", o.out_dir, "output folder")->required();
  CLI11_PARSE(app, argc, argv);
  o.variant = variant == "ideal" ? afo::zoo::Variant::ideal : afo::zoo::Variant::realistic;
  afo::commission::Result r;
  try {
    r = afo::commission::run(o);
  } catch (const afo::cfg::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "afodrive-commission: %s\n", e.what());
    return 2;
  }
  std::printf("motor         %s (%s variant%s)\n", r.motor.c_str(), variant.c_str(), o.no_rotation ? ", no rotation" : "");
  std::printf("run           %.3f s simulated (standstill steps %.3f s), status %d%s\n", r.duration,
              r.standstill_duration, r.status,
              r.status == 1   ? " (valid)"
              : r.status == 3 ? " (a level did not settle)"
              : r.status == 5 ? " (AC fit failed)"
              : r.status == 6 ? " (no-load curve not increasing)"
              : r.status == 7 ? " (the rated flux needs more than the nameplate current: check the nameplate current and voltage)"
                              : "");
  if (r.fault) std::printf("fault         code %d: the run tripped\n", r.fault);
  std::printf("\n| parameter | identified | true | error | limit | |\n|---|---|---|---|---|---|\n");
  for (const auto& c : r.rows) {
    if (c.absolute)
      std::printf("| %s | %.5g %s | %.5g %s | %+.4f V | %.3f V | %s |\n", c.name.c_str(), c.identified, c.unit.c_str(),
                  c.truth, c.unit.c_str(), c.error, c.limit, c.pass ? "ok" : "OUTSIDE");
    else if (c.informative)
      std::printf("| %s | %.5g %s | %.5g %s | %+.3f %% | | %s |\n", c.name.c_str(), c.identified, c.unit.c_str(), c.truth,
                  c.unit.c_str(), 100.0 * c.error,
                  c.name.rfind("psi_m(", 0) == 0 ? "not judged (outside 50-120 %, or no rated flux)" : "not identified");
    else
      std::printf("| %s | %.5g %s | %.5g %s | %+.3f %% | %.2f %% | %s |\n", c.name.c_str(), c.identified, c.unit.c_str(),
                  c.truth, c.unit.c_str(), 100.0 * c.error, 100.0 * c.limit, c.pass ? "ok" : "OUTSIDE");
  }
  std::printf("\nDC test levels (commanded voltage along the axis; docs/equations.md 13.1):\n");
  for (const auto& l : r.levels)
    std::printf("  %-7s I = %9.4f A   V = %9.4f V\n", l.axis == 0 ? "phase a" : "beta", l.current, l.voltage);
  std::printf("\nAC test impedances along the beta axis (docs/equations.md 13.2):\n");
  for (const auto& z : r.impedances)
    std::printf("  %8.3f Hz   Z = %9.4f %+9.4fj ohm\n", z.omega / (2.0 * M_PI), z.re, z.im);
  if (!r.curve.empty()) {
    std::printf("\nNo-load test at %.3f Hz (docs/equations.md 13.3): rated flux psi_m = %.4f Wb; the points:\n",
                r.no_load_frequency, r.rated_flux);
    for (const auto& c : r.curve)
      std::printf("  i_m = %8.4f A   psi_s = %7.4f Wb   psi_m = %7.4f Wb (%5.1f %%)   plant %7.4f Wb   %+.3f %%\n", c.current,
                  c.stator_flux, c.flux, r.rated_flux > 0.0 ? 100.0 * c.flux / r.rated_flux : 0.0, c.true_flux,
                  100.0 * (c.flux / c.true_flux - 1.0));
  } else if (o.no_rotation) {
    std::printf("\nNo-load test skipped (--no-rotation): lm is the nameplate rule's estimate, no [saturation] written.\n");
  }
  std::printf("\n");
  for (const auto& n : r.not_identified) std::printf("| %s | not identified | | | | |\n", n.c_str());
  std::printf("\n");
  if (!r.identified_file.empty()) std::printf("identified    %s\n", r.identified_file.c_str());
  std::printf("trace         %s\n", r.trace_file.c_str());
  const std::string png = r.trace_file.substr(0, r.trace_file.size() - 4) + ".png";
  const std::string cmd = "/usr/bin/python3 " + std::string(AFO_SOURCE_DIR) + "/tools/commission/plot_commission.py '" +
                          r.trace_file + "' '" + png + "' --title '" + r.motor + "' > /dev/null 2>&1";
  if (std::system(cmd.c_str()) == 0) std::printf("plot          %s\n", png.c_str());
  else std::printf("plot          not written (needs /usr/bin/python3 with matplotlib)\n");
  std::printf("result        %s\n", r.pass ? "every identified value within its documented accuracy"
                                           : "NOT within the documented accuracy (see the table)");
  return r.pass ? 0 : 1;
}
