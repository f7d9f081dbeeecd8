// Sections 1-3 of the summary: the observer gains and poles, G(s), Bode.
#include <algorithm>
#include <cmath>

#include "analyses.h"

namespace afo::design::tool {

void summary_header(const Ctx& c, std::ostream& md) {
  const DesignSpec& spec = c.d;
  const afo::cfg::MotorParams& m = c.m;
  md << "# afodrive-design summary\n\nMotor: " << m.name << " (" << spec.motor_file << ")  \n"
     << "Design file: " << spec.source_file << "  \nObserver gain: " << to_string(spec.gain)
     << ", k = " << spec.k << "; flux " << c.lam << " Wb peak. Speeds are mechanical rad/s.\n\n"
     << "sigma = " << m.sigma() << ", T_r = " << m.t_r() << " s, T_s = " << m.t_s()
     << " s, n = " << m.n() << " 1/H, rho = T_r/(T_s+T_r) = " << regen_band_closed_form(m) << "\n\n";
}

void observer_gain_table(const Ctx& c, const fs::path& out, std::ostream& md) {
  const DesignSpec& spec = c.d;
  const afo::cfg::MotorParams& m = c.m;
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

void transfer_functions(const Ctx& c, const fs::path& out, std::ostream& md) {
  const DesignSpec& spec = c.d;
  const afo::cfg::MotorParams& m = c.m;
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

void bode_table(const Ctx& c, const fs::path& out) {
  Csv b(out / "bode.csv", "design,speed_m,freq,mag_db,phase_deg");
  for (GainDesign gd : c.d.compare)
    for (double w : c.d.speeds) {
      const Linearised lin = normalised(c.lin(gd, c.op(w, 0.0)));
      const TransferFunction tf = transfer_function(lin);
      for (int i = 0; i <= 300; ++i) {
        const double f = std::pow(10.0, -1.0 + 5.0 * i / 300);
        const cd g = tf.eval(cd(0, f));
        b.row(to_string(gd), w, f, 20 * std::log10(std::abs(g)), std::arg(g) * 180 / M_PI);
      }
    }
}

}  // namespace afo::design::tool
