#include "design/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "design/estimator_double.h"

namespace afo::design {

namespace {
constexpr cd kJ(0.0, 1.0);
Eigen::Vector4d real_vec(cd a, cd b) { return {a.real(), a.imag(), b.real(), b.imag()}; }
}  // namespace

Coefficients coefficients(const cfg::MotorParams& m, double rs) {
  Coefficients c{};
  c.l_sigma = m.ls - m.lm * m.lm / m.lr;
  c.sigma = 1.0 - m.lm * m.lm / (m.ls * m.lr);
  c.t_r = m.lr / m.rr;
  c.t_s = m.ls / rs;
  c.n = m.lm / (m.lr * c.l_sigma);
  c.gamma = rs / c.l_sigma;
  c.a1 = -(c.gamma + m.lm * m.lm * m.rr / (m.lr * m.lr * c.l_sigma));
  c.a2 = c.n / c.t_r;
  c.a4 = m.lm / c.t_r;
  c.a5 = -1.0 / c.t_r;
  c.b = 1.0 / c.l_sigma;
  return c;
}

OperatingPoint field_oriented(const cfg::MotorParams& m, double omega_m, double torque, double flux) {
  if (!(flux > 0.0)) throw std::invalid_argument("field_oriented: flux must be positive");
  const Coefficients k = coefficients(m, m.rs);
  OperatingPoint op;
  op.omega_m = omega_m;
  op.torque = torque;
  op.flux = flux;
  op.omega_r = m.pole_pairs * omega_m;
  op.omega_s = m.rr * torque / (1.5 * m.pole_pairs * flux * flux);
  op.omega_e = op.omega_r + op.omega_s;
  op.lam = cd(flux, 0.0);
  op.i = cd(flux / m.lm, op.omega_s * flux / k.a4);
  op.v = -((k.a1 - kJ * op.omega_e) * op.i + (k.a2 - kJ * k.n * op.omega_r) * op.lam) / k.b;
  return op;
}

double default_slip_margin(const cfg::MotorParams& m) {
  // The firmware's default (hal/host default_drive_config, firmware/drive_params.h): 1.2 x the
  // slip at its torque limit of 2 x rated torque, at rated flux.
  return 1.2 * 2.0 * m.rr * m.rated_torque / (1.5 * m.pole_pairs * m.rated_flux * m.rated_flux);
}

Gains observer_gains(const cfg::MotorParams& m, GainDesign design, double k, double omega_r_hat,
                     double rs_hat, double slip_margin) {
  if (slip_margin < 0.0) slip_margin = default_slip_margin(m);
  est::MotorModelParams<double> p{rs_hat, m.rr, m.ls, m.lr, m.lm, 1.0, 1.0, 1.0, 1.0};
  const est::ObserverModel<double> model = est::make_observer_model(p, 1.0);
  namespace rs = est::research;
  rs::ObserverGainDesign d = rs::kGainZero;
  if (design == GainDesign::pole_placement) d = rs::kGainPolePlacement;
  if (design == GainDesign::stabilised) d = rs::kGainStabilised;
  if (design == GainDesign::published) d = rs::kGainPublished;
  const rs::GainPlan<double> plan = rs::plan_gain(model, rs_hat, d, k, slip_margin);
  const est::ObserverGain<double> g = rs::gain(plan, omega_r_hat);
  Gains out;
  out.k1 = g.current_row.re;
  out.k2 = g.current_row.im;
  out.h1 = g.flux_row.re;
  out.h2 = g.flux_row.im;
  return out;
}

Eigen::Matrix2cd stationary_model(const cfg::MotorParams& m, double omega_r, double rs) {
  const Coefficients k = coefficients(m, rs);
  Eigen::Matrix2cd A;
  A << k.a1, k.a2 - kJ * k.n * omega_r, k.a4, k.a5 + kJ * omega_r;
  return A;
}

Eigen::Matrix2cd stationary_observer(const cfg::MotorParams& m, double omega_r, double rs,
                                     const Gains& g) {
  Eigen::Matrix2cd A = stationary_model(m, omega_r, rs);
  A(0, 0) += g.kc();
  A(1, 0) += g.kf();
  return A;
}

Mat4 real_form(const Eigen::Matrix2cd& M) {
  Mat4 R;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) {
      const cd z = M(r, c);
      R(2 * r, 2 * c) = z.real();
      R(2 * r, 2 * c + 1) = -z.imag();
      R(2 * r + 1, 2 * c) = z.imag();
      R(2 * r + 1, 2 * c + 1) = z.real();
    }
  return R;
}

