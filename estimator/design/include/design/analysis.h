#pragma once
// Design and analysis of the speed-adaptive flux observer (Zaky 2009, sections 3-5) with the
// corrections of docs/equations.md. Host only, double precision, Eigen.
//
// Conventions (docs/equations.md section 0): x = [i_ds, i_qs, lam_dr, lam_qr], e = x - x_hat, J = [[0,-1],[1,0]],
// omega_r electrical, speeds given to the public functions in mechanical rad/s where named *_m.
// Observer: p x_hat = A_hat x_hat + B v + [k_c; k_f] (i_hat - i)   =>   e' = (A + K_f C) e + b Dw
// with b = [-n J lam; J lam] and Dw = omega_r - omega_hat. Adaptation signal
// eps = e_id lamhat_qr - e_iq lamhat_dr (e = i - i_hat) = c e.  G(s) = eps / Dw = c (sI - F)^-1 b.
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "config/motor_params.h"

namespace afo::design {

using cd = std::complex<double>;
using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;
using Row4 = Eigen::RowVector4d;

// ---------------------------------------------------------------- coefficients (docs/equations.md section 1)
struct Coefficients {
  double sigma, l_sigma, t_r, t_s, n, a1, a2, a4, a5, b, gamma;
};
Coefficients coefficients(const cfg::MotorParams& m, double rs);  // rs: the model's stator resistance

// ---------------------------------------------------------------- operating point
// Field-oriented steady state at mechanical speed omega_m, load torque T (= electromagnetic torque
// in steady state, friction ignored) and rotor flux lam, in the synchronous frame aligned with
// the rotor flux (lam_qr = 0).
struct OperatingPoint {
  double omega_m = 0, torque = 0, flux = 0;
  double omega_r = 0, omega_s = 0, omega_e = 0;  // electrical rad/s
  cd i, lam, v;                                  // synchronous frame, peak values
};
OperatingPoint field_oriented(const cfg::MotorParams& m, double omega_m, double torque, double flux);

// ---------------------------------------------------------------- observer gains
enum class GainDesign { zero, pole_placement, stabilised, published };
GainDesign parse_gain_design(const std::string& s);  // throws std::invalid_argument
const char* to_string(GainDesign g);

struct Gains {
  double k1 = 0, k2 = 0, h1 = 0, h2 = 0;  // k_c = K1 + j K2, k_f = H1 + j H2 (SI, continuous)
  cd kc() const { return {k1, k2}; }
  cd kf() const { return {h1, h2}; }
};
// Uses estimator_research/observer_gain_designs.h (plan_gain + gain, which call the product's
// estimator/observer_gain.h for the stabilised design) with h = 1 and unit bases.
// slip_margin [rad/s electrical]: the stabilised design keeps its full speed term (beta = 1) up to
// |omega_r| = slip_margin and then relaxes it so the regenerating band stays beyond that slip.
// Negative: default_slip_margin(m) = 1.2 x the slip at 2 x rated torque and rated flux (the
// firmware default).
double default_slip_margin(const cfg::MotorParams& m);
Gains observer_gains(const cfg::MotorParams& m, GainDesign design, double k, double omega_r_hat,
                     double rs_hat, double slip_margin = -1.0);

// Stationary-frame complex 2x2 model matrix A(omega_r) and observer matrix A + K_f C.
Eigen::Matrix2cd stationary_model(const cfg::MotorParams& m, double omega_r, double rs);
Eigen::Matrix2cd stationary_observer(const cfg::MotorParams& m, double omega_r, double rs,
                                     const Gains& g);

// ---------------------------------------------------------------- linearised error model
struct Linearised {
  Mat4 F;                // A + K_f C, synchronous frame, real 4x4
  Vec4 b;                // dA/domega_r x_hat
  Row4 c;                // eps = c e
  Eigen::Matrix2cd M;    // F in complex form
  double flux2 = 1;      // |lam|^2
};
// Linearisation at an operating point with gain g (gains scheduled on omega_hat = omega_r).
Linearised linearise(const cfg::MotorParams& m, const OperatingPoint& op, const Gains& g);
// The same with c divided by |lam|^2: the flux-normalised signal eps_n = eps / |lam_hat|^2.
Linearised normalised(Linearised lin);

// Real 4x4 form of a complex 2x2 matrix (alpha + j beta -> alpha I + beta J).
Mat4 real_form(const Eigen::Matrix2cd& M);

// ---------------------------------------------------------------- polynomials
// Coefficients in descending powers: p[0] s^n + ... + p[n].
using Poly = std::vector<double>;
Poly charpoly(const Eigen::MatrixXd& A);  // det(sI - A), Faddeev-LeVerrier
cd polyval(const Poly& p, cd s);
std::vector<cd> roots(const Poly& p);     // companion-matrix eigenvalues
Poly poly_add(const Poly& a, const Poly& b);
Poly poly_mul(const Poly& a, const Poly& b);

struct TransferFunction {
  Poly num;  // degree 3 (leading n |lam|^2 c-scale)
  Poly den;  // monic degree 4
  cd eval(cd s) const { return polyval(num, s) / polyval(den, s); }
  double dc() const { return num.back() / den.back(); }
};
// N(s) = det(sI - F + b c) - det(sI - F), D(s) = det(sI - F).
TransferFunction transfer_function(const Linearised& lin);
// Direct evaluation c (sI - F)^-1 b.
cd eval_state_space(const Linearised& lin, cd s);

// Closed form of docs/equations.md section 11: G(0) = n |lam|^2 omega_e Im(det M) / |det M|^2.
double g0_closed_form(const cfg::MotorParams& m, const OperatingPoint& op, const Gains& g);
double im_det_m_closed_form(const cfg::MotorParams& m, const OperatingPoint& op, const Gains& g);

// Appendix D of the paper evaluated exactly as printed (K = 0). Never used for design.
TransferFunction appendix_d_printed(const cfg::MotorParams& m, const OperatingPoint& op);

// ---------------------------------------------------------------- closed-loop speed estimator
// omega_hat = Kp eps + Ki int eps; characteristic polynomial s D(s) + N(s) (Kp s + Ki).
Poly closed_loop_poly(const TransferFunction& tf, double kp, double ki);
// 5x5 state matrix [[F - Kp b c, -Ki b], [c, 0]] on (e, int eps).
Eigen::MatrixXd closed_loop_matrix(const Linearised& lin, double kp, double ki);
// Lienard-Chipart: all coefficients > 0 and the Hurwitz minors Delta_{n-1}, Delta_{n-3}, ... > 0.
bool lienard_chipart_stable(const Poly& p);
double max_real_part(const std::vector<cd>& z);
double max_real_part_eig(const Eigen::MatrixXd& A);
std::vector<cd> eigenvalues(const Eigen::MatrixXd& A);

// Design rule: Ki = ratio Kp, Kp solved by bisection so that the slowest closed-loop eigenvalue
// has real part -bandwidth. If the target cannot be reached, the Kp with the fastest slowest
// eigenvalue is returned and reached = false.
struct PiDesign {
  double kp = 0, ki = 0;
  double slowest = 0;  // max Re of the closed-loop eigenvalues
  bool reached = false;
  double best_possible = 0;  // most negative max-Re found on the scan
};
PiDesign design_pi(const TransferFunction& tf_n, double bandwidth, double ki_over_kp);

// Margins of the loop L(s) = G(s) (Kp + Ki/s).
struct Margins {
  double slowest = 0;          // max Re(closed-loop eig)
  bool stable = false;         // Lienard-Chipart
  double gain_low = 0;         // smallest scale factor alpha (on both Kp, Ki) still stable
  double gain_high = 0;        // largest (inf if none found up to 1e6)
  double phase_margin_deg = 0; // at the last unity-gain crossover (NaN if none)
  double crossover = 0;        // [rad/s]
};
Margins margins(const TransferFunction& tf_n, double kp, double ki);

// ---------------------------------------------------------------- Rs-mismatch steady state
// Plant in the field-oriented steady state op; observer with (omega_hat, rs_hat) and gain design;
// speed adaptation drives eps to zero. Solves eps(omega_hat) = 0.
struct ObserverSteadyState {
  cd i_hat, lam_hat;
  double eps = 0;  // not normalised
};
ObserverSteadyState observer_steady_state(const cfg::MotorParams& m, const OperatingPoint& op,
                                          GainDesign design, double k, double omega_hat,
                                          double rs_hat);
struct SensitivityPoint {
  double rs_ratio = 1;       // rs_hat / rs
  double omega_hat = 0;      // electrical
  bool found = false;        // equilibrium exists on the continuation branch
  bool stable = false;       // closed-loop (observer + PI) eigenvalues in the LHP
  double max_re = 0;
  double depsdw = 0;         // d eps / d omega_hat at the equilibrium (normalised eps)
};
// Continuation from rs_ratio = 1 to each requested ratio (both directions), adaptive steps.
std::vector<SensitivityPoint> rs_sensitivity(const cfg::MotorParams& m, const OperatingPoint& op,
                                             GainDesign design, double k, double kp, double ki,
                                             const std::vector<double>& ratios);
// d omega_hat / d rs_hat at zero mismatch by central difference (electrical rad/s per ohm).
double rs_sensitivity_slope(const cfg::MotorParams& m, const OperatingPoint& op, GainDesign design,
                            double k, double d_rs);

// ---------------------------------------------------------------- regenerating band
// rho = T_r / (T_s + T_r): the K = 0 band 0 < omega_e/omega_r < rho where G(0) < 0.
double regen_band_closed_form(const cfg::MotorParams& m);
// At mechanical speed omega_m > 0 (and flux), the omega_e / omega_r ratio in (lo, hi) where the
// state-space G(0) changes sign, by bisection on the slip.
double regen_band_boundary(const cfg::MotorParams& m, GainDesign design, double k, double omega_m,
                           double flux, double lo, double hi);

// ---------------------------------------------------------------- low-speed stability map
// One design of the map: gain design and its pole factor k.
struct MapDesign {
  GainDesign design = GainDesign::stabilised;
  double k = 1.0;
};
// "zero,pole_placement:1.5,stabilised:1,published" (k defaults to 1); throws std::invalid_argument.
std::vector<MapDesign> parse_map_designs(const std::string& s);

struct MapPoint {
  double speed_m = 0, load = 0, omega_e = 0;  // grid point; omega_e electrical
  double g0n = 0;                             // G(0) / |lam|^2 (state space)
  double observer_max_re = 0;                 // max Re eig(A + K_f C), synchronous frame
  double cl_max_re = 0;                       // max Re of the 5x5 closed loop with (kp, ki) on eps_n
};
// Linearised at the field-oriented steady state (speed_m, load, flux) with the gain scheduled on
// omega_hat = omega_r (the gain's own speed dependence does not enter to first order: the
// innovation is zero at the equilibrium).
MapPoint map_point(const cfg::MotorParams& m, double flux, const MapDesign& d, double kp, double ki,
                   double speed_m, double load);

// The unstable set along each load row of a (speed x load) grid, with its ends refined by
// bisection on the speed: a point is "bad" when cl_max_re > -margin (margin = 0: unstable), or
// when G(0) < 0 if use_g0. Reports the largest |omega_e| in the set (the band half-width around
// zero stator frequency), its signed omega_e range, and whether the set reaches the grid edge (then
// the band is wider than the grid shows).
struct BandEstimate {
  int grid_points_bad = 0;
  double half_width = 0.0;        // max |omega_e| over the bad set [rad/s elec]; 0 if empty
  double omega_e_min = 0.0, omega_e_max = 0.0;
  bool reaches_grid_edge = false;
  double worst_speed = 0.0, worst_load = 0.0;  // where half_width is attained
};
BandEstimate unstable_band(const cfg::MotorParams& m, double flux, const MapDesign& d, double kp, double ki,
                           const std::vector<double>& speeds, const std::vector<double>& loads, bool use_g0,
                           double margin);

}  // namespace afo::design
