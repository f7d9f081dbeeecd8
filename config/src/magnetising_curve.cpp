#include "config/magnetising_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace afo::cfg {

namespace {
// Cubic Hermite basis on one segment, t in [0, 1], h the segment width.
double hermite(double t, double h, double y0, double y1, double m0, double m1) {
  const double t2 = t * t, t3 = t2 * t;
  return (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * h * m0 +
         (-2.0 * t3 + 3.0 * t2) * y1 + (t3 - t2) * h * m1;
}
double hermite_slope(double t, double h, double y0, double y1, double m0, double m1) {
  const double t2 = t * t;
  return ((6.0 * t2 - 6.0 * t) * y0 + (3.0 * t2 - 4.0 * t + 1.0) * h * m0 +
          (-6.0 * t2 + 6.0 * t) * y1 + (3.0 * t2 - 2.0 * t) * h * m1) / h;
}
double sign_of(double x) { return x < 0.0 ? -1.0 : 1.0; }

// Root of a strictly increasing f on [lo, hi] with f(lo) <= 0 <= f(hi): Newton steps kept
// inside the bracket, bisection when a step would leave it.
template <class F, class DF>
double bracketed_root(F f, DF df, double lo, double hi) {
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    const double fx = f(x);
    if (fx == 0.0) return x;
    if (fx < 0.0) lo = x; else hi = x;
    const double d = df(x);
    double next = (d > 0.0) ? x - fx / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-15 * std::max(1.0, std::abs(x))) return next;
    x = next;
  }
  return x;
}
}  // namespace

MagnetisingCurve MagnetisingCurve::table(std::vector<double> current, std::vector<double> flux) {
  if (current.size() != flux.size() || current.empty())
    throw std::invalid_argument("magnetising curve: current and flux tables differ in length or are empty");
  for (size_t k = 0; k < current.size(); ++k) {
    const double i_prev = k ? current[k - 1] : 0.0, psi_prev = k ? flux[k - 1] : 0.0;
    if (!(current[k] > i_prev) || !(flux[k] > psi_prev))
      throw std::invalid_argument("magnetising curve: point " + std::to_string(k + 1) +
                                  " does not increase strictly in current and flux");
  }
  MagnetisingCurve c;
  c.knot_i_.push_back(0.0);
  c.knot_psi_.push_back(0.0);
  c.knot_i_.insert(c.knot_i_.end(), current.begin(), current.end());
  c.knot_psi_.insert(c.knot_psi_.end(), flux.begin(), flux.end());
  const size_t n = c.knot_i_.size();
  std::vector<double> h(n - 1), secant(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) {
    h[k] = c.knot_i_[k + 1] - c.knot_i_[k];
    secant[k] = (c.knot_psi_[k + 1] - c.knot_psi_[k]) / h[k];
  }
  c.knot_slope_.assign(n, 0.0);
  // The origin: by odd symmetry the secants on both sides are equal, so the slope is the first one.
  c.knot_slope_[0] = secant[0];
  // Interior knots: weighted harmonic mean of the neighbouring secants (Fritsch-Butland). It lies
  // in (0, 3 min(secants)], inside the Fritsch-Carlson monotonicity box, so every segment
  // increases.
  for (size_t k = 1; k + 1 < n; ++k) {
    const double w1 = 2.0 * h[k] + h[k - 1], w2 = h[k] + 2.0 * h[k - 1];
    c.knot_slope_[k] = (w1 + w2) / (w1 / secant[k - 1] + w2 / secant[k]);
  }
  // The last knot: the last secant, which the straight continuation beyond it keeps.
  c.knot_slope_[n - 1] = secant[n - 2];
  return c;
}

MagnetisingCurve MagnetisingCurve::inverse_power(double lm_unsaturated, double beta, double exponent) {
  if (!(lm_unsaturated > 0.0) || !(beta > 0.0) || !(exponent > 0.0))
    throw std::invalid_argument("magnetising curve: L_mu, beta and S must be positive");
  MagnetisingCurve c;
  c.lm_u_ = lm_unsaturated;
  c.beta_ = beta;
  c.s_ = exponent;
  return c;
}

int MagnetisingCurve::segment_of_current(double i) const {
  const auto it = std::upper_bound(knot_i_.begin(), knot_i_.end(), i);
  const int k = static_cast<int>(it - knot_i_.begin()) - 1;
  return std::min(std::max(k, 0), static_cast<int>(knot_i_.size()) - 2);
}

double MagnetisingCurve::table_psi(double i) const {
  const size_t last = knot_i_.size() - 1;
  if (i >= knot_i_[last]) return knot_psi_[last] + knot_slope_[last] * (i - knot_i_[last]);
  const int k = segment_of_current(i);
  const double h = knot_i_[k + 1] - knot_i_[k];
  return hermite((i - knot_i_[k]) / h, h, knot_psi_[k], knot_psi_[k + 1], knot_slope_[k], knot_slope_[k + 1]);
}

double MagnetisingCurve::table_slope(double i) const {
  const size_t last = knot_i_.size() - 1;
  if (i >= knot_i_[last]) return knot_slope_[last];
  const int k = segment_of_current(i);
  const double h = knot_i_[k + 1] - knot_i_[k];
  return hermite_slope((i - knot_i_[k]) / h, h, knot_psi_[k], knot_psi_[k + 1], knot_slope_[k],
                       knot_slope_[k + 1]);
}

double MagnetisingCurve::table_current(double psi) const {
  const size_t last = knot_psi_.size() - 1;
  if (psi >= knot_psi_[last]) return knot_i_[last] + (psi - knot_psi_[last]) / knot_slope_[last];
  const auto it = std::upper_bound(knot_psi_.begin(), knot_psi_.end(), psi);
  const int k = std::max(static_cast<int>(it - knot_psi_.begin()) - 1, 0);
  return bracketed_root([&](double i) { return table_psi(i) - psi; },
                        [&](double i) { return table_slope(i); }, knot_i_[k], knot_i_[k + 1]);
}

double MagnetisingCurve::analytic_current(double psi) const {
  return psi * (1.0 + std::pow(beta_ * psi, s_)) / lm_u_;
}

double MagnetisingCurve::analytic_psi(double i) const {
  if (i == 0.0) return 0.0;
  // i_m(psi) >= psi / L_mu, so the root lies in [0, L_mu i].
  return bracketed_root([&](double psi) { return analytic_current(psi) - i; },
                        [&](double psi) { return (1.0 + (s_ + 1.0) * std::pow(beta_ * psi, s_)) / lm_u_; },
                        0.0, lm_u_ * i);
}

double MagnetisingCurve::psi_m(double i_m) const {
  const double a = std::abs(i_m);
  return sign_of(i_m) * (is_table() ? table_psi(a) : analytic_psi(a));
}

double MagnetisingCurve::i_m(double psi_m) const {
  const double a = std::abs(psi_m);
  return sign_of(psi_m) * (is_table() ? table_current(a) : analytic_current(a));
}

double MagnetisingCurve::lm_static(double i_m) const {
  if (i_m == 0.0) return is_table() ? knot_slope_[0] : lm_u_;
  return psi_m(i_m) / i_m;
}

double MagnetisingCurve::lm_incremental(double i_m) const {
  const double a = std::abs(i_m);
  if (is_table()) return table_slope(a);
  return lm_u_ / (1.0 + (s_ + 1.0) * std::pow(beta_ * analytic_psi(a), s_));
}

}  // namespace afo::cfg