namespace {
Eigen::Matrix2cd sync_matrix(const Coefficients& k, double omega_e, double omega_r_model,
                             const Gains& g) {
  Eigen::Matrix2cd M;
  M << k.a1 - kJ * omega_e + g.kc(), k.a2 - kJ * k.n * omega_r_model, k.a4 + g.kf(),
      k.a5 - kJ * (omega_e - omega_r_model);
  return M;
}
}  // namespace

Linearised linearise(const cfg::MotorParams& m, const OperatingPoint& op, const Gains& g) {
  const Coefficients k = coefficients(m, m.rs);
  Linearised lin;
  lin.M = sync_matrix(k, op.omega_e, op.omega_r, g);
  lin.F = real_form(lin.M);
  const cd jl = kJ * op.lam;
  lin.b = real_vec(-k.n * jl, jl);
  lin.c << op.lam.imag(), -op.lam.real(), 0.0, 0.0;
  lin.flux2 = std::norm(op.lam);
  return lin;
}

Linearised normalised(Linearised lin) {
  lin.c /= lin.flux2;
  lin.flux2 = 1.0;
  return lin;
}

// ---------------------------------------------------------------- polynomials
namespace {
// Faddeev-LeVerrier: det(sI - A) = sum c_k s^k and adj(sI - A) = sum_{k=1..n} Mk s^(n-k).
void leverrier(const Eigen::MatrixXd& A, Poly& p, std::vector<Eigen::MatrixXd>& adj) {
  const Eigen::Index n = A.rows();
  p.assign(static_cast<size_t>(n) + 1, 0.0);
  p[0] = 1.0;
  adj.clear();
  Eigen::MatrixXd Mk = Eigen::MatrixXd::Zero(n, n);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    Mk = A * Mk + p[static_cast<size_t>(k - 1)] * I;
    adj.push_back(Mk);
    p[static_cast<size_t>(k)] = -(A * Mk).trace() / static_cast<double>(k);
  }
}
}  // namespace

Poly charpoly(const Eigen::MatrixXd& A) {
  Poly p;
  std::vector<Eigen::MatrixXd> adj;
  leverrier(A, p, adj);
  return p;
}

cd polyval(const Poly& p, cd s) {
  cd acc = 0.0;
  for (double c : p) acc = acc * s + c;
  return acc;
}

std::vector<cd> roots(const Poly& p_in) {
  Poly p = p_in;
  double scale = 0.0;
  for (double c : p) scale = std::max(scale, std::abs(c));
  while (!p.empty() && std::abs(p.front()) <= 1e-14 * scale) p.erase(p.begin());
  std::vector<cd> out;
  if (p.size() < 2) return out;
  const Eigen::Index n = static_cast<Eigen::Index>(p.size()) - 1;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index k = 0; k < n; ++k) C(0, k) = -p[static_cast<size_t>(k + 1)] / p[0];
  for (Eigen::Index k = 1; k < n; ++k) C(k, k - 1) = 1.0;
  return eigenvalues(C);
}

Poly poly_add(const Poly& a, const Poly& b) {
  Poly r(std::max(a.size(), b.size()), 0.0);
  for (size_t k = 0; k < a.size(); ++k) r[r.size() - a.size() + k] += a[k];
  for (size_t k = 0; k < b.size(); ++k) r[r.size() - b.size() + k] += b[k];
  return r;
}

