#include "fingerprint.h"

#include <iomanip>
#include <sstream>

#include "hal_host/drive_config_io.h"

namespace afo::docs_test {

namespace {

struct Out {
  std::ostringstream s;
  Out() { s << std::setprecision(17); }
  template <typename T>
  Out& f(const char* name, const T& v) {
    s << name << "=" << v << "\n";
    return *this;
  }
  template <typename T>
  Out& opt(const char* name, const std::optional<T>& v) {
    if (v) s << name << "=" << *v << "\n";
    else s << name << "=none\n";
    return *this;
  }
};

void motor(Out& o, const afo::cfg::MotorParams& m) {
  o.f("name", m.name).f("pole_pairs", m.pole_pairs).f("rated_power", m.rated_power);
  o.f("rated_voltage_ll_rms", m.rated_voltage_ll_rms).f("rated_frequency", m.rated_frequency);
  o.f("rated_torque", m.rated_torque).f("rated_current_rms", m.rated_current_rms);
  o.opt("rated_speed", m.rated_speed).opt("rated_power_factor", m.rated_power_factor);
  o.opt("rated_efficiency", m.rated_efficiency).f("connection", static_cast<int>(m.connection));
  o.f("rs", m.rs).f("rr", m.rr).f("ls", m.ls).f("lr", m.lr).f("lm", m.lm);
  o.f("inertia", m.inertia).f("viscous_friction", m.viscous_friction);
  o.f("rated_flux", m.rated_flux).f("max_current", m.max_current).f("max_speed", m.max_speed);
  if (m.saturation) {
    // The curve at a spread of magnetising currents around the rated one.
    const double i0 = m.rated_flux / m.lm;
    for (double x : {0.05, 0.3, 0.7, 1.0, 1.3, 2.0, 4.0}) o.s << "psi_m(" << x << ")=" << m.saturation->psi_m(x * i0) << "\n";
  } else {
    o.s << "saturation=none\n";
  }
  if (m.iron_loss) o.f("r_fe", m.iron_loss->r_fe);
  else o.s << "iron_loss=none\n";
  if (m.friction) o.f("coulomb", m.friction->coulomb).f("windage", m.friction->windage).f("windage_speed", m.friction->windage_speed);
  else o.s << "friction=none\n";
  if (m.thermal) {
    const auto& t = *m.thermal;
    o.f("stator_reference_temperature", t.stator_reference_temperature);
    o.f("rotor_reference_temperature", t.rotor_reference_temperature);
    o.f("stator_temperature_coefficient", t.stator_temperature_coefficient);
    o.f("rotor_temperature_coefficient", t.rotor_temperature_coefficient);
    o.f("ambient_temperature", t.ambient_temperature);
    o.opt("thermal_resistance", t.thermal_resistance).opt("thermal_capacitance", t.thermal_capacitance);
  } else {
    o.s << "thermal=none\n";
  }
}

void profile(Out& o, const char* name, const afo::host::Profile& p) {
  o.s << name << ": interpolation=" << static_cast<int>(p.interpolation);
  for (const auto& [t, v] : p.points) o.s << " (" << t << "," << v << ")";
  o.s << "\n";
}

}  // namespace

std::string fingerprint(const afo::cfg::MotorParams& m) {
  Out o;
  motor(o, m);
  return o.s.str();
}

std::string fingerprint(const afo::host::Scenario& s) {
  Out o;
  o.f("name", s.name).f("description", s.description).f("duration", s.duration);
  const auto& p = s.plant;
  motor(o, p.motor);
  const auto& inv = p.inverter;
  o.f("inverter.model", static_cast<int>(inv.model)).f("pwm_frequency", inv.pwm_frequency);
  o.f("dead_time", inv.dead_time).f("device_drop", inv.device_drop).f("device_resistance", inv.device_resistance);
  const auto& dc = inv.dc;
  o.f("stiff", dc.stiff).f("vdc_nominal", dc.vdc_nominal).f("capacitance", dc.capacitance);
  o.f("source_resistance", dc.source_resistance).f("rectifier", dc.rectifier);
  o.f("brake_resistance", dc.brake_resistance).f("brake_on_voltage", dc.brake_on_voltage);
  o.f("brake_hysteresis", dc.brake_hysteresis);
  const auto& sen = p.sensors;
  o.f("adc_bits", sen.adc_bits).f("current_full_scale", sen.current_full_scale).f("vdc_full_scale", sen.vdc_full_scale);
  for (const auto& c : sen.current) o.f("offset_counts", c.offset_counts).f("gain_error", c.gain_error);
  o.f("vdc.offset_counts", sen.vdc.offset_counts).f("vdc.gain_error", sen.vdc.gain_error);
  o.f("current_noise_counts", sen.current_noise_counts).f("vdc_noise_counts", sen.vdc_noise_counts);
  o.f("noise_seed", sen.noise_seed).f("encoder_lines", sen.encoder_lines).f("ideal", sen.ideal);
  const auto& mech = p.mechanics;
  o.f("imposed_speed", mech.imposed_speed).f("initial_speed", mech.initial_speed).f("brake_release", mech.brake_release);
  for (const auto& l : mech.load)
    o.s << "load kind=" << static_cast<int>(l.kind) << " torque=" << l.torque << " t_start=" << l.t_start
        << " t_end=" << l.t_end << " coefficient=" << l.coefficient << " speed_band=" << l.speed_band << "\n";
  o.f("friction_speed_band", mech.friction_speed_band);
  o.f("sine.voltage_ll_rms", p.sine_supply.voltage_ll_rms).f("sine.frequency", p.sine_supply.frequency);
  o.f("sine.direct_on_line", p.sine_supply.direct_on_line).f("sine.start", p.sine_supply.start);
  const auto& wt = p.temperature;
  o.f("temperature.initial_given", wt.initial_given).f("temperature.initial", wt.initial_temperature);
  for (double v : wt.profile_time) o.f("temperature.time", v);
  for (double v : wt.profile_stator) o.f("temperature.stator", v);
  for (double v : wt.profile_rotor) o.f("temperature.rotor", v);
  const auto& in = p.integrator;
  o.f("energy_ledger", in.energy_ledger).f("method", static_cast<int>(in.method)).f("rtol", in.rtol);
  o.f("atol_current", in.atol_current).f("atol_flux", in.atol_flux).f("atol_speed", in.atol_speed);
  o.f("rk4_step", in.rk4_step);
  o.f("rs_drift_rel", p.rs_drift_rel).f("rs_drift_t0", p.rs_drift_t0).f("rs_drift_t1", p.rs_drift_t1);
  std::ostringstream drive;
  afo::host::write_drive_config(drive, s.drive);
  o.s << drive.str();
  const auto& r = s.research;
  o.f("gain_design", r.gain_design).f("rs_law", r.rs_law).f("series_order", r.series_order);
  o.f("popov_kp", r.popov_kp).f("popov_ki", r.popov_ki);
  profile(o, "speed_reference", s.speed_reference);
  profile(o, "id_reference", s.id_reference);
  profile(o, "iq_reference", s.iq_reference);
  o.f("rs_adaptation_start", s.rs_adaptation_start).f("run_start", s.run_start);
  o.f("log_decimation", s.log_decimation).f("dlog_prescaler", s.dlog_prescaler);
  o.f("isr_time", s.isr_time).f("wall_clock", s.wall_clock);
  for (const auto& e : s.faults)
    o.s << "fault " << afo::host::fault_kind_name(e.kind) << " time=" << e.time << " channel=" << e.channel
        << " value=" << e.value << " code=" << e.code << "\n";
  return o.s.str();
}

std::string fingerprint(const afo::design::DesignSpec& d) {
  Out o;
  motor(o, d.motor);
  o.f("flux", d.flux).f("gain", to_string(d.gain)).f("k", d.k).f("bandwidth", d.bandwidth);
  o.f("ki_over_kp", d.ki_over_kp).f("given_kp", d.given_kp).f("given_ki", d.given_ki);
  o.f("reference_speed", d.reference_speed).f("reference_load", d.reference_load);
  for (double x : d.speeds) o.f("speed", x);
  for (double x : d.loads) o.f("load", x);
  o.f("gain_table_max_speed", d.gain_table_max_speed).f("gain_table_points", d.gain_table_points);
  o.f("region_points", d.region_points).f("region_scale", d.region_scale);
  o.f("map_speed_max", d.map_speed_max).f("map_speed_points", d.map_speed_points);
  o.f("map_load_max", d.map_load_max).f("map_load_points", d.map_load_points);
  for (auto g : d.compare) o.f("compare", to_string(g));
  for (double x : d.sens_speeds) o.f("sens_speed", x);
  for (double x : d.sens_loads_fraction) o.f("sens_load_fraction", x);
  o.f("rs_ratio_min", d.rs_ratio_min).f("rs_ratio_max", d.rs_ratio_max).f("rs_points", d.rs_points);
  return o.s.str();
}

}  // namespace afo::docs_test
