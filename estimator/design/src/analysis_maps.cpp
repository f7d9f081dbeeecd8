// Sections 6 and 7 of the summary: the stability map over (speed, load) and the Rs-mismatch
// sensitivity.
#include <cmath>
#include <vector>

#include "analyses.h"

namespace afo::design::tool {

void stability_map(const Ctx& c, const PiDesign& pi, const fs::path& out, std::ostream& md) {
  const DesignSpec& spec = c.d;
  const afo::cfg::MotorParams& m = c.m;
  Csv r(out / "stability_map.csv", "design,speed_m,load,omega_e,we_over_wr,G0,observer_max_re,cl_max_re,cl_stable");
  md << "## 6. Stability map (speed x load, motoring and generating)\n\n"
     << "K = 0 regenerating band boundary omega_e/omega_r (state space, bisection) vs rho = "
     << regen_band_closed_form(m) << ":";
  for (double w : {10.0, 100.0}) {
    md << " " << w << " rad/s -> " << regen_band_boundary(m, GainDesign::zero, spec.k, w, c.lam, 0.2, 0.95) << ";";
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
        r.row(to_string(gd), w, tl, op.omega_e, op.omega_r != 0 ? op.omega_e / op.omega_r : NAN, g0, ore, cre,
              cre < 0 ? 1 : 0);
      }
    progress("stability map", ++done, static_cast<int>(spec.compare.size()));
    md << "| " << to_string(gd) << " | " << neg << " / " << ns * nl << " | " << unst << " | " << obs << " |\n";
  }
  md << "\n";
}

void rs_sensitivity(const Ctx& c, const PiDesign& pi, const fs::path& out, std::ostream& md) {
  const DesignSpec& spec = c.d;
  const afo::cfg::MotorParams& m = c.m;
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
          r.row(to_string(gd), w, tl, p.rs_ratio, p.found ? 1 : 0, wh, wh - w, 100 * (wh - w) / w, p.stable ? 1 : 0,
                p.max_re, closed * (p.rs_ratio - 1) * m.rs / m.pole_pairs);
          if (!p.found && p.rs_ratio > 1 && std::isnan(lost_hi)) lost_hi = p.rs_ratio;
          if (!p.found && p.rs_ratio < 1) lost_lo = p.rs_ratio;
          if (std::abs(p.rs_ratio - 2.0) < 1e-9 && p.found) err2 = wh - w;
        }
        md << "| " << to_string(gd) << " | " << w << " | " << tl << " | " << slope / m.pole_pairs << " | "
           << closed / m.pole_pairs << " | " << err2 << " rad/s | ";
        if (!std::isnan(lost_lo)) md << "below " << lost_lo << " ";
        if (!std::isnan(lost_hi)) md << "above ~" << lost_hi;
        if (std::isnan(lost_lo) && std::isnan(lost_hi)) md << "never in range";
        md << " |\n";
        progress("Rs sensitivity", ++done, all);
      }
  md << "\n";
}

}  // namespace afo::design::tool