Poly poly_mul(const Poly& a, const Poly& b) {
  Poly r(a.size() + b.size() - 1, 0.0);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

TransferFunction transfer_function(const Linearised& lin) {
  Poly d;
  std::vector<Eigen::MatrixXd> adj;
  leverrier(lin.F, d, adj);
  TransferFunction tf;
  tf.den = d;
  // N(s) = c adj(sI - F) b, equal to det(sI - F + b c) - det(sI - F) (checked in the tests).
  for (const Eigen::MatrixXd& Mk : adj) tf.num.push_back((lin.c * Mk * lin.b)(0, 0));
  return tf;
}

cd eval_state_space(const Linearised& lin, cd s) {
  const Eigen::Matrix4cd sI_F = s * Eigen::Matrix4cd::Identity() - lin.F.cast<cd>();
  const Eigen::Vector4cd x = sI_F.partialPivLu().solve(lin.b.cast<cd>());
  return (lin.c.cast<cd>() * x)(0, 0);
}

double im_det_m_closed_form(const cfg::MotorParams& m, const OperatingPoint& op, const Gains& g) {
  const Coefficients k = coefficients(m, m.rs);
  return op.omega_e * (k.gamma - g.k1 + 1.0 / (k.sigma * k.t_r)) +
         op.omega_r * (k.n * g.h1 - k.gamma + g.k1) - (g.k2 + k.n * g.h2) / k.t_r;
}

double g0_closed_form(const cfg::MotorParams& m, const OperatingPoint& op, const Gains& g) {
  const Coefficients k = coefficients(m, m.rs);
  const cd det = sync_matrix(k, op.omega_e, op.omega_r, g).determinant();
  return k.n * std::norm(op.lam) * op.omega_e * im_det_m_closed_form(m, op, g) / std::norm(det);
}

TransferFunction appendix_d_printed(const cfg::MotorParams& m, const OperatingPoint& op) {
  const Coefficients k = coefficients(m, m.rs);
  const double n = k.n, a1 = k.a1, a2 = k.a2, a3 = k.n * op.omega_r, a4 = k.a4, a5 = k.a5;
  const double we = op.omega_e, ws = op.omega_e - op.omega_r;
  const double n0 = n;
  const double n1 = n * a1 + 2 * n * a5 - a2;
  const double n2 = -n * a5 * a5 - n * ws * ws - 2 * n * a1 * a5 + n * a2 * a4 + a3 * ws + a2 * a5 +
                    a1 * a2 - a3 * we;
  const double n3 = n * a1 * a5 * a5 + n * a1 * ws * ws - n * a2 * a4 * a5 + n * a3 * a4 * ws -
                    a1 * a3 * ws - a1 * a2 * a5 - a2 * we * ws + a3 * a5 * we + a4 * a2 * a2 +
                    a4 * a3 * a3;
  const double d1 = -(2 * a1 + 2 * a5);
  const double d2 = a1 * a1 + a5 * a5 + ws * ws + we * we + 4 * a1 * a5 - 2 * a2 * a4;
  const double d3 = 2 * a2 * a4 * a5 + 2 * a3 * a4 * ws - 2 * a1 * a5 * a5 - 2 * a1 * ws * ws -
                    2 * a1 * a1 * a5 + 2 * a1 * a2 * a4 - 2 * a5 * we * we - 2 * a3 * a4 * we;
  const double d4 = -2 * a1 * a2 * a4 * a5 - 2 * a1 * a3 * a4 * ws + a1 * a1 * a5 * a5 +
                    a1 * a1 * ws * ws - 2 * a2 * a4 * we * ws + 2 * a3 * a4 * a5 * we +
                    we * we * a5 * a5 + ws * ws * we * we + a4 * a4 * a2 * a2 + a4 * a4 * a3 * a3;
  const double l2 = std::norm(op.lam);
  TransferFunction tf;
  tf.num = {l2 * n0, l2 * n1, l2 * n2, l2 * n3};
  tf.den = {1.0, d1, d2, d3, d4};
  return tf;
}

// ---------------------------------------------------------------- closed loop
Poly closed_loop_poly(const TransferFunction& tf, double kp, double ki) {
  return poly_add(poly_mul(tf.den, {1.0, 0.0}), poly_mul(tf.num, {kp, ki}));
}

Eigen::MatrixXd closed_loop_matrix(const Linearised& lin, double kp, double ki) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(5, 5);
  A.topLeftCorner(4, 4) = lin.F - kp * lin.b * lin.c;
  A.topRightCorner(4, 1) = -ki * lin.b;
  A.bottomLeftCorner(1, 4) = lin.c;
  return A;
}

bool lienard_chipart_stable(const Poly& p_in) {
  Poly p = p_in;
  while (!p.empty() && p.front() == 0.0) p.erase(p.begin());
  if (p.size() < 2) return false;
  if (p.front() < 0) for (double& c : p) c = -c;
  const int n = static_cast<int>(p.size()) - 1;
  if (!(p.back() > 0.0)) return false;
  // Frequency scaling s = w0 s' keeps the Hurwitz minors well conditioned.
  const double w0 = std::pow(p.back() / p.front(), 1.0 / n);
  std::vector<double> a(static_cast<size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    a[static_cast<size_t>(k)] = p[static_cast<size_t>(k)] / (p[0] * std::pow(w0, k));
    if (!(a[static_cast<size_t>(k)] > 0.0)) return false;
  }
  auto coef = [&](int k) { return (k >= 0 && k <= n) ? a[static_cast<size_t>(k)] : 0.0; };
  Eigen::MatrixXd H(n, n);
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) H(i - 1, j - 1) = coef(2 * j - i);
  for (int k = n - 1; k >= 1; k -= 2) {
    if (!(H.topLeftCorner(k, k).determinant() > 0.0)) return false;
  }
  return true;
}

