#pragma once
// The estimator of the unit tests (tests/estimator): the motor of docs/equations.md section 10
// with the firmware's per-unit bases for the default board (docs/architecture.md section 4:
// I_b = 5 A, V_b = 800 V / sqrt(3), omega_b = 2 pi 50 rad/s electrical, psi_b = V_b / omega_b),
// the product's estimator settings (stabilised gain, decoupled Rs law, speed-adaptation gains
// 300 / 30000 rad/s per A/Wb, Rs gain 5 1/s), and the steady state of the machine model that
// the observer is fed with. Needs only estimator/ and numeric/ (and estimator/research for the
// alternative laws' tests).
#include <complex>

#include "estimator/adaptive_flux_observer.h"

namespace afo::test {

// docs/equations.md section 10 [ohm, H], 2 pole pairs.
constexpr double kRs = 38.0061, kRr = 28.0136, kLs = 1.153511, kLr = 1.153511, kLm = 0.993924;
constexpr int kPolePairs = 2;
// Bases.
constexpr double kCurrentBase = 5.0;
constexpr double kVoltageBase = 800.0 / 1.7320508075688772;
constexpr double kSpeedBase = 2.0 * 3.14159265358979323846 * 50.0;  // [rad/s electrical]
constexpr double kFluxBase = kVoltageBase / kSpeedBase;
constexpr double kStep = 1e-4;  // h at 10 kHz [s]

// Derived (docs/equations.md section 1).
constexpr double kLsigma = kLs - kLm * kLm / kLr;
constexpr double kTr = kLr / kRr;
constexpr double kSigma = 1.0 - kLm * kLm / (kLs * kLr);

// h = 1 s and unit bases give the continuous-time SI coefficients (observer_model.h).
inline est::MotorModelParams<float> motor(bool unit_bases) {
  est::MotorModelParams<float> m;
  m.rs = static_cast<float>(kRs);
  m.rr = static_cast<float>(kRr);
  m.ls = static_cast<float>(kLs);
  m.lr = static_cast<float>(kLr);
  m.lm = static_cast<float>(kLm);
  m.current_base = unit_bases ? 1.0f : static_cast<float>(kCurrentBase);
  m.flux_base = unit_bases ? 1.0f : static_cast<float>(kFluxBase);
  m.voltage_base = unit_bases ? 1.0f : static_cast<float>(kVoltageBase);
  m.speed_base = unit_bases ? 1.0f : static_cast<float>(kSpeedBase);
  return m;
}

inline est::ObserverModel<float> continuous_model() { return est::make_observer_model(motor(true), 1.0f); }
inline est::ObserverModel<float> per_unit_model() { return est::make_observer_model(motor(false), static_cast<float>(kStep)); }

// Per unit of the electrical base speed, from rad/s mechanical.
inline float speed_pu(double omega_mech) { return static_cast<float>(omega_mech * kPolePairs / kSpeedBase); }

// Slip margin of the product, S = m slip_max at 2 x rated torque and 0.85 Wb [rad/s electrical].
inline double product_slip_margin() { return 1.2 * kRr * 3.0 / (1.5 * kPolePairs * 0.85 * 0.85); }

// The product's estimator settings in per unit and per step (as make_drive_params derives them).
inline est::ObserverParams<float> observer_params() {
  est::ObserverParams<float> p;
  p.model = per_unit_model();
  p.pole_factor = 1.0f;
  p.slip_margin_step = static_cast<float>(product_slip_margin() * kStep);
  const double speed_gain_scale = kCurrentBase / (kFluxBase * kSpeedBase);
  p.speed.kp = static_cast<float>(300.0 * speed_gain_scale);
  p.speed.ki_step = static_cast<float>(30000.0 * speed_gain_scale * kStep);
  p.speed.min_flux_sq = static_cast<float>((0.2 * 0.85 / kFluxBase) * (0.2 * 0.85 / kFluxBase));
  p.speed.max_speed = speed_pu(1.5 * 300.0);
  p.rs.min_sin_angle = 0.1f;
  p.rs.kp = 0.0f;
  p.rs.ki_step = static_cast<float>(5.0 * kStep);
  p.rs.rs_min = 0.5f * p.model.rs_nominal;
  p.rs.rs_max = 2.0f * p.model.rs_nominal;
  const double i_rated_torque = 1.5 / (1.5 * kPolePairs * (kLm / kLr) * 0.85);  // [A]
  p.rs.min_torque_current = static_cast<float>(0.1 * i_rated_torque / kCurrentBase);
  p.rs.min_stator_frequency = static_cast<float>(1.0 / kSpeedBase);
  p.rs.max_stator_frequency = static_cast<float>(245.0 / kSpeedBase);  // the product rule on this motor
  const double i_mag = 0.85 / kLm / kCurrentBase;
  p.rs.max_speed_change = static_cast<float>(20.0 * kPolePairs / kSpeedBase * kStep);
  p.rs.change_filter = static_cast<float>(kStep / 0.02);
  p.max_flux_sq = static_cast<float>((3.0 * 0.85 / kFluxBase) * (3.0 * 0.85 / kFluxBase));
  p.innovation_filter = static_cast<float>(kStep / 0.02);
  p.divergence_ratio_sq = 0.25f;
  p.min_current_sq = static_cast<float>(0.01 * i_mag * i_mag);
  p.divergence_steps = static_cast<int32_t>(0.2 / kStep);
  return p;
}

// The steady state of the model (observer_model.h, per step) at electrical rotor speed w_r and
// stator frequency w_e [rad per step], rotor flux lam [pu] on the real axis at t = 0: with
// x = X e^{j w_e k}, from the flux equation I = (j w_e - a5 - j w_r) lam / a4, and from the
// current equation V = (j w_e I - a1 I - (a2 - j n w_r) lam) / b.
struct SteadyState {
  std::complex<double> i, lam, v;
};
inline SteadyState steady_state(const est::ObserverModel<float>& m, double rs_pu, double w_r, double w_e, double lam) {
  const std::complex<double> j(0.0, 1.0);
  const double a1 = -(rs_pu * m.rs_to_gamma + m.r_r);
  SteadyState s;
  s.lam = lam;
  s.i = (j * w_e - static_cast<double>(m.a5) - j * w_r) * s.lam / static_cast<double>(m.a4);
  s.v = (j * w_e * s.i - a1 * s.i - (static_cast<double>(m.a2) - j * static_cast<double>(m.n) * w_r) * s.lam) /
        static_cast<double>(m.b);
  return s;
}

inline num::Complex<float> to_complex(const std::complex<double>& z) {
  return num::Complex<float>(static_cast<float>(z.real()), static_cast<float>(z.imag()));
}

// The machine the observer watches, integrated exactly (in double) over each step with the voltage
// held: x+ = x + sum_m A^m f0 / (m+1)!, f0 = A x + B v, to machine precision (|A| <= 0.3 per step).
// Stationary frame, per unit and per step like the observer (observer_model.h):
//   A = [a1(Rs)  a2 - j n w_r ; a4  a5 + j w_r],  B = [b; 0].
struct Machine {
  std::complex<double> i, lam;
  double rs_pu;  // the machine's stator resistance [pu]
  double w_r;    // electrical rotor speed [rad per step]
  void step(const est::ObserverModel<float>& m, const std::complex<double>& v) {
    const std::complex<double> j(0.0, 1.0);
    const std::complex<double> a11 = -(rs_pu * m.rs_to_gamma + m.r_r), a12 = static_cast<double>(m.a2) - j * (m.n * w_r);
    const std::complex<double> a21 = static_cast<double>(m.a4), a22 = static_cast<double>(m.a5) + j * w_r;
    std::complex<double> f1 = a11 * i + a12 * lam + static_cast<double>(m.b) * v, f2 = a21 * i + a22 * lam;
    std::complex<double> d1 = f1, d2 = f2;
    double inv_factorial = 1.0;
    for (int n = 2; n <= 16; ++n) {
      const std::complex<double> g1 = a11 * f1 + a12 * f2, g2 = a21 * f1 + a22 * f2;
      f1 = g1;
      f2 = g2;
      inv_factorial /= n;
      d1 += inv_factorial * f1;
      d2 += inv_factorial * f2;
    }
    i += d1;
    lam += d2;
  }
};

}  // namespace afo::test
