#include "hal_host/fixed_point_check.h"

#include <cmath>
#include <cstdio>

#include "config/config_error.h"
#include "firmware/drive_params.h"
#include "firmware/scalar_groups.h"

namespace afo::host {

namespace {

using File = ConfigKey::File;
ConfigKey S(const char* table, const char* key) { return {File::scenario, table, key}; }
ConfigKey M(const char* table, const char* key) { return {File::motor, table, key}; }

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

std::string FixedPointIssue::reason() const {
  std::string r = quantity + " = " + number(value);
  char lim[160];
  if (overflow) {
    std::snprintf(lim, sizeof lim, " does not fit the fixed-point firmware (%s group, Q%d: |x| < %g)",
                  q == 24 ? "control" : "estimator", q, std::ldexp(1.0, 31 - q));
  } else {
    std::snprintf(lim, sizeof lim, " is below the fixed-point firmware's resolution (%s group, Q%d: 2^-%d = %.2g) and becomes 0",
                  q == 24 ? "control" : "estimator", q, q, std::ldexp(1.0, -q));
  }
  r += lim;
  if (!keys.empty()) {
    r += "; set by";
    for (size_t k = 0; k < keys.size(); ++k)
      r += (k ? ", " : " ") + keys[k].table + "." + keys[k].key + (keys[k].file == File::motor ? " (motor file)" : "");
  }
  return r;
}

bool FixedPointIssue::fits() const {
  const double a = std::fabs(value);
  return std::isfinite(value) && a < std::ldexp(1.0, 31 - q) && !(a > 0.0 && a < std::ldexp(1.0, -q));
}

std::vector<FixedPointIssue> fixed_point_issues(const afo::fw::DriveConfig& c) {
  std::vector<FixedPointIssue> out;
  for (FixedPointIssue& q : fixed_point_quantities(c))
    if (!q.fits()) out.push_back(std::move(q));
  return out;
}

std::vector<FixedPointIssue> fixed_point_quantities(const afo::fw::DriveConfig& c) {
  std::vector<FixedPointIssue> out;
  const afo::fw::DriveParams<float> p = afo::fw::make_drive_params<float>(c);
  // Each quantity in the Q of its signal group (firmware/scalar_groups.h).
  const auto add_q = [&](int q, const std::string& quantity, double v, std::vector<ConfigKey> keys) {
    const double a = std::fabs(v);
    out.push_back({quantity, v, !std::isfinite(v) || a >= std::ldexp(1.0, 31 - q), std::move(keys), q});
  };
  const auto add = [&](const std::string& quantity, double v, std::vector<ConfigKey> keys) {
    add_q(24, quantity, v, std::move(keys));
  };
  // Only what the configured mode runs is checked: V/f runs no observer and no controllers, and
  // the sensored and current modes use the encoder, not the estimate (their observer runs
  // alongside for the trace; a coefficient of it that does not fit is not a reason to refuse
  // them). A float build is never checked (load_scenario keeps the result for a fixed-point run).
  const bool closed_loop = c.mode != afo::fw::kModeVoltsPerHertz;
  const bool estimator_used = c.mode == afo::fw::kModeSensorless;
  const auto add_est = [&](const std::string& quantity, double v, std::vector<ConfigKey> keys) {
    if (estimator_used) add_q(afo::fw::kEstimatorQ, quantity, v, std::move(keys));
  };
  const auto add_cl = [&](const std::string& quantity, double v, std::vector<ConfigKey> keys) {
    if (closed_loop) add_q(24, quantity, v, std::move(keys));
  };
  // The keys that set the per-unit bases and the step (firmware/per_unit.h).
  const ConfigKey i_fs = S("sensors", "current_full_scale"), v_fs = S("sensors", "vdc_full_scale");
  const ConfigKey pwm = S("inverter", "pwm_frequency"), bits = S("sensors", "adc_bits");
  const ConfigKey f_rated = M("nameplate", "frequency"), pp = M("motor", "pole_pairs");
  const ConfigKey rs = M("equivalent_circuit", "rs"), rr = M("equivalent_circuit", "rr");
  const ConfigKey ls = M("equivalent_circuit", "ls"), lm = M("equivalent_circuit", "lm");
  const ConfigKey flux = M("operating_limits", "rated_flux"), i_max = M("operating_limits", "max_current");
  const ConfigKey w_max = M("operating_limits", "max_speed");

  // Measurement scaling: code x per-count coefficient (num::times_int), at the full-scale codes.
  const double codes = std::ldexp(1.0, c.board.adc_bits);
  add("current per ADC count (1 / 2^(adc_bits-1) pu)", p.current_per_count, {bits});
  add("current at the full-scale code (2^adc_bits x current per count, pu)", codes * p.current_per_count, {bits});
  add("DC link per ADC count (vdc_full_scale / (2^adc_bits - 1) / V_b, pu)", p.vdc_per_count, {bits, v_fs});
  add("DC link at the full-scale code (pu)", (codes - 1.0) * p.vdc_per_count, {bits, v_fs});

  // Limits the configuration implies, and the products the ISR forms from them.
  add("current limit (max_current / current_full_scale, pu)", p.max_current, {i_fs, i_max});
  add("square of the current limit (control_step: sqrt(max_current^2 - i_d^2), pu^2)",
      static_cast<double>(p.max_current) * p.max_current, {i_fs, i_max});
  add("overcurrent threshold (pu)", p.overcurrent, {i_fs, i_max});
  add_cl("torque limit (control.torque_limit / T_b, pu)", p.torque_limit, {S("control", "torque_limit"), i_fs, M("nameplate", "torque")});
  add("rated flux (rated_flux / psi_b, pu)", p.flux_ref.rated_flux, {v_fs, flux});
  add_est("square of the estimator's flux limit ((max_flux_rel x rated flux)^2, pu^2)", p.observer.max_flux_sq, {v_fs, flux});
  add_est("estimator speed clamp (1.5 x max_speed, pu electrical)", p.observer.speed.max_speed, {w_max, f_rated, pp});
  add("overspeed threshold (pu electrical)", p.overspeed, {w_max, f_rated, pp});
  add("DC-link limits (vdc_max / V_b, pu)", p.vdc_max, {v_fs});
  add("field angle per step at 1 pu speed (omega_b h, rad)", p.speed_to_angle, {pwm, f_rated});
  if (c.mode == afo::fw::kModeSensored || c.mode == afo::fw::kModeCurrent) {  // the encoder is read
    add("encoder speed per count and step (p_p / (omega_b h), pu)", p.encoder.step_to_speed, {pwm, pp, f_rated});
    add("encoder angle per count (rad)", p.encoder.rad_per_count, {S("sensors", "encoder_lines")});
    add("encoder PLL gain kp (2 a h)", p.encoder.kp, {pwm});
    add("encoder PLL gain ki ((a h)^2)", p.encoder.ki, {pwm});
  }

  // Current and speed loops, flux model, field weakening, voltage limit, modulator.
  const ConfigKey bw_c = S("control", "current_bandwidth"), bw_s = S("control", "speed_bandwidth");
  add_cl("current PI kp (pu)", p.current.pi.kp, {bw_c, i_fs, ls});
  add_cl("current PI ki h (pu)", p.current.pi.ki_step, {bw_c, pwm, rs});
  add_cl("leakage reactance omega_b L_sigma / Z_b (pu)", p.current.x_sigma, {i_fs, ls});
  add_cl("speed PI kp (pu)", p.speed.pi.kp, {bw_s, M("mechanics", "inertia"), i_fs});
  add_cl("speed PI ki h (pu)", p.speed.pi.ki_step, {bw_s, pwm, M("mechanics", "inertia")});
  const ConfigKey bw_sl = S("control", "speed_bandwidth_low_speed");
  add_cl("low-speed speed PI kp (pu)", p.speed.pi_low_speed.kp, {bw_sl, M("mechanics", "inertia"), i_fs});
  add_cl("low-speed speed PI ki h (pu)", p.speed.pi_low_speed.ki_step, {bw_sl, pwm, M("mechanics", "inertia")});
  add_cl("low-speed limit (pu)", p.speed.low_speed_limit, {S("control", "low_speed_limit"), f_rated});
  add_cl("low-speed blend (pu)", p.speed.low_speed_blend, {S("control", "low_speed_blend"), f_rated});
  add_cl("speed-reference slew per step (pu)", p.speed.max_accel_step, {S("control", "max_accel"), pwm});
  add_cl("rotor-flux model decay (1 - exp(-h / T_r))", p.flux_model.decay, {pwm, rr});
  add_cl("Lm in pu", p.flux_model.lm_pu, {i_fs, lm});
  add_cl("slip gain (Lm / T_r I_b / (psi_b omega_b), pu)", p.flux_model.slip_gain, {i_fs, rr});
  add_cl("minimum model flux (pu)", p.flux_model.min_flux, {flux});
  add_cl("field-weakening trim gain per step", p.flux_ref.trim_gain_step, {pwm});
  add_cl("field-weakening speed (pu)", p.flux_ref.omega_fw, {f_rated});
  add_cl("stator inductance omega_b Ls / Z_b (pu)", p.voltage_limit.ls, {i_fs, ls});
  add_cl("stator resistance for the voltage limit (pu)", p.voltage_limit.rs, {i_fs, rs});
  add_cl("voltage-limit filter (h / 2 ms)", p.voltage_limit.filter, {pwm});
  add("dead time per period", p.modulator.dead_time_fraction, {S("inverter", "dead_time"), pwm});
  add("device drop (pu)", p.modulator.device_drop, {S("inverter", "device_drop"), v_fs});
  add("dead-time current band (pu)", p.modulator.current_band, {S("control", "deadtime_current_band"), i_fs});
  add("V/f slope (pu)", p.vf_volts_per_speed, {v_fs, M("nameplate", "voltage_ll_rms")});
  add("V/f boost (pu)", p.vf_boost, {v_fs, rs});

  // Estimator (estimator/observer_model.h, speed and Rs adaptation).
  const auto& m = p.observer.model;
  add_est("observer step h (s)", m.step, {pwm});
  add_est("observer gamma h per pu Rs (Z_b / L_sigma h)", m.rs_to_gamma, {i_fs, pwm, ls});
  add_est("nominal Rs (pu)", m.rs_nominal, {i_fs, rs});
  add_est("observer rotor term Lm^2 Rr / (Lr^2 L_sigma) h", m.r_r, {pwm, rr});
  add_est("observer a2 = n / T_r h", m.a2, {pwm, rr});
  add_est("observer n (Lm / (Lr L_sigma) psi_b / I_b)", m.n, {i_fs, lm});
  add_est("observer 1 / n", m.inv_n, {i_fs, lm});
  add_est("observer a4 = Lm / T_r h (pu)", m.a4, {pwm, rr});
  add_est("observer a5 = -h / T_r", m.a5, {pwm, rr});
  add_est("observer b = h / L_sigma (pu)", m.b, {pwm, ls});
  add_est("rotor time constant over 128 steps (T_r / (128 h))", m.tr_over_h_128, {pwm, rr});
  add_est("observer h / (sigma T_r)", m.inv_sigma_tr, {pwm, rr});
  add_est("observer angle per step at 1 pu speed (omega_b h)", m.speed_to_step, {pwm, f_rated});
  add_est("observer slip margin per step (rad)", p.observer.slip_margin_step, {pwm});
  const ConfigKey skp = S("estimator", "speed_kp"), ski = S("estimator", "speed_ki");
  add_est("speed adaptation kp (pu)", p.observer.speed.kp, {skp, i_fs});
  add_est("speed adaptation ki h (pu)", p.observer.speed.ki_step, {ski, pwm, i_fs});
  add_est("speed adaptation flux floor (pu^2)", p.observer.speed.min_flux_sq, {v_fs, flux});
  add_est("Rs adaptation kp", p.observer.rs.kp, {S("estimator", "rs_kp")});
  add_est("Rs adaptation ki h", p.observer.rs.ki_step, {S("estimator", "rs_ki"), pwm});
  add_est("Rs adaptation clamp rs_max (pu)", p.observer.rs.rs_max, {i_fs, rs});
  add_est("Rs adaptation clamp rs_min (pu)", p.observer.rs.rs_min, {i_fs, rs});
  add_est("Rs adaptation torque-current gate (pu)", p.observer.rs.min_torque_current, {i_fs, M("nameplate", "torque")});
  add_est("Rs adaptation stator-frequency gate (pu)", p.observer.rs.min_stator_frequency, {f_rated});
  add_est("Rs adaptation stator-frequency upper gate (pu)", p.observer.rs.max_stator_frequency,
      {S("estimator", "rs_max_stator_frequency"), f_rated});
  add_est("Rs adaptation speed-change gate per step (pu)", p.observer.rs.max_speed_change,
      {S("estimator", "rs_max_accel"), pwm, f_rated});
  add_est("Rs adaptation filter (h / 20 ms)", p.observer.rs.change_filter, {pwm});
  add_est("innovation filter (h / 20 ms)", p.observer.innovation_filter, {pwm});
  add_est("innovation current floor ((0.1 rated_flux / Lm)^2, pu^2)", p.observer.min_current_sq, {i_fs, flux, lm});

  // Protection.
  add_cl("stall speed error (pu)", p.stall_speed_error, {w_max, f_rated});
  add_cl("stall acceleration per speed-loop step (pu)", p.stall_min_accel, {pwm, f_rated});
  add_cl("stall filter", p.stall_filter, {pwm});
  add("open-phase current threshold (pu)", p.open_phase_current, {i_fs, flux, lm});
  add_cl("open-phase reference filter (h / (1 / alpha_c + 1.5 h))", p.open_phase_filter, {bw_c, pwm});
  add("current-sum threshold (pu)", p.current_sum_max, {i_fs, i_max});
  return out;
}

void reject_fixed_point_unsafe(const afo::fw::DriveConfig& c, const afo::cfg::TableView& scenario_root,
                               const std::string& motor_file) {
  const std::vector<FixedPointIssue> issues = fixed_point_issues(c);
  if (issues.empty()) return;
  const FixedPointIssue& f = issues.front();
  for (const ConfigKey& k : f.keys) {
    if (k.file == File::scenario) {
      const auto t = scenario_root.optional_table(k.table);
      if (t && t->has(k.key)) t->fail(k.key, f.reason());
    } else {
      afo::cfg::TomlReader motor(motor_file);
      const auto t = motor.root().optional_table(k.table);
      if (t && t->has(k.key)) t->fail(k.key, f.reason());
    }
  }
  scenario_root.table("scenario").fail("", f.reason() + " (defaults)");
}

}  // namespace afo::host
