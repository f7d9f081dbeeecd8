#include "magnetising_branch.h"

#include <algorithm>
#include <cmath>

namespace afo::plant {
namespace {

// 3-point Gauss-Legendre on [a, b]: exact for the table's cubic segments.
template <class F>
double gauss3(F f, double a, double b) {
  static const double x = std::sqrt(0.6);
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  return h * (5.0 / 9.0 * f(c - h * x) + 8.0 / 9.0 * f(c) + 5.0 / 9.0 * f(c + h * x));
}

}  // namespace

MagnetisingBranch::MagnetisingBranch(const afo::cfg::MotorParams& motor) : curve_(motor.saturation), lm_(motor.lm) {}

double MagnetisingBranch::lm_at_origin() const { return curve_ ? curve_->lm_static(0.0) : lm_; }

double MagnetisingBranch::current(double psi) const { return curve_ ? curve_->i_m(psi) : psi / lm_; }

void MagnetisingBranch::solve_with_leakage(double w, double llr, double& psi, double& i_m, double& l_inc) const {
  if (!curve_) {
    i_m = w * llr / (lm_ + llr);
    psi = lm_ * i_m;
    l_inc = lm_;
    return;
  }
  const afo::cfg::MagnetisingCurve& c = *curve_;
  if (w <= 0.0) {
    psi = i_m = 0.0;
    l_inc = c.lm_incremental(0.0);
    return;
  }
  if (!c.is_table()) {
    // The inverse-power form is explicit in psi, i_m = psi (1 + (beta psi)^S) / L_mu: Newton on
    // g(psi) = i_m(psi) + psi / llr - w in the bracket [0, llr w] (its psi_m(i_m) would be a
    // root of its own at every step).
    const double lmu = c.lm_unsaturated(), beta = c.beta(), s = c.exponent();
    double lo = 0.0, hi = llr * w, x = w / (1.0 / lmu + 1.0 / llr);
    double slope = 1.0 / lmu;  // d i_m / d psi
    for (int it = 0; it < 100; ++it) {
      const double bs = std::pow(beta * x, s);
      const double g = x * (1.0 + bs) / lmu + x / llr - w;
      slope = (1.0 + (s + 1.0) * bs) / lmu;
      if (g == 0.0) break;
      (g < 0.0 ? lo : hi) = x;
      double next = x - g / (slope + 1.0 / llr);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::fabs(next - x) <= 1e-15 * hi;
      x = next;
      if (done) break;
    }
    psi = x;
    const double bs = std::pow(beta * x, s);
    i_m = x * (1.0 + bs) / lmu;
    l_inc = lmu / (1.0 + (s + 1.0) * bs);
    return;
  }
  // g(i) = i + psi_m(i) / llr - w, increasing, g(0) = -w < 0, g(w) > 0: Newton inside the bracket
  // from the linear branch's solution.
  double lo = 0.0, hi = w;
  const double l0 = c.lm_static(0.0);
  double i = w * llr / (l0 + llr);
  for (int it = 0; it < 100; ++it) {
    const double g = i + c.psi_m(i) / llr - w;
    if (g == 0.0) break;
    (g < 0.0 ? lo : hi) = i;
    double next = i - g / (1.0 + c.lm_incremental(i) / llr);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::fabs(next - i) <= 1e-15 * w;
    i = next;
    if (done) break;
  }
  i_m = i;
  psi = c.psi_m(i);
  l_inc = c.lm_incremental(i);
}

double MagnetisingBranch::energy(double psi) const {
  if (!curve_) return 0.5 * psi * psi / lm_;
  const afo::cfg::MagnetisingCurve& c = *curve_;
  if (!c.is_table()) {  // i_m = psi (1 + (beta psi)^S) / L_mu: closed form
    const double s = c.exponent();
    return (0.5 * psi * psi + std::pow(c.beta(), s) * std::pow(psi, s + 2.0) / (s + 2.0)) / c.lm_unsaturated();
  }
  // int_0^psi i dp = i psi - int_0^i psi_m(j) dj (by parts), psi_m cubic between knots.
  const double i_end = c.i_m(psi);
  const auto& knots = c.knot_current();
  const auto f = [&](double j) { return c.psi_m(j); };
  double area = 0.0, a = 0.0;
  for (size_t k = 1; k < knots.size() && knots[k] < i_end; ++k) {
    area += gauss3(f, a, knots[k]);
    a = knots[k];
  }
  area += gauss3(f, a, i_end);
  return i_end * psi - area;
}

}  // namespace afo::plant
