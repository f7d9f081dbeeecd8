#pragma once
// Main-flux saturation of the magnetising branch of the T circuit (docs/file-formats.md, motor
// file [saturation]). Whatever form a motor file gives, the reader converts it to one curve:
// the magnetising flux linkage psi_m [Wb peak] as an odd, strictly increasing function of the
// magnetising current i_m = |i_s + i_r| [A peak] (stator-referred, amplitude-invariant).
//
//   static inductance       L_m(i_m)     = psi_m(i_m) / i_m
//   incremental inductance  L_m,inc(i_m) = d psi_m / d i_m  (> 0 everywhere, by construction)
//
// Two representations:
//   - a table of knots (i_k, psi_k), interpolated by a monotone cubic Hermite spline
//     (Fritsch-Carlson shape preservation, Fritsch-Butland derivatives), so psi_m is C1 and the
//     incremental inductance is continuous (a stiff solver's Jacobian sees no jumps); the origin
//     is a knot, the curve is odd, and beyond the last knot it continues as a straight line with
//     the last incremental inductance;
//   - the analytic form of the open-source motulator project's saturated induction machine
//     (after Qu, Ranta, Hinkkanen, Luomi, IEEE Trans. Ind. Appl. 2012):
//         L_m(psi_m) = L_mu / (1 + (beta |psi_m|)^S),  so  i_m(psi_m) = psi_m (1 + (beta |psi_m|)^S) / L_mu
//     whose incremental inductance L_mu / (1 + (S + 1)(beta |psi_m|)^S) is positive for S > 0.
// Host code (double); the firmware never sees it.
#include <vector>

namespace afo::cfg {

class MagnetisingCurve {
 public:
  // Knots with 0 < i_1 < i_2 < ... and 0 < psi_1 < psi_2 < ... (the origin is implied).
  // Throws std::invalid_argument otherwise; the motor-file reader checks first and names the key.
  static MagnetisingCurve table(std::vector<double> current, std::vector<double> flux);
  // L_mu > 0 [H], beta > 0 [1/Wb], S > 0; throws std::invalid_argument otherwise.
  static MagnetisingCurve inverse_power(double lm_unsaturated, double beta, double exponent);

  double psi_m(double i_m) const;           // [Wb peak]
  double i_m(double psi_m) const;           // [A peak], the inverse of psi_m()
  double lm_static(double i_m) const;       // psi_m / i_m [H]; the slope at the origin for i_m = 0
  double lm_incremental(double i_m) const;  // d psi_m / d i_m [H]

  bool is_table() const { return !knot_i_.empty(); }
  // Table form: the knots including the origin (knot 0). Empty for the analytic form.
  const std::vector<double>& knot_current() const { return knot_i_; }
  const std::vector<double>& knot_flux() const { return knot_psi_; }
  // Analytic form: the parameters (0 for a table).
  double lm_unsaturated() const { return lm_u_; }
  double beta() const { return beta_; }
  double exponent() const { return s_; }

 private:
  MagnetisingCurve() = default;
  // Table form, i >= 0: segment index k with knot_i_[k] <= i < knot_i_[k+1], or the last one.
  int segment_of_current(double i) const;
  double table_psi(double i) const;      // i >= 0
  double table_slope(double i) const;    // i >= 0
  double table_current(double psi) const;  // psi >= 0
  double analytic_current(double psi) const;  // psi >= 0
  double analytic_psi(double i) const;        // i >= 0

  std::vector<double> knot_i_, knot_psi_, knot_slope_;
  double lm_u_ = 0.0, beta_ = 0.0, s_ = 0.0;
};

}  // namespace afo::cfg
