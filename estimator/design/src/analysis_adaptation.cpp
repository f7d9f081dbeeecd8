// Sections 4, 4b and 5 of the summary: the speed-adaptation PI, its margins against speed, the
// (Kp, Ki) stability regions and the root loci.
#include <algorithm>
#include <cmath>
#include <vector>

#include "analyses.h"

namespace afo::design::tool {

SpeedAdaptation speed_adaptation(const Ctx& c, std::ostream& md) {
  const DesignSpec& spec = c.d;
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
  md << (given ? "Gains" : pi.reached ? "Target reached" : "TARGET NOT REACHABLE with this ratio; best possible used")
     << ": **Kp = " << pi.kp << ", Ki = " << pi.ki << "** (unnormalised on eps: Kp = "
     << pi.kp / (c.lam * c.lam) << ", Ki = " << pi.ki / (c.lam * c.lam) << "); slowest eigenvalue "
     << pi.slowest << " 1/s; gain margin x" << mg_ref.gain_low << " .. x" << mg_ref.gain_high
     << "; phase margin " << mg_ref.phase_margin_deg << " deg at " << mg_ref.crossover << " rad/s.\n\n";
  return SpeedAdaptation{pi, mg_ref};
}

void margins_over_speed(const Ctx& c, const PiDesign& pi, const fs::path& out, std::ostream& md) {
  const DesignSpec& spec = c.d;
  const afo::cfg::MotorParams& m = c.m;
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

void kp_ki_regions(const Ctx& c, const PiDesign& pi, const fs::path& out, std::ostream& md) {
  const DesignSpec& spec = c.d;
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
            const double kp = kpmax * (2.0 * i / (np - 1) - 0.5);  // -0.5 .. 1.5 x kpmax
            const double ki = kimax * (2.0 * j / (np - 1) - 1.0);  // -1 .. 1 x kimax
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

void root_loci(const Ctx& c, const PiDesign& pi, const fs::path& out) {
  Csv r(out / "root_locus.csv", "speed_m,load,alpha,kp,ki,re,im");
  for (double w : c.d.speeds) {
    const TransferFunction tf = transfer_function(normalised(c.lin(c.d.gain, c.op(w, 0.0))));
    for (int i = 0; i <= 200; ++i) {
      const double a = std::pow(10.0, -3.0 + 6.0 * i / 200);
      for (const cd& z : roots(closed_loop_poly(tf, a * pi.kp, a * pi.ki)))
        r.row(w, 0.0, a, a * pi.kp, a * pi.ki, z.real(), z.imag());
    }
  }
}

}  // namespace afo::design::tool
