#ifndef AFODRIVE_FIRMWARE_CONFIG_FIELDS_H
#define AFODRIVE_FIRMWARE_CONFIG_FIELDS_H
// The one declared list of DriveConfig's fields: for each, the table and key by which files name
// it, its unit and the range a file may set. Everything that reads, writes or carries a
// configuration iterates this list: the PIL record format (hal/cortex_m/pil_format.h), the
// scenario and configuration-file readers and the writer of afodrive-design --emit-config
// (hal/host/drive_config_io.h), and the docs test (docs/file-formats.md lists every key). A field
// added to DriveConfig and not here is caught by tests/hil/test_config_agreement.cpp.
//
// Tables: "motor" (from the motor file), "board" (from the scenario's [inverter] and [sensors],
// or the board's own data), "control", "estimator", "protection" (the design: defaults from
// firmware/default_config.h, single values overridable by a scenario or a configuration file) and
// "scenario" (the control mode, named by a string there).
#include <stdint.h>

#include "firmware/drive_config.h"

namespace afo {
namespace fw {

struct ConfigField {
  const char* table;
  const char* key;
  const char* unit;   // "" for a dimensionless number, "bool", "count" for an integer
  float min;          // smallest accepted value (exclusive when min_exclusive)
  float max;          // largest accepted value
  bool min_exclusive;
};

namespace config_field_detail {
inline ConfigField make(const char* table, const char* key, const char* unit, float min, float max, bool exclusive) {
  ConfigField f;
  f.table = table;
  f.key = key;
  f.unit = unit;
  f.min = min;
  f.max = max;
  f.min_exclusive = exclusive;
  return f;
}
const float kLarge = 1.0e30f;
inline ConfigField positive(const char* t, const char* k, const char* u) { return make(t, k, u, 0.0f, kLarge, true); }
inline ConfigField non_negative(const char* t, const char* k, const char* u) { return make(t, k, u, 0.0f, kLarge, false); }
inline ConfigField range(const char* t, const char* k, const char* u, float lo, float hi) { return make(t, k, u, lo, hi, false); }
// The saturation table's keys: motor.saturation_flux_1 .. _12 name saturation_flux[0 .. 11] (the
// "_N" suffix is the 1-based index, which the C2000 header writer turns back into [N - 1]).
const char* const kSaturationFluxKeys[ctl::kMagnetisingCurvePoints] = {
    "saturation_flux_1", "saturation_flux_2", "saturation_flux_3",  "saturation_flux_4",
    "saturation_flux_5", "saturation_flux_6", "saturation_flux_7",  "saturation_flux_8",
    "saturation_flux_9", "saturation_flux_10", "saturation_flux_11", "saturation_flux_12"};
const char* const kSaturationCurrentKeys[ctl::kMagnetisingCurvePoints] = {
    "saturation_current_1", "saturation_current_2", "saturation_current_3",  "saturation_current_4",
    "saturation_current_5", "saturation_current_6", "saturation_current_7",  "saturation_current_8",
    "saturation_current_9", "saturation_current_10", "saturation_current_11", "saturation_current_12"};
}  // namespace config_field_detail

// v(field, value&) once per field, in this order; value is float, int16_t, uint16_t or bool.
template <class V>
inline void visit_config_fields(V& v, DriveConfig& c) {
  using config_field_detail::positive;
  using config_field_detail::non_negative;
  using config_field_detail::range;
  v(range("scenario", "mode", "", 0.0f, 3.0f), c.mode);  // ControlMode, by name in files

  MotorConfig& m = c.motor;
  v(positive("motor", "rs", "ohm"), m.rs);
  v(positive("motor", "rr", "ohm"), m.rr);
  v(positive("motor", "ls", "H"), m.ls);
  v(positive("motor", "lr", "H"), m.lr);
  v(positive("motor", "lm", "H"), m.lm);
  v(range("motor", "pole_pairs", "count", 1.0f, 32.0f), m.pole_pairs);
  v(positive("motor", "inertia", "kg m^2"), m.inertia);
  v(positive("motor", "rated_torque", "N m"), m.rated_torque);
  v(positive("motor", "rated_frequency", "Hz"), m.rated_frequency);
  v(positive("motor", "rated_voltage_ll_rms", "V"), m.rated_voltage_ll_rms);
  v(positive("motor", "rated_flux", "Wb"), m.rated_flux);
  v(positive("motor", "max_current", "A"), m.max_current);
  v(positive("motor", "max_speed", "rad/s mech"), m.max_speed);
  v(range("motor", "saturation_points", "count", 0.0f, static_cast<float>(ctl::kMagnetisingCurvePoints)), m.saturation_points);
  for (int16_t k = 0; k < ctl::kMagnetisingCurvePoints; ++k) {
    v(non_negative("motor", config_field_detail::kSaturationFluxKeys[k], "Wb"), m.saturation_flux[k]);
    v(non_negative("motor", config_field_detail::kSaturationCurrentKeys[k], "A"), m.saturation_current[k]);
  }

  BoardConfig& b = c.board;
  v(range("board", "pwm_frequency", "Hz", 1.0e3f, 50.0e3f), b.pwm_frequency);
  v(range("board", "pwm_period_counts", "count", 2.0f, 65535.0f), b.pwm_period_counts);
  v(range("board", "adc_bits", "count", 8.0f, 16.0f), b.adc_bits);
  v(positive("board", "current_full_scale", "A"), b.current_full_scale);
  v(positive("board", "vdc_full_scale", "V"), b.vdc_full_scale);
  v(positive("board", "vdc_nominal", "V"), b.vdc_nominal);
  v(non_negative("board", "dead_time", "s"), b.dead_time);
  v(non_negative("board", "device_drop", "V"), b.device_drop);
  v(range("board", "encoder_lines", "count", 16.0f, 16384.0f), b.encoder_lines);
  v(range("board", "calibration_samples", "count", 1.0f, 16384.0f), b.calibration_samples);
  v(non_negative("board", "timer_frequency", "Hz"), b.timer_frequency);

  ControlDesign& d = c.control;
  v(positive("control", "current_bandwidth", "rad/s"), d.current_bandwidth);
  v(positive("control", "speed_bandwidth", "rad/s"), d.speed_bandwidth);
  v(range("control", "speed_decimation", "count", 1.0f, 100.0f), d.speed_decimation);
  v(positive("control", "torque_limit", "N m"), d.torque_limit);
  v(non_negative("control", "max_accel", "rad/s^2 mech"), d.max_accel);
  v(range("control", "magnetise_time", "s", 1.0e-3f, 100.0f), d.magnetise_time);
  v(range("control", "voltage_margin", "", 0.5f, 1.0f), d.voltage_margin);
  v(positive("control", "deadtime_current_band", "A"), d.deadtime_current_band);
  v(range("control", "deadtime_compensation", "bool", 0.0f, 1.0f), d.deadtime_compensation);
  v(positive("control", "encoder_bandwidth", "rad/s"), d.encoder_bandwidth);
  v(non_negative("control", "fw_design_torque", "N m"), d.fw_design_torque);
  v(non_negative("control", "current_balance_time", "s"), d.current_balance_time);
  v(non_negative("control", "speed_bandwidth_low_speed", "rad/s"), d.speed_bandwidth_low_speed);
  v(non_negative("control", "low_speed_limit", "rad/s mech"), d.low_speed_limit);
  v(positive("control", "low_speed_blend", "rad/s mech"), d.low_speed_blend);
  v(range("control", "zero_frequency_margin", "", 0.0f, 0.9f), d.zero_frequency_margin);

  EstimatorDesign& e = c.estimator;
  v(range("estimator", "pole_factor", "", 1.0f, 3.0f), e.pole_factor);
  v(positive("estimator", "slip_margin", ""), e.slip_margin);
  v(non_negative("estimator", "speed_kp", "rad/s per A/Wb"), e.speed_kp);
  v(positive("estimator", "speed_ki", "rad/s^2 per A/Wb"), e.speed_ki);
  v(non_negative("estimator", "rs_kp", ""), e.rs_kp);
  v(non_negative("estimator", "rs_ki", "1/s"), e.rs_ki);
  v(range("estimator", "rs_min_rel", "", 0.05f, 1.0f), e.rs_min_rel);
  v(range("estimator", "rs_max_rel", "", 1.0f, 10.0f), e.rs_max_rel);
  v(non_negative("estimator", "rs_enable_torque_current", "A"), e.rs_enable_torque_current);
  v(non_negative("estimator", "rs_enable_stator_frequency", "rad/s"), e.rs_enable_stator_frequency);
  v(positive("estimator", "rs_max_stator_frequency", "rad/s"), e.rs_max_stator_frequency);
  v(range("estimator", "rs_initial_rel", "", 0.1f, 10.0f), e.rs_initial_rel);
  v(positive("estimator", "rs_max_accel", "rad/s^2 mech"), e.rs_max_accel);
  v(range("estimator", "min_flux_rel", "", 0.0f, 1.0f), e.min_flux_rel);
  v(range("estimator", "max_flux_rel", "", 1.0f, 10.0f), e.max_flux_rel);
  v(positive("estimator", "divergence_ratio", ""), e.divergence_ratio);
  v(positive("estimator", "divergence_time", "s"), e.divergence_time);

  ProtectionConfig& p = c.protection;
  v(positive("protection", "overcurrent", "A"), p.overcurrent);
  v(positive("protection", "vdc_max", "V"), p.vdc_max);
  v(non_negative("protection", "vdc_min", "V"), p.vdc_min);
  v(positive("protection", "overspeed", "rad/s mech"), p.overspeed);
  v(positive("protection", "stall_speed_error", "rad/s mech"), p.stall_speed_error);
  v(non_negative("protection", "stall_min_accel", "rad/s^2 mech"), p.stall_min_accel);
  v(positive("protection", "stall_time", "s"), p.stall_time);
  v(positive("protection", "open_phase_current", "A"), p.open_phase_current);
  v(non_negative("protection", "open_phase_time", "s"), p.open_phase_time);
  v(non_negative("protection", "current_sum_max", "A"), p.current_sum_max);
  v(non_negative("protection", "current_sum_time", "s"), p.current_sum_time);
  v(non_negative("protection", "isr_budget", "s"), p.isr_budget);
  v(non_negative("protection", "rs_clamp_time", "s"), p.rs_clamp_time);
}

}  // namespace fw
}  // namespace afo

#endif
