#pragma once
// Shared by the plant tests: the paper motor's configuration, the T-equivalent circuit in closed
// form, sinusoidal duties.
#include <array>
#include <cmath>
#include <complex>

#include "config/motor_params.h"
#include "plant_sim/plant.h"

namespace afo::plant::test {

using cplx = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;
constexpr double kSqrt3 = 1.7320508075688772935;
constexpr double kWs = 2.0 * kPi * 50.0;          // supply [rad/s electrical]
constexpr double kSyncMech = kWs / 2.0;           // 157.0796 rad/s
const double kVp = std::sqrt(2.0 / 3.0) * 380.0;  // peak phase voltage

// The paper motor; the energy ledger on (several tests read it; it makes the plant use CVODE).
inline PlantConfig paper_config() {
  PlantConfig c;
  c.integrator.energy_ledger = true;
  c.motor = afo::cfg::paper_motor();
  return c;
}

// T-equivalent circuit, peak amplitude-invariant quantities.
struct Circuit {
  cplx i_s;      // stator current phasor [A peak]
  double pf;     // power factor
  double torque; // [N m]
};
// At stator frequency w [rad/s electrical], slip s and peak phase voltage v.
inline Circuit equivalent_circuit(const afo::cfg::MotorParams& m, double slip, double w = kWs, double v = kVp) {
  const cplx j(0.0, 1.0);
  const double lls = m.ls - m.lm, llr = m.lr - m.lm;
  cplx zpar, ir_ratio;
  if (slip == 0.0) {
    zpar = j * w * m.lm;
    ir_ratio = 0.0;
  } else {
    const cplx zr = m.rr / slip + j * w * llr;
    const cplx zm = j * w * m.lm;
    zpar = zm * zr / (zm + zr);
    ir_ratio = zm / (zm + zr);
  }
  const cplx z = m.rs + j * w * lls + zpar;
  Circuit c;
  c.i_s = v / z;
  c.pf = std::cos(std::arg(z));
  const double ir = std::abs(c.i_s * ir_ratio);
  c.torque = slip == 0.0 ? 0.0 : 1.5 * ir * ir * m.rr / slip * m.pole_pairs / w;
  return c;
}

inline double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// Centred sinusoidal duties of modulation index m at angle th (phase a).
inline std::array<double, 3> sine_duties(double th, double m) {
  return {0.5 + 0.5 * m * std::cos(th), 0.5 + 0.5 * m * std::cos(th - 2.0 * kPi / 3.0),
          0.5 + 0.5 * m * std::cos(th + 2.0 * kPi / 3.0)};
}

}  // namespace afo::plant::test