std::vector<cd> eigenvalues(const Eigen::MatrixXd& A) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  std::vector<cd> out;
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) out.push_back(es.eigenvalues()(k));
  return out;
}

double max_real_part(const std::vector<cd>& z) {
  double m = -std::numeric_limits<double>::infinity();
  for (const cd& x : z) m = std::max(m, x.real());
  return m;
}

double max_real_part_eig(const Eigen::MatrixXd& A) { return max_real_part(eigenvalues(A)); }

PiDesign design_pi(const TransferFunction& tf, double bandwidth, double ratio) {
  auto slowest = [&](double kp) { return max_real_part(roots(closed_loop_poly(tf, kp, ratio * kp))); };
  PiDesign d;
  d.best_possible = std::numeric_limits<double>::infinity();
  double best_kp = 0.0;
  const int steps = 600;
  double prev = 1e-6;
  for (int i = 0; i <= steps; ++i) {
    const double kp = 1e-6 * std::pow(10.0, 13.0 * i / steps);
    const double f = slowest(kp);
    if (f < d.best_possible) { d.best_possible = f; best_kp = kp; }
    if (f <= -bandwidth) {
      double lo = (i == 0) ? kp : prev, hi = kp;  // f(lo) > -bw >= f(hi)
      for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (slowest(mid) <= -bandwidth ? hi : lo) = mid;
      }
      d.kp = hi;
      d.ki = ratio * hi;
      d.slowest = slowest(hi);
      d.reached = true;
      return d;
    }
    prev = kp;
  }
  d.kp = best_kp;
  d.ki = ratio * best_kp;
  d.slowest = d.best_possible;
  return d;
}

Margins margins(const TransferFunction& tf, double kp, double ki) {
  Margins mg;
  const Poly p = closed_loop_poly(tf, kp, ki);
  mg.stable = lienard_chipart_stable(p);
  mg.slowest = max_real_part(roots(p));
  auto stable_at = [&](double a) { return lienard_chipart_stable(closed_loop_poly(tf, a * kp, a * ki)); };
  const double inf = std::numeric_limits<double>::infinity();
  if (!mg.stable) {
    mg.gain_low = mg.gain_high = std::numeric_limits<double>::quiet_NaN();
  } else {
    // Downwards and upwards in decades, then bisection on the first unstable decade.
    auto edge = [&](double dir) {
      double good = 1.0;
      for (int d = 1; d <= 6; ++d) {
        const double a = std::pow(10.0, dir * d);
        if (!stable_at(a)) {
          double bad = a;
          for (int it = 0; it < 100; ++it) {
            const double mid = std::sqrt(good * bad);
            (stable_at(mid) ? good : bad) = mid;
          }
          return good;
        }
        good = a;
      }
      return dir > 0 ? inf : 0.0;
    };
    mg.gain_low = edge(-1.0);
    mg.gain_high = edge(1.0);
  }
  auto L = [&](double w) { const cd s(0.0, w); return tf.eval(s) * (kp + ki / s); };
  mg.phase_margin_deg = std::numeric_limits<double>::quiet_NaN();
  mg.crossover = std::numeric_limits<double>::quiet_NaN();
  const int steps = 2000;
  double w_prev = 1e-3, a_prev = std::abs(L(w_prev)) - 1.0;
  for (int i = 1; i <= steps; ++i) {
    const double w = 1e-3 * std::pow(10.0, 9.0 * i / steps);
    const double a = std::abs(L(w)) - 1.0;
    if ((a_prev > 0) != (a > 0)) {
      double lo = w_prev, hi = w;
      for (int it = 0; it < 100; ++it) {
        const double mid = std::sqrt(lo * hi);
        ((std::abs(L(mid)) - 1.0 > 0) == (a_prev > 0) ? lo : hi) = mid;
      }
      mg.crossover = lo;
      mg.phase_margin_deg = 180.0 + std::arg(L(lo)) * 180.0 / M_PI;
      if (mg.phase_margin_deg > 180.0) mg.phase_margin_deg -= 360.0;
    }
    w_prev = w;
    a_prev = a;
  }
  return mg;
}

