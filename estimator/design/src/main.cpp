// afodrive-design: the design method of Zaky (2009), sections 3-5, from the state-space model with
// the corrections of docs/equations.md. Writes CSV tables, a summary and (with
// /usr/bin/python3 + matplotlib) PNG figures under --out. See docs/analysis.md.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <unistd.h>

#include "config/config_error.h"
#include "design/analysis.h"
#include "design/design_file.h"
#include "hal_host/drive_config_io.h"
#include "hal_host/scenario.h"

namespace fs = std::filesystem;
using namespace afo::design;

namespace {

struct Csv {
  std::ofstream f;
  Csv(const fs::path& p, const std::string& header) : f(p) {
    if (!f) throw std::runtime_error("cannot write " + p.string());
    f << std::setprecision(10) << header << "\n";
  }
  template <typename... A>
  void row(const A&... a) {
    bool first = true;
    ((f << (first ? "" : ",") << a, first = false), ...);
    f << "\n";
  }
};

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

struct Ctx {
  const DesignSpec& d;
  const afo::cfg::MotorParams& m;
  double lam;
  OperatingPoint op(double w, double t) const { return field_oriented(m, w, t, lam); }
  Gains gains(GainDesign g, const OperatingPoint& o) const {
    return observer_gains(m, g, d.k, o.omega_r, m.rs);
  }
  Linearised lin(GainDesign g, const OperatingPoint& o) const { return linearise(m, o, gains(g, o)); }
};

// --emit-config: the whole firmware configuration (firmware/config_fields.h) that the design
// implies: the product configuration of the motor (firmware/default_config.h) on the scenario's
// power stage (or the default one), with the design's pole factor and speed-adaptation gains. A
// scenario applies it with [scenario] drive_config (hal_host/drive_config_io.h).
void write_emit_config(const fs::path& p, const Ctx& c, const PiDesign& pi, const Margins& mg,
                       const std::string& scenario_path) {
  if (c.d.gain != GainDesign::stabilised)
    throw std::invalid_argument("--emit-config: the firmware has only the stabilised gain (observer.gain = \"" +
                                std::string(to_string(c.d.gain)) + "\" is a research option of the host tools)");
  afo::fw::DriveConfig config;
  if (scenario_path.empty()) {
    afo::plant::PlantConfig plant;  // the default power stage of docs/file-formats.md
    config = afo::host::product_drive_config(c.m, plant);
  } else {
    const afo::host::Scenario s = afo::host::load_scenario(scenario_path);
    if (fs::weakly_canonical(s.plant.motor.source_file) != fs::weakly_canonical(c.d.motor_file))
      throw std::invalid_argument("--emit-config: scenario " + scenario_path + " runs motor " + s.plant.motor.source_file +
                                  ", the design is for " + c.d.motor_file);
    config = s.drive;
  }
  config.estimator.pole_factor = static_cast<float>(c.d.k);
  config.estimator.speed_kp = static_cast<float>(pi.kp);
  config.estimator.speed_ki = static_cast<float>(pi.ki);
  std::ofstream f(p);
  if (!f) throw std::runtime_error("cannot write " + p.string());
  f << std::setprecision(10);
  f << "# Firmware configuration designed by afodrive-design from " << c.d.source_file << "\n"
    << "# motor: " << c.d.motor_file << " (" << c.m.name << ")"
    << (scenario_path.empty() ? std::string(", default power stage") : ", power stage of " + scenario_path) << "\n"
    << "# Speed-adaptation gains on the flux-normalised signal eps / |lam_hat|^2; reference point "
    << c.d.reference_speed << " rad/s mech, " << c.d.reference_load << " N m: slowest closed-loop eigenvalue "
    << pi.slowest << " 1/s, gain margin " << mg.gain_low << " .. " << mg.gain_high << ", phase margin "
    << mg.phase_margin_deg << " deg.\n"
    << "# Every field the firmware uses (docs/file-formats.md, configuration files); a scenario names this\n"
    << "# file in [scenario] drive_config.\n\n";
  afo::host::write_drive_config(f, config);
}

std::vector<double> parse_grid(const std::string& text, const char* what) {
  const size_t p1 = text.find(':'), p2 = p1 == std::string::npos ? p1 : text.find(':', p1 + 1);
  double a = 0, b = 0;
  int n = 0;
  try {
    if (p2 == std::string::npos) throw std::invalid_argument("");
    size_t u1 = 0, u2 = 0, u3 = 0;
    const std::string s1 = text.substr(0, p1), s2 = text.substr(p1 + 1, p2 - p1 - 1), s3 = text.substr(p2 + 1);
    a = std::stod(s1, &u1);
    b = std::stod(s2, &u2);
    n = std::stoi(s3, &u3);
    if (u1 != s1.size() || u2 != s2.size() || u3 != s3.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument(std::string(what) + " '" + text + "': expected FIRST:LAST:POINTS");
  }
  if (n < 2 || n > 20001 || !(b > a))
    throw std::invalid_argument(std::string(what) + " '" + text + "': need LAST > FIRST and 2..20001 points");
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

// --stability-map: the low-speed (speed x load) map of every design with the firmware's
// speed-adaptation gains, and the width of the unstable band around zero stator frequency.
int run_low_speed_map(const DesignSpec& spec, const fs::path& out, const std::string& speeds_text,
                      const std::string& loads_text, const std::string& designs_text, double kp, double ki,
                      double slow, bool no_plots) {
  const afo::cfg::MotorParams& m = spec.motor;
  const std::vector<double> speeds = parse_grid(speeds_text, "--map-speeds");
  const std::vector<double> loads = parse_grid(loads_text, "--map-loads");
  const std::vector<MapDesign> designs = parse_map_designs(designs_text);
  if (!(kp >= 0.0) || !(ki > 0.0) || !(slow > 0.0)) throw std::invalid_argument("need --kp >= 0, --ki > 0, --map-slow > 0");
  std::cerr << "afodrive-design --stability-map: motor '" << m.name << "', " << speeds.size() << " x " << loads.size()
            << " points, Kp = " << kp << ", Ki = " << ki << " on eps_n, flux " << spec.flux << " Wb -> " << out << "\n";
  Csv r(out / "lowspeed_map.csv", "design,k,speed_m,load,omega_e,G0n,observer_max_re,cl_max_re,g0_negative,cl_unstable,cl_slow");
  Csv bs(out / "lowspeed_bands.csv",
         "design,k,criterion,grid_points,grid_points_bad,half_width,omega_e_min,omega_e_max,reaches_grid_edge,worst_speed_m,worst_load");
  std::ostringstream md;
  md << std::setprecision(4);
  md << "# afodrive-design --stability-map\n\nMotor: " << m.name << " (" << spec.motor_file << "), flux " << spec.flux
     << " Wb peak. Grid: speeds " << speeds_text << " rad/s mech x loads " << loads_text
     << " N m. Speed adaptation Kp = " << kp << ", Ki = " << ki
     << " on eps_n (rad/s elec per A/Wb). Linearised at the field-oriented steady state, gain scheduled on omega_hat "
        "= omega_r; observer + PI speed adaptation (5 states), plant held.\n\n"
     << "Band half-width = largest |omega_e| (electrical rad/s) of the set, its ends refined by bisection on the "
        "speed along each load row.\n\n"
     << "| design | k | G(0) < 0: points, half-width | closed loop unstable: points, half-width, omega_e range | "
        "closed loop slower than -" << slow << " 1/s: points, half-width |\n|---|---|---|---|---|\n";
  const int total = static_cast<int>(designs.size());
  int done = 0;
  for (const MapDesign& d : designs) {
    for (double w : speeds)
      for (double t : loads) {
        const MapPoint p = map_point(m, spec.flux, d, kp, ki, w, t);
        const bool g0n = p.g0n < 0.0, cu = p.cl_max_re > 0.0, cs = p.cl_max_re > -slow;
        r.row(to_string(d.design), d.k, w, t, p.omega_e, p.g0n, p.observer_max_re, p.cl_max_re, g0n ? 1 : 0,
              cu ? 1 : 0, cs ? 1 : 0);
      }
    const BandEstimate bg = unstable_band(m, spec.flux, d, kp, ki, speeds, loads, true, 0.0);
    const BandEstimate bu = unstable_band(m, spec.flux, d, kp, ki, speeds, loads, false, 0.0);
    const BandEstimate bw = unstable_band(m, spec.flux, d, kp, ki, speeds, loads, false, slow);
    const int n = static_cast<int>(speeds.size() * loads.size());
    std::ostringstream sn;
    sn << "cl_slower_than_" << slow;
    const std::string slow_name = sn.str();
    for (const auto& [crit, b] : {std::pair<std::string, BandEstimate>{"g0_negative", bg},
                                  {"cl_unstable", bu}, {slow_name, bw}})
      bs.row(to_string(d.design), d.k, crit, n, b.grid_points_bad, b.half_width, b.omega_e_min, b.omega_e_max,
             b.reaches_grid_edge ? 1 : 0, b.worst_speed, b.worst_load);
    auto cell = [](const BandEstimate& b, bool range) {
      std::ostringstream c;
      c << std::setprecision(4) << b.grid_points_bad;
      if (b.grid_points_bad == 0 && b.half_width == 0.0) return c.str() + ", -";
      c << ", " << (b.reaches_grid_edge ? ">= " : "") << b.half_width;
      if (range) c << " (" << b.omega_e_min << " .. " << b.omega_e_max << ")";
      return c.str();
    };
    md << "| " << to_string(d.design) << " | " << d.k << " | " << cell(bg, false) << " | " << cell(bu, true) << " | "
       << cell(bw, false) << " |\n";
    progress("low-speed map", ++done, total);
  }
  md << "\n\">=\": the set reaches the edge of the speed grid, so the band is wider than shown.\n";
  r.f.close();
  bs.f.close();
  {
    std::ofstream f(out / "lowspeed_summary.md");
    f << md.str();
  }
  std::cout << md.str();
  if (!no_plots) {
    const char* py = "/usr/bin/python3";
    const std::string script = AFO_MAP_PLOT_SCRIPT;
    if (!fs::exists(py) || !fs::exists(script)) {
      std::cerr << "  plot skipped: " << (fs::exists(py) ? script : std::string(py)) << " not found\n";
    } else {
      const std::string cmd = std::string(py) + " '" + script + "' '" + out.string() + "'";
      const int rc = std::system(cmd.c_str());
      if (rc != 0) std::cerr << "  plot skipped: the plot script failed (matplotlib missing?), rc=" << rc << "\n";
    }
  }
  return 0;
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
  std::string map_speeds = "-30:30:241", map_loads = "-1.5:1.5:41";
  std::string map_designs = "zero,pole_placement:1.5,stabilised:1,published:1";
  double map_kp = 300.0, map_ki = 30000.0, map_slow = 1.0;
  app.add_flag("--stability-map", low_map,
               "only the low-speed stability map of every design (G(0) sign, closed-loop eigenvalues, band widths)");
  app.add_option("--map-speeds", map_speeds, "map speed grid FIRST:LAST:POINTS [rad/s mech]")->capture_default_str();
  app.add_option("--map-loads", map_loads, "map load grid FIRST:LAST:POINTS [N m]")->capture_default_str();
  app.add_option("--map-designs", map_designs, "designs DESIGN[:k],... (k: pole factor, default 1)")->capture_default_str();
  app.add_option("--kp", map_kp, "map: speed-adaptation Kp on eps_n [rad/s elec per A/Wb] (firmware default)")
      ->capture_default_str();
  app.add_option("--ki", map_ki, "map: speed-adaptation Ki on eps_n [rad/s^2 elec per A/Wb] (firmware default)")
      ->capture_default_str();
  app.add_option("--map-slow", map_slow, "map: also report the set with max Re(closed-loop eig) > -SLOW [1/s]")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  DesignSpec spec;
  try {
    spec = load_design_file(design_path);
  } catch (const afo::cfg::ConfigError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (!motor_header.empty()) {
    std::ofstream f(motor_header);
    if (!f) {
      std::cerr << "error: cannot write " << motor_header << "\n";
      return 2;
    }
    afo::host::write_motor_header(f, afo::host::motor_config(spec.motor), fs::path(spec.motor_file).filename().string(),
                                  spec.motor.name);
    std::cerr << "  wrote " << motor_header << "\n";
    return 0;
  }
  if (quick) {
    spec.map_speed_points = std::min(spec.map_speed_points, 21);
    spec.map_load_points = std::min(spec.map_load_points, 15);
    spec.region_points = std::min(spec.region_points, 15);
    spec.rs_points = std::min(spec.rs_points, 21);
  }
  const afo::cfg::MotorParams& m = spec.motor;
  const Ctx c{spec, m, spec.flux};
  const fs::path out(out_dir);
  fs::create_directories(out);
  if (low_map) {
    try {
      return run_low_speed_map(spec, out, map_speeds, map_loads, map_designs, map_kp, map_ki, map_slow, no_plots);
    } catch (const std::invalid_argument& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
  }
  std::cerr << "afodrive-design: motor '" << m.name << "', gain " << to_string(spec.gain) << ", k = "
            << spec.k << ", flux " << c.lam << " Wb -> " << out << "\n";

  std::ostringstream md;
  md << std::setprecision(6);
  md << "# afodrive-design summary\n\nMotor: " << m.name << " (" << spec.motor_file << ")  \n"
     << "Design file: " << spec.source_file << "  \nObserver gain: " << to_string(spec.gain)
     << ", k = " << spec.k << "; flux " << c.lam << " Wb peak. Speeds are mechanical rad/s.\n\n"
     << "sigma = " << m.sigma() << ", T_r = " << m.t_r() << " s, T_s = " << m.t_s()
     << " s, n = " << m.n() << " 1/H, rho = T_r/(T_s+T_r) = " << regen_band_closed_form(m) << "\n\n";

  // 1. observer gains and poles against speed ------------------------------------------------
  {
    Csv g(out / "observer_gains.csv",
          "design,speed_m,K1,K2,H1,H2,motor_pole1_re,motor_pole1_im,motor_pole2_re,motor_pole2_im,"
          "obs_pole1_re,obs_pole1_im,obs_pole2_re,obs_pole2_im,max_err_vs_k_motor");
    double worst = 0;
    for (GainDesign gd : spec.compare)
      for (int i = 0; i < spec.gain_table_points; ++i) {
        const double w = spec.gain_table_max_speed * i / (spec.gain_table_points - 1);
        const double wr = m.pole_pairs * w;
        const Gains k = observer_gains(m, gd, spec.k, wr, m.rs);
        const Eigen::Vector2cd em = stationary_model(m, wr, m.rs).eigenvalues();
        const auto pm = sorted({em(0), em(1)});
        const Eigen::Vector2cd eo = stationary_observer(m, wr, m.rs, k).eigenvalues();
        const auto po = sorted({eo(0), eo(1)});
        double err = 0;
        if (gd == GainDesign::pole_placement)
          for (const cd& z : po) {
            double best = 1e300;
            for (const cd& y : pm) best = std::min(best, std::abs(z - spec.k * y) / std::abs(z));
            err = std::max(err, best);
          }
        if (gd == GainDesign::pole_placement) worst = std::max(worst, err);
        g.row(to_string(gd), w, k.k1, k.k2, k.h1, k.h2, pm[0].real(), pm[0].imag(), pm[1].real(),
              pm[1].imag(), po[0].real(), po[0].imag(), po[1].real(), po[1].imag(), err);
      }
    md << "## 1. Observer gains\n\nobserver_gains.csv: K1, K2, H1, H2 and stationary-frame poles "
          "(complex form; the real 4x4 has these and their conjugates). Pole placement: largest "
          "relative distance of an observer pole from k x a motor pole over the table = "
       << worst << ".\n\n";
  }

  // 2. G(s) at the chosen speeds --------------------------------------------------------------
  {
    Csv t(out / "gs.csv",
          "design,speed_m,load,omega_e,n0,n1,n2,n3,d0,d1,d2,d3,d4,G0,G0_closed_form,Gn0,"
          "max_pole_re,appD_max_pole_re,appD_verdict");
    Csv pz(out / "gs_poles_zeros.csv", "design,speed_m,load,kind,re,im");
    md << "## 2. G(s) = eps / Delta_omega (state space)\n\n"
       << "| design | speed | load | G(0) | G(0)/lam^2 | dominant pole | Appendix D as printed: max Re pole |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (GainDesign gd : spec.compare)
      for (double w : spec.speeds)
        for (double tl : spec.loads) {
          const OperatingPoint op = c.op(w, tl);
          const Gains k = c.gains(gd, op);
          const Linearised lin = linearise(m, op, k);
          const TransferFunction tf = transfer_function(lin);
          const auto poles = sorted(roots(tf.den));
          const auto zeros = sorted(roots(tf.num));
          const TransferFunction appd = appendix_d_printed(m, op);
          const auto ap = sorted(roots(appd.den));
          const bool appd_unstable = max_real_part(ap) > 0;
          t.row(to_string(gd), w, tl, op.omega_e, tf.num[0], tf.num[1], tf.num[2], tf.num[3],
                tf.den[0], tf.den[1], tf.den[2], tf.den[3], tf.den[4], tf.dc(),
                g0_closed_form(m, op, k), tf.dc() / lin.flux2, max_real_part(poles),
                max_real_part(ap), appd_unstable ? "appendixD_unstable_impossible" : "appendixD_stable_but_wrong");
          for (const cd& z : poles) pz.row(to_string(gd), w, tl, "pole", z.real(), z.imag());
          for (const cd& z : zeros) pz.row(to_string(gd), w, tl, "zero", z.real(), z.imag());
          if (gd == GainDesign::zero)
            for (const cd& z : ap) pz.row("appendixD", w, tl, "pole", z.real(), z.imag());
          md << "| " << to_string(gd) << " | " << w << " | " << tl << " | " << tf.dc() << " | "
             << tf.dc() / lin.flux2 << " | " << cstr(poles[0]) << " | " << max_real_part(ap)
             << (appd_unstable ? " (RHP: impossible)" : "") << " |\n";
        }
    md << "\nAppendix D is only evaluated to show it is wrong; it is never used for design.\n\n";
  }

  // 3. Bode ------------------------------------------------------------------------------------
  {
    Csv b(out / "bode.csv", "design,speed_m,freq,mag_db,phase_deg");
    for (GainDesign gd : spec.compare)
      for (double w : spec.speeds) {
        const Linearised lin = normalised(c.lin(gd, c.op(w, 0.0)));
        const TransferFunction tf = transfer_function(lin);
        for (int i = 0; i <= 300; ++i) {
          const double f = std::pow(10.0, -1.0 + 5.0 * i / 300);
          const cd g = tf.eval(cd(0, f));
          b.row(to_string(gd), w, f, 20 * std::log10(std::abs(g)), std::arg(g) * 180 / M_PI);
        }
      }
  }

  // 4. PI design at the reference point, margins over speed ------------------------------------
  const OperatingPoint ref = c.op(spec.reference_speed, spec.reference_load);
  const TransferFunction tf_ref = transfer_function(normalised(c.lin(spec.gain, ref)));
  const bool given = spec.given_kp > 0.0;
  PiDesign pi;
  if (given) {
    pi.kp = spec.given_kp;
    pi.ki = spec.given_ki;
    pi.slowest = margins(tf_ref, pi.kp, pi.ki).slowest;
    pi.reached = true;
  } else {
    pi = design_pi(tf_ref, spec.bandwidth, spec.ki_over_kp);
  }
  const Margins mg_ref = margins(tf_ref, pi.kp, pi.ki);
  md << "## 4. Speed-adaptation PI (on eps_n = eps/|lam_hat|^2)\n\n";
  if (given)
    md << "Gains given by the design file ([adaptation] kp, ki), verified here at "
       << spec.reference_speed << " rad/s, " << spec.reference_load << " N m.\n\n";
  else
    md << "Design rule: Ki = " << spec.ki_over_kp << " Kp, slowest closed-loop eigenvalue at "
       << spec.reference_speed << " rad/s, " << spec.reference_load << " N m = -" << spec.bandwidth
       << " 1/s.\n\n";
  md
     << (given ? "Gains" : pi.reached ? "Target reached" : "TARGET NOT REACHABLE with this ratio; best possible used")
     << ": **Kp = " << pi.kp << ", Ki = " << pi.ki << "** (unnormalised on eps: Kp = "
     << pi.kp / (c.lam * c.lam) << ", Ki = " << pi.ki / (c.lam * c.lam) << "); slowest eigenvalue "
     << pi.slowest << " 1/s; gain margin x" << mg_ref.gain_low << " .. x" << mg_ref.gain_high
     << "; phase margin " << mg_ref.phase_margin_deg << " deg at " << mg_ref.crossover << " rad/s.\n\n";
  {
    Csv r(out / "margins_vs_speed.csv",
          "design,speed_m,load,omega_e,G0n,slowest,stable,gain_low,gain_high,phase_margin_deg,crossover");
    std::vector<double> loads = {0.0, 0.5 * m.rated_torque, -0.5 * m.rated_torque};
    md << "| speed | load | slowest eig (1/s) | gain range | phase margin (deg) |\n|---|---|---|---|---|\n";
    const int n = 61;
    int done = 0;
    for (GainDesign gd : spec.compare)
      for (double tl : loads)
        for (int i = 0; i < n; ++i) {
          const double w = std::max(0.5, spec.map_speed_max * i / (n - 1));
          const OperatingPoint op = c.op(w, tl);
          const TransferFunction tf = transfer_function(normalised(c.lin(gd, op)));
          const Margins mg = margins(tf, pi.kp, pi.ki);
          r.row(to_string(gd), w, tl, op.omega_e, tf.dc(), mg.slowest, mg.stable ? 1 : 0, mg.gain_low,
                mg.gain_high, mg.phase_margin_deg, mg.crossover);
          progress("margins over speed", ++done, static_cast<int>(spec.compare.size() * loads.size()) * n);
        }
    for (double tl : loads)
      for (double w : spec.speeds) {
        const TransferFunction tf = transfer_function(normalised(c.lin(spec.gain, c.op(w, tl))));
        const Margins mg = margins(tf, pi.kp, pi.ki);
        md << "| " << w << " | " << tl << " | " << mg.slowest << " | x" << mg.gain_low << " .. x"
           << mg.gain_high << " | " << mg.phase_margin_deg << " |\n";
      }
    md << "\n(" << to_string(spec.gain) << " gain; margins_vs_speed.csv has every design.)\n\n";
  }

  // 4b. (Kp, Ki) regions: Lienard-Chipart cross-checked by eigenvalues --------------------------
  {
    Csv r(out / "regions.csv", "speed_m,load,kp,ki,rh_stable,eig_stable,eig_max_re");
    long disagree = 0, total = 0;
    const int np = spec.region_points;
    const double kpmax = spec.region_scale * pi.kp, kimax = spec.region_scale * pi.ki;
    int done = 0;
    const int all = static_cast<int>(spec.speeds.size() * spec.loads.size() * 2);
    for (double w : spec.speeds)
      for (double tl : spec.loads)
        for (double sgn : {1.0, -1.0}) {  // motoring and generating with the same |T|
          if (tl == 0.0 && sgn < 0) { ++done; continue; }
          const Linearised lin = normalised(c.lin(spec.gain, c.op(w, sgn * tl)));
          const TransferFunction tf = transfer_function(lin);
          for (int i = 0; i < np; ++i)
            for (int j = 0; j < np; ++j) {
              const double kp = kpmax * (2.0 * i / (np - 1) - 0.5) ;  // -0.5 .. 1.5 x kpmax
              const double ki = kimax * (2.0 * j / (np - 1) - 1.0);   // -1 .. 1 x kimax
              const bool rh = lienard_chipart_stable(closed_loop_poly(tf, kp, ki));
              const double re = max_real_part_eig(closed_loop_matrix(lin, kp, ki));
              ++total;
              if (rh != (re < 0) && std::abs(re) > 1e-6) ++disagree;
              r.row(w, sgn * tl, kp, ki, rh ? 1 : 0, re < 0 ? 1 : 0, re);
            }
          progress("(Kp, Ki) regions", ++done, all);
        }
    md << "## 4b. (Kp, Ki) stability regions\n\nregions.csv: " << total
       << " grid points; Lienard-Chipart and closed-loop eigenvalues disagree at " << disagree
       << " (points within 1e-6 of the boundary excluded).\n\n";
  }

  // 5. root loci against the adaptation gain ----------------------------------------------------
  {
    Csv r(out / "root_locus.csv", "speed_m,load,alpha,kp,ki,re,im");
    for (double w : spec.speeds) {
      const TransferFunction tf = transfer_function(normalised(c.lin(spec.gain, c.op(w, 0.0))));
      for (int i = 0; i <= 200; ++i) {
        const double a = std::pow(10.0, -3.0 + 6.0 * i / 200);
        for (const cd& z : roots(closed_loop_poly(tf, a * pi.kp, a * pi.ki)))
          r.row(w, 0.0, a, a * pi.kp, a * pi.ki, z.real(), z.imag());
      }
    }
  }

  // 6. stability map over (speed, load) ---------------------------------------------------------
  {
    Csv r(out / "stability_map.csv",
          "design,speed_m,load,omega_e,we_over_wr,G0,observer_max_re,cl_max_re,cl_stable");
    md << "## 6. Stability map (speed x load, motoring and generating)\n\n"
       << "K = 0 regenerating band boundary omega_e/omega_r (state space, bisection) vs rho = "
       << regen_band_closed_form(m) << ":";
    for (double w : {10.0, 100.0}) {
      md << " " << w << " rad/s -> "
         << regen_band_boundary(m, GainDesign::zero, spec.k, w, c.lam, 0.2, 0.95) << ";";
    }
    md << " pole placement (k = " << spec.k << ") at 100 rad/s -> "
       << regen_band_boundary(m, GainDesign::pole_placement, spec.k, 100.0, c.lam, 0.2, 0.999)
       << " (k rho = " << spec.k * regen_band_closed_form(m) << ").\n\n"
       << "| design | points with G(0) < 0 | closed loop unstable | observer unstable |\n|---|---|---|---|\n";
    const int ns = spec.map_speed_points, nl = spec.map_load_points;
    int done = 0;
    for (GainDesign gd : spec.compare) {
      int neg = 0, unst = 0, obs = 0;
      for (int i = 0; i < ns; ++i)
        for (int j = 0; j < nl; ++j) {
          const double w = spec.map_speed_max * i / (ns - 1);
          const double tl = spec.map_load_max * (2.0 * j / (nl - 1) - 1.0);
          const OperatingPoint op = c.op(w, tl);
          const Linearised lin = normalised(c.lin(gd, op));
          const double g0 = eval_state_space(lin, 0.0).real();
          const double ore = max_real_part_eig(lin.F);
          const double cre = max_real_part_eig(closed_loop_matrix(lin, pi.kp, pi.ki));
          neg += g0 < 0;
          unst += cre >= 0;
          obs += ore >= 0;
          r.row(to_string(gd), w, tl, op.omega_e, op.omega_r != 0 ? op.omega_e / op.omega_r : NAN, g0,
                ore, cre, cre < 0 ? 1 : 0);
        }
      progress("stability map", ++done, static_cast<int>(spec.compare.size()));
      md << "| " << to_string(gd) << " | " << neg << " / " << ns * nl << " | " << unst << " | " << obs << " |\n";
    }
    md << "\n";
  }

  // 7. Rs-mismatch sensitivity ------------------------------------------------------------------
  {
    Csv r(out / "sensitivity.csv",
          "design,speed_m,load,rs_ratio,found,omega_hat_m,error_m,error_pct,stable,max_re,"
          "closed_form_error_m");
    std::vector<double> ratios;
    for (int i = 0; i < spec.rs_points; ++i)
      ratios.push_back(spec.rs_ratio_min + (spec.rs_ratio_max - spec.rs_ratio_min) * i / (spec.rs_points - 1));
    md << "## 7. Rs mismatch (nonlinear steady state, continuation from Rs_hat = Rs)\n\n"
       << "| design | speed | load | slope d omega_hat/d Rs_hat (mech rad/s per ohm) | closed form Rr/(Lm^2 omega_e)/p_p | error at 2 x Rs | equilibrium lost beyond Rs_hat/Rs |\n|---|---|---|---|---|---|---|\n";
    int done = 0;
    const int all = static_cast<int>(spec.compare.size() * spec.sens_speeds.size() * spec.sens_loads_fraction.size());
    for (GainDesign gd : spec.compare)
    for (double w : spec.sens_speeds)
      for (double lf : spec.sens_loads_fraction) {
        const double tl = lf * m.rated_torque;
        const OperatingPoint op = c.op(w, tl);
        const auto pts = rs_sensitivity(m, op, gd, spec.k, pi.kp, pi.ki, ratios);
        const double closed = m.rr / (m.lm * m.lm * op.omega_e);
        const double slope = rs_sensitivity_slope(m, op, gd, spec.k, 1e-5 * m.rs);
        double lost_hi = NAN, lost_lo = NAN, err2 = NAN;
        for (const auto& p : pts) {
          const double wh = p.omega_hat / m.pole_pairs;
          r.row(to_string(gd), w, tl, p.rs_ratio, p.found ? 1 : 0, wh, wh - w,
                100 * (wh - w) / w, p.stable ? 1 : 0, p.max_re, closed * (p.rs_ratio - 1) * m.rs / m.pole_pairs);
          if (!p.found && p.rs_ratio > 1 && std::isnan(lost_hi)) lost_hi = p.rs_ratio;
          if (!p.found && p.rs_ratio < 1) lost_lo = p.rs_ratio;
          if (std::abs(p.rs_ratio - 2.0) < 1e-9 && p.found) err2 = wh - w;
        }
        md << "| " << to_string(gd) << " | " << w << " | " << tl << " | " << slope / m.pole_pairs << " | " << closed / m.pole_pairs
           << " | " << err2 << " rad/s | ";
        if (!std::isnan(lost_lo)) md << "below " << lost_lo << " ";
        if (!std::isnan(lost_hi)) md << "above ~" << lost_hi;
        if (std::isnan(lost_lo) && std::isnan(lost_hi)) md << "never in range";
        md << " |\n";
        progress("Rs sensitivity", ++done, all);
      }
    md << "\n";
  }

  if (!emit_path.empty()) {
    write_emit_config(emit_path, c, pi, mg_ref, emit_scenario);
    md << "Firmware configuration written to " << emit_path << " (--emit-config).\n\n";
    std::cerr << "  wrote " << emit_path << "\n";
  }
  {
    std::ofstream s(out / "summary.md");
    s << md.str();
  }

  if (!no_plots) {
    const char* py = "/usr/bin/python3";
    const std::string script = AFO_PLOT_SCRIPT;
    if (!fs::exists(py) || !fs::exists(script)) {
      std::cerr << "  plots skipped: " << (fs::exists(py) ? script : std::string(py)) << " not found\n";
    } else {
      const std::string cmd = std::string(py) + " '" + script + "' '" + out.string() + "'";
      const int rc = std::system(cmd.c_str());
      if (rc != 0) std::cerr << "  plots skipped: the plot script failed (matplotlib missing?), rc=" << rc << "\n";
    }
  }
  std::cerr << "  summary: " << (out / "summary.md").string() << "\n";
  std::cout << "Kp = " << pi.kp << "  Ki = " << pi.ki << "  (normalised; slowest eigenvalue "
            << pi.slowest << " 1/s at " << spec.reference_speed << " rad/s)\n";
  return 0;
}
