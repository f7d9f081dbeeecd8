// Closed-form checks of two control blocks, against the formulas of docs/equations.md with the
// motor and board of scenarios/default.toml in SI (double), not against a recorded trace:
//  - the current controller's decoupling and back-EMF feedforward (section 8.1): with no current
//    error and empty integrators its output is exactly the coupling of the machine,
//    v_d = -omega_e L_sigma i_q,  v_q = omega_e (L_sigma i_d + (Lm/Lr) lam_r);
//  - the modulator's dead-time compensation (section 8.6): each leg gains
//    (V_dc t_d / T + v_0) f(i_k) on its duty, f = sign beyond the current band, and the voltage it
//    reports as applied is the reference (the loss is compensated).
#include <gtest/gtest.h>

#include <cmath>

#include "control/current_controller.h"
#include "control/modulator.h"
#include "firmware/drive_params.h"
#include "hal_host/scenario.h"

namespace {

struct Fixture {
  afo::host::Scenario sc = afo::host::load_scenario(std::string(AFO_SOURCE_DIR) + "/scenarios/default.toml");
  afo::fw::DriveParams<float> p = afo::fw::make_drive_params<float>(sc.drive);
};

TEST(ClosedForm, CurrentControllerDecouplesTheAxes) {
  const Fixture f;
  const auto& m = f.sc.drive.motor;
  const auto& b = f.p.base;
  const double l_sigma = double(m.ls) - double(m.lm) * m.lm / m.lr;
  for (double w_si : {-600.0, -100.0, 50.0, 300.0}) {      // omega_e [rad/s electrical]
    for (double id_si : {0.4, 0.855}) {                    // [A]
      for (double iq_si : {-2.0, 0.3, 1.5}) {              // [A]
        const double lam_si = 0.7;                         // rotor flux [Wb]
        const afo::num::Complex<float> i_ref(float(id_si / b.current), float(iq_si / b.current));
        afo::ctl::CurrentControllerState<float> s;         // integrators empty
        bool saturated = true;
        const auto v = afo::ctl::current_control(f.p.current, s, i_ref, i_ref, float(w_si / b.speed),
                                                 float(lam_si / b.flux), 100.0f, saturated);
        const double vd = -w_si * l_sigma * iq_si;
        const double vq = w_si * (l_sigma * id_si + double(m.lm) / m.lr * lam_si);
        EXPECT_FALSE(saturated);
        EXPECT_NEAR(v.re * b.voltage, vd, 1e-4 * std::fabs(vd) + 1e-4) << w_si << " " << id_si << " " << iq_si;
        EXPECT_NEAR(v.im * b.voltage, vq, 1e-4 * std::fabs(vq) + 1e-4) << w_si << " " << id_si << " " << iq_si;
      }
    }
  }
}

TEST(ClosedForm, ModulatorCompensatesTheDeadTimeLoss) {
  Fixture f;
  auto& mod = f.p.modulator;
  mod.compensate = true;
  const double vdc_si = 537.0, td = 1.0e-6, v0 = 0.8;        // [V], [s], [V]
  const double period = 1.0 / f.sc.drive.board.pwm_frequency;
  mod.dead_time_fraction = float(td / period);
  mod.device_drop = float(v0 / f.p.base.voltage);
  const float vdc = float(vdc_si / f.p.base.voltage);
  const double step = vdc_si * td / period + v0;              // the loss of one leg far from zero current [V]
  // Phase currents well beyond the smooth band: i_a > 0, i_b < 0, i_c < 0 and the reverse.
  for (double sign : {1.0, -1.0}) {
    const double ia = 1.0 * sign, ib = -0.4 * sign;          // [A], i_c = -(ia + ib)
    const afo::num::Complex<float> i(float(ia / f.p.base.current),
                                     float((ia + 2.0 * ib) / std::sqrt(3.0) / f.p.base.current));
    const afo::num::Complex<float> v_ref(0.05f, -0.02f);
    const auto out = afo::ctl::modulate(mod, v_ref, i, vdc);
    // Duty differences carry the compensation: (d_a - d_b) V_dc = v_a - v_b + step (f_a - f_b).
    const double f_a = sign, f_b = -sign, f_c = -sign;
    float v3[3];
    afo::ctl::inverse_clarke(v_ref, v3[0], v3[1], v3[2]);
    const double vb = f.p.base.voltage;
    EXPECT_NEAR((out.duty[0] - out.duty[1]) * vdc_si, (v3[0] - v3[1]) * vb + step * (f_a - f_b), 1e-3);
    EXPECT_NEAR((out.duty[0] - out.duty[2]) * vdc_si, (v3[0] - v3[2]) * vb + step * (f_a - f_c), 1e-3);
    // ... and what the inverter applies, reference minus loss plus compensation, is the reference.
    EXPECT_NEAR(out.v_applied.re * vb, v_ref.re * vb, 1e-3);
    EXPECT_NEAR(out.v_applied.im * vb, v_ref.im * vb, 1e-3);
    EXPECT_FALSE(out.clipped);
  }
}

}  // namespace
