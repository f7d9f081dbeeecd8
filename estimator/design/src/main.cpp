// afodrive-design: the design method of Zaky (2009), sections 3-5, from the state-space model with
// the corrections of docs/equations.md. Writes CSV tables, a summary and (with
// /usr/bin/python3 + matplotlib) PNG figures under --out. See docs/analysis.md.
// This file is the command line and the order of the analyses; each analysis is one function
// (analyses.h).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "analyses.h"
#include "config/config_error.h"
#include "hal_host/drive_config_io.h"

using namespace afo::design;
using namespace afo::design::tool;

namespace {

// --motor-header: the design's motor as a C++03 header for a target build.
int write_motor_header_file(const DesignSpec& spec, const std::string& path) {
  std::ofstream f(path);
  if (!f) {
    std::cerr << "error: cannot write " << path << "\n";
    return 2;
  }
  afo::host::write_motor_header(f, afo::host::motor_config(spec.motor), fs::path(spec.motor_file).filename().string(),
                                spec.motor.name);
  std::cerr << "  wrote " << path << "\n";
  return 0;
}

// --quick: coarse grids.
void coarsen(DesignSpec& spec) {
  spec.map_speed_points = std::min(spec.map_speed_points, 21);
  spec.map_load_points = std::min(spec.map_load_points, 15);
  spec.region_points = std::min(spec.region_points, 15);
  spec.rs_points = std::min(spec.rs_points, 21);
}

// Every analysis in the summary's order; returns the speed-adaptation PI.
PiDesign run_design(const Ctx& c, const fs::path& out, const std::string& emit_path, const std::string& emit_scenario,
                    bool no_plots) {
  std::ostringstream md;
  md << std::setprecision(6);
  summary_header(c, md);
  observer_gain_table(c, out, md);
  transfer_functions(c, out, md);
  bode_table(c, out);
  const SpeedAdaptation sa = speed_adaptation(c, md);
  margins_over_speed(c, sa.pi, out, md);
  kp_ki_regions(c, sa.pi, out, md);
  root_loci(c, sa.pi, out);
  stability_map(c, sa.pi, out, md);
  rs_sensitivity(c, sa.pi, out, md);
  if (!emit_path.empty()) {
    write_emit_config(emit_path, c, sa.pi, sa.margins, emit_scenario);
    md << "Firmware configuration written to " << emit_path << " (--emit-config).\n\n";
    std::cerr << "  wrote " << emit_path << "\n";
  }
  {
    std::ofstream s(out / "summary.md");
    s << md.str();
  }
  if (!no_plots) run_plot_script(AFO_PLOT_SCRIPT, out, "plots");
  std::cerr << "  summary: " << (out / "summary.md").string() << "\n";
  return sa.pi;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"afodrive-design: observer gains, G(s), Routh-Hurwitz regions, sensitivity, stability maps"};
  std::string design_path, out_dir = "design_out", emit_path;
  bool no_plots = false, quick = false;
  app.add_option("-d,--design", design_path, "design file (designs/*.toml)")->required();
  app.add_option("-o,--out", out_dir, "output folder");
  app.add_option("--emit-config", emit_path, "write the firmware configuration the design implies (TOML)");
  std::string emit_scenario, motor_header;
  app.add_option("--motor-header", motor_header,
                 "only write the design's motor as a C++03 header for a target build (hal/c2000) and exit");
  app.add_option("--scenario", emit_scenario, "with --emit-config: the power stage of this scenario (default: the default one)");
  app.add_flag("--no-plots", no_plots, "CSV and summary only");
  app.add_flag("--quick", quick, "coarse grids (for a first look)");
  bool low_map = false;
  LowSpeedMapOptions map;
  map.speeds = "-30:30:241";
  map.loads = "-1.5:1.5:41";
  map.designs = "zero,pole_placement:1.5,stabilised:1,published:1";
  map.kp = 300.0;
  map.ki = 30000.0;
  map.slow = 1.0;
  app.add_flag("--stability-map", low_map,
               "only the low-speed stability map of every design (G(0) sign, closed-loop eigenvalues, band widths)");
  app.add_option("--map-speeds", map.speeds, "map speed grid FIRST:LAST:POINTS [rad/s mech]")->capture_default_str();
  app.add_option("--map-loads", map.loads, "map load grid FIRST:LAST:POINTS [N m]")->capture_default_str();
  app.add_option("--map-designs", map.designs, "designs DESIGN[:k],... (k: pole factor, default 1)")->capture_default_str();
  app.add_option("--kp", map.kp, "map: speed-adaptation Kp on eps_n [rad/s elec per A/Wb] (firmware default)")
      ->capture_default_str();
  app.add_option("--ki", map.ki, "map: speed-adaptation Ki on eps_n [rad/s^2 elec per A/Wb] (firmware default)")
      ->capture_default_str();
  app.add_option("--map-slow", map.slow, "map: also report the set with max Re(closed-loop eig) > -SLOW [1/s]")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  map.no_plots = no_plots;

  DesignSpec spec;
  try {
    spec = load_design_file(design_path);
  } catch (const afo::cfg::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (!motor_header.empty()) return write_motor_header_file(spec, motor_header);
  if (quick) coarsen(spec);
  const afo::cfg::MotorParams& m = spec.motor;
  const Ctx c{spec, m, spec.flux};
  const fs::path out(out_dir);
  fs::create_directories(out);
  if (low_map) {
    try {
      low_speed_map(spec, out, map);
      return 0;
    } catch (const std::invalid_argument& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
  }
  std::cerr << "afodrive-design: motor '" << m.name << "', gain " << to_string(spec.gain) << ", k = " << spec.k
            << ", flux " << c.lam << " Wb -> " << out << "\n";
  const PiDesign pi = run_design(c, out, emit_path, emit_scenario, no_plots);
  std::cout << "Kp = " << pi.kp << "  Ki = " << pi.ki << "  (normalised; slowest eigenvalue " << pi.slowest
            << " 1/s at " << spec.reference_speed << " rad/s)\n";
  return 0;
}