// ---------------------------------------------------------------- Rs mismatch
ObserverSteadyState observer_steady_state(const cfg::MotorParams& m, const OperatingPoint& op,
                                          GainDesign design, double k, double omega_hat,
                                          double rs_hat) {
  const Coefficients kh = coefficients(m, rs_hat);
  const Gains g = observer_gains(m, design, k, omega_hat, rs_hat);
  const Eigen::Matrix2cd M = sync_matrix(kh, op.omega_e, omega_hat, g);
  Eigen::Vector2cd rhs(g.kc() * op.i - kh.b * op.v, g.kf() * op.i);
  const Eigen::Vector2cd x = M.partialPivLu().solve(rhs);
  ObserverSteadyState s;
  s.i_hat = x(0);
  s.lam_hat = x(1);
  const cd e = op.i - s.i_hat;
  s.eps = e.real() * s.lam_hat.imag() - e.imag() * s.lam_hat.real();
  return s;
}

namespace {
double eps_n(const cfg::MotorParams& m, const OperatingPoint& op, GainDesign d, double k, double w,
             double rs_hat) {
  const ObserverSteadyState s = observer_steady_state(m, op, d, k, w, rs_hat);
  return s.eps / std::norm(s.lam_hat);
}

// Newton on eps_n(omega_hat) = 0 from w0. Returns false if it does not converge.
bool solve_equilibrium(const cfg::MotorParams& m, const OperatingPoint& op, GainDesign d, double k,
                       double rs_hat, double w0, double max_jump, double& w, double& slope) {
  w = w0;
  for (int it = 0; it < 60; ++it) {
    const double h = 1e-6 * std::max(1.0, std::abs(w));
    const double f = eps_n(m, op, d, k, w, rs_hat);
    slope = (eps_n(m, op, d, k, w + h, rs_hat) - eps_n(m, op, d, k, w - h, rs_hat)) / (2 * h);
    if (!std::isfinite(f) || !std::isfinite(slope) || slope == 0.0) return false;
    const double dw = -f / slope;
    w += dw;
    if (std::abs(w - w0) > max_jump) return false;
    if (std::abs(dw) <= 1e-12 * std::max(1.0, std::abs(w))) {
      const double hh = 1e-6 * std::max(1.0, std::abs(w));
      slope = (eps_n(m, op, d, k, w + hh, rs_hat) - eps_n(m, op, d, k, w - hh, rs_hat)) / (2 * hh);
      return true;
    }
  }
  return false;
}

// Observer + speed PI as a 5-state nonlinear system with the plant held at op; Jacobian by
// central differences, returns the largest real part of its eigenvalues.
double equilibrium_max_re(const cfg::MotorParams& m, const OperatingPoint& op, GainDesign d,
                          double k, double kp, double ki, double rs_hat, double w_eq) {
  const Coefficients kh = coefficients(m, rs_hat);
  const ObserverSteadyState s0 = observer_steady_state(m, op, d, k, w_eq, rs_hat);
  Eigen::VectorXd y0(5);
  y0 << s0.i_hat.real(), s0.i_hat.imag(), s0.lam_hat.real(), s0.lam_hat.imag(), w_eq / ki;
  auto f = [&](const Eigen::VectorXd& y) {
    const cd ih(y(0), y(1)), lh(y(2), y(3));
    const cd e = op.i - ih;
    const double en = (e.real() * lh.imag() - e.imag() * lh.real()) / std::norm(lh);
    const double w = kp * en + ki * y(4);
    const Gains g = observer_gains(m, d, k, w, rs_hat);
    const Eigen::Matrix2cd M = sync_matrix(kh, op.omega_e, w, g);
    const cd di = M(0, 0) * ih + M(0, 1) * lh + kh.b * op.v - g.kc() * op.i;
    const cd dl = M(1, 0) * ih + M(1, 1) * lh - g.kf() * op.i;
    Eigen::VectorXd out(5);
    out << di.real(), di.imag(), dl.real(), dl.imag(), en;
    return out;
  };
  Eigen::MatrixXd Jm(5, 5);
  for (int c = 0; c < 5; ++c) {
    const double h = 1e-7 * std::max(1.0, std::abs(y0(c)));
    Eigen::VectorXd yp = y0, ym = y0;
    yp(c) += h;
    ym(c) -= h;
    Jm.col(c) = (f(yp) - f(ym)) / (2 * h);
  }
  return max_real_part_eig(Jm);
}
}  // namespace

