// --stability-map: the low-speed (speed x load) map of every design with the firmware's
// speed-adaptation gains, and the width of the unstable band around zero stator frequency.
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "analyses.h"

namespace afo::design::tool {

namespace {

// FIRST:LAST:POINTS -> POINTS equally spaced values; `what` names the option in errors.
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

// One cell of the band table: points, half-width (">=" when the band reaches the grid's edge),
// and with `range` the omega_e range.
std::string band_cell(const BandEstimate& b, bool range) {
  std::ostringstream c;
  c << std::setprecision(4) << b.grid_points_bad;
  if (b.grid_points_bad == 0 && b.half_width == 0.0) return c.str() + ", -";
  c << ", " << (b.reaches_grid_edge ? ">= " : "") << b.half_width;
  if (range) c << " (" << b.omega_e_min << " .. " << b.omega_e_max << ")";
  return c.str();
}

}  // namespace

void low_speed_map(const DesignSpec& spec, const fs::path& out, const LowSpeedMapOptions& o) {
  const afo::cfg::MotorParams& m = spec.motor;
  const std::vector<double> speeds = parse_grid(o.speeds, "--map-speeds");
  const std::vector<double> loads = parse_grid(o.loads, "--map-loads");
  const std::vector<MapDesign> designs = parse_map_designs(o.designs);
  const double kp = o.kp, ki = o.ki, slow = o.slow;
  if (!(kp >= 0.0) || !(ki > 0.0) || !(slow > 0.0)) throw std::invalid_argument("need --kp >= 0, --ki > 0, --map-slow > 0");
  std::cerr << "afodrive-design --stability-map: motor '" << m.name << "', " << speeds.size() << " x " << loads.size()
            << " points, Kp = " << kp << ", Ki = " << ki << " on eps_n, flux " << spec.flux << " Wb -> " << out << "\n";
  Csv r(out / "lowspeed_map.csv", "design,k,speed_m,load,omega_e,G0n,observer_max_re,cl_max_re,g0_negative,cl_unstable,cl_slow");
  Csv bs(out / "lowspeed_bands.csv",
         "design,k,criterion,grid_points,grid_points_bad,half_width,omega_e_min,omega_e_max,reaches_grid_edge,worst_speed_m,worst_load");
  std::ostringstream md;
  md << std::setprecision(4);
  md << "# afodrive-design --stability-map\n\nMotor: " << m.name << " (" << spec.motor_file << "), flux " << spec.flux
     << " Wb peak. Grid: speeds " << o.speeds << " rad/s mech x loads " << o.loads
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
    md << "| " << to_string(d.design) << " | " << d.k << " | " << band_cell(bg, false) << " | " << band_cell(bu, true)
       << " | " << band_cell(bw, false) << " |\n";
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
  if (!o.no_plots) run_plot_script(AFO_MAP_PLOT_SCRIPT, out, "plot");
}

}  // namespace afo::design::tool