std::vector<SensitivityPoint> rs_sensitivity(const cfg::MotorParams& m, const OperatingPoint& op,
                                             GainDesign design, double k, double kp, double ki,
                                             const std::vector<double>& ratios) {
  std::vector<double> up, down;
  for (double r : ratios) (r >= 1.0 ? up : down).push_back(r);
  std::sort(up.begin(), up.end());
  std::sort(down.begin(), down.end(), std::greater<double>());
  std::vector<SensitivityPoint> out;
  const double scale = std::max(std::abs(op.omega_e), 1.0);
  for (const std::vector<double>* dir : {&down, &up}) {
    double r0 = 1.0, w0 = op.omega_r, dwdr = 0.0, slope0 = 0.0;
    bool lost = false;
    {
      double w, sl;
      if (solve_equilibrium(m, op, design, k, m.rs, op.omega_r, scale, w, sl)) { w0 = w; slope0 = sl; }
      else lost = true;
    }
    for (double target : *dir) {
      double h = target - r0;
      while (!lost && std::abs(target - r0) > 1e-15) {
        const double step = (target > r0) ? std::min(h, target - r0) : std::max(h, target - r0);
        const double r1 = r0 + step;
        const double pred = w0 + dwdr * step;
        double w1, sl1;
        const bool ok = solve_equilibrium(m, op, design, k, r1 * m.rs, pred,
                                          0.25 * scale + std::abs(pred - w0) * 2, w1, sl1) &&
                        (slope0 == 0.0 || (sl1 > 0) == (slope0 > 0));  // a fold was not crossed
        if (ok) {
          dwdr = (w1 - w0) / step;
          r0 = r1;
          w0 = w1;
          slope0 = sl1;
          h = step * 1.5;
        } else {
          h = step * 0.5;
          if (std::abs(h) < 1e-9) lost = true;
        }
        if (std::abs(h) > 0.02) h = (h > 0 ? 0.02 : -0.02);
      }
      SensitivityPoint p;
      p.rs_ratio = target;
      p.found = !lost;
      p.omega_hat = lost ? std::numeric_limits<double>::quiet_NaN() : w0;
      p.depsdw = lost ? std::numeric_limits<double>::quiet_NaN() : slope0;
      if (!lost) {
        p.max_re = equilibrium_max_re(m, op, design, k, kp, ki, target * m.rs, w0);
        p.stable = p.max_re < 0.0;
      } else {
        p.max_re = std::numeric_limits<double>::quiet_NaN();
      }
      out.push_back(p);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const SensitivityPoint& a, const SensitivityPoint& b) { return a.rs_ratio < b.rs_ratio; });
  return out;
}

double rs_sensitivity_slope(const cfg::MotorParams& m, const OperatingPoint& op, GainDesign design,
                            double k, double d_rs) {
  // Implicit differentiation at zero mismatch, where eps(omega_r, Rs) = 0 exactly:
  // d omega_hat / d rs_hat = -(d eps / d rs_hat) / (d eps / d omega_hat), central differences.
  const double dw = 1e-6 * std::max(1.0, std::abs(op.omega_r));
  const double de_dr = (eps_n(m, op, design, k, op.omega_r, m.rs + d_rs) -
                        eps_n(m, op, design, k, op.omega_r, m.rs - d_rs)) / (2 * d_rs);
  const double de_dw = (eps_n(m, op, design, k, op.omega_r + dw, m.rs) -
                        eps_n(m, op, design, k, op.omega_r - dw, m.rs)) / (2 * dw);
  return -de_dr / de_dw;
}

double regen_band_closed_form(const cfg::MotorParams& m) {
  return m.t_r() / (m.t_s() + m.t_r());
}

double regen_band_boundary(const cfg::MotorParams& m, GainDesign design, double k, double omega_m,
                           double flux, double lo, double hi) {
  auto g0 = [&](double ratio) {
    const double omega_r = m.pole_pairs * omega_m;
    const double omega_s = ratio * omega_r - omega_r;
    const double torque = 1.5 * m.pole_pairs * flux * flux * omega_s / m.rr;
    const OperatingPoint op = field_oriented(m, omega_m, torque, flux);
    const Linearised lin = linearise(m, op, observer_gains(m, design, k, op.omega_r, m.rs));
    return eval_state_space(lin, 0.0).real();
  };
  double glo = g0(lo), ghi = g0(hi);
  if ((glo > 0) == (ghi > 0)) return std::numeric_limits<double>::quiet_NaN();
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double gm = g0(mid);
    if ((gm > 0) == (glo > 0)) { lo = mid; glo = gm; } else { hi = mid; }
  }
  return 0.5 * (lo + hi);
}

// ---------------------------------------------------------------- low-speed stability map
std::vector<MapDesign> parse_map_designs(const std::string& text) {
  std::vector<MapDesign> out;
  size_t p = 0;
  while (p <= text.size()) {
    size_t q = text.find(',', p);
    if (q == std::string::npos) q = text.size();
    std::string item = text.substr(p, q - p);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    p = q + 1;
    if (item.empty()) continue;
    MapDesign d;
    const size_t c = item.find(':');
    d.design = parse_gain_design(item.substr(0, c));
    if (c != std::string::npos) {
      size_t used = 0;
      const std::string ks = item.substr(c + 1);
      try {
        d.k = std::stod(ks, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != ks.size() || !(d.k >= 1.0 && d.k <= 10.0))
        throw std::invalid_argument("'" + item + "': the pole factor after ':' must be a number in [1, 10]");
    }
    out.push_back(d);
  }
  if (out.empty()) throw std::invalid_argument("no design given");
  return out;
}

MapPoint map_point(const cfg::MotorParams& m, double flux, const MapDesign& d, double kp, double ki,
                   double speed_m, double load) {
  const OperatingPoint op = field_oriented(m, speed_m, load, flux);
  const Linearised lin = normalised(linearise(m, op, observer_gains(m, d.design, d.k, op.omega_r, m.rs)));
  MapPoint p;
  p.speed_m = speed_m;
  p.load = load;
  p.omega_e = op.omega_e;
  p.g0n = eval_state_space(lin, 0.0).real();
  p.observer_max_re = max_real_part_eig(lin.F);
  p.cl_max_re = max_real_part_eig(closed_loop_matrix(lin, kp, ki));
  return p;
}

BandEstimate unstable_band(const cfg::MotorParams& m, double flux, const MapDesign& d, double kp, double ki,
                           const std::vector<double>& speeds, const std::vector<double>& loads, bool use_g0,
                           double margin) {
  auto bad = [&](double w, double t) {
    const MapPoint p = map_point(m, flux, d, kp, ki, w, t);
    return use_g0 ? p.g0n < 0.0 : p.cl_max_re > -margin;
  };
  auto omega_e = [&](double w, double t) { return field_oriented(m, w, t, flux).omega_e; };
  BandEstimate b;
  bool any = false;
  auto note = [&](double w, double t) {
    const double we = omega_e(w, t);
    if (!any || we < b.omega_e_min) b.omega_e_min = we;
    if (!any || we > b.omega_e_max) b.omega_e_max = we;
    if (!any || std::abs(we) > b.half_width) {
      b.half_width = std::abs(we);
      b.worst_speed = w;
      b.worst_load = t;
    }
    any = true;
  };
  for (double t : loads) {
    std::vector<char> flag(speeds.size());
    for (size_t i = 0; i < speeds.size(); ++i) {
      flag[i] = bad(speeds[i], t);
      b.grid_points_bad += flag[i];
    }
    for (size_t i = 0; i < speeds.size(); ++i) {
      if (!flag[i]) continue;
      note(speeds[i], t);
      if (i == 0 || i + 1 == speeds.size()) b.reaches_grid_edge = true;
      // Refine each edge of the bad run between a good and a bad neighbour.
      for (int dir : {-1, 1}) {
        const long j = static_cast<long>(i) + dir;
        if (j < 0 || j >= static_cast<long>(speeds.size()) || flag[static_cast<size_t>(j)]) continue;
        double in = speeds[i], out = speeds[static_cast<size_t>(j)];
        for (int it = 0; it < 50 && std::abs(in - out) > 1e-9; ++it) {
          const double mid = 0.5 * (in + out);
          (bad(mid, t) ? in : out) = mid;
        }
        note(in, t);
      }
    }
  }
  return b;
}

}  // namespace afo::design
