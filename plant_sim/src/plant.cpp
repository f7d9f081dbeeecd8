// The simulated power stage, period by period: the inverter's switch pattern for the period,
// integration segments split at the input breakpoints, the period averages of voltage and
// current, the truth for traces and the ADC sample at the carrier peak. The parts: machine.h,
// mechanics.h, inverter.h, dc_link.h, sine_supply.h, sensors.h; their equations assembled in
// plant_system.h; the integrators in exact_integrator.h, cvode_integrator.h and rk4_integrator.h.
#include "plant_sim/plant.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include "cvode_integrator.h"
#include "exact_integrator.h"
#include "phases.h"
#include "plant_system.h"
#include "rk4_integrator.h"
#include "sensors.h"
#include "state.h"
#include "winding_temperature.h"

namespace afo::plant {

struct Plant::Impl {
  PlantConfig cfg;
  double T;
  PlantSystem sys;
  Sensors sensors;
  PlantStats stats;
  std::vector<double> breakpoints;  // input discontinuities (load steps and ramps, Rs drift)
  // Averaged inverter on a stiff link: the period-average voltage is known exactly (duties x
  // V_dc), so CVODE carries only the core states; the averages are added in advance().
  bool averages_outside = false;
  bool need_resolve = true;        // the switch states changed: resolve the conduction pattern
  bool reuse_first_step = false;   // only for the inverter's period-by-period restarts
  double i_start[2] = {0.0, 0.0}, v_start[2] = {0.0, 0.0};
  std::unique_ptr<CvodeIntegrator> cvode;  // also the exact method's integrator of non-linear intervals
  std::unique_ptr<ExactIntegrator> exact;
  std::unique_ptr<Rk4Integrator> rk4;
  WindingTemperature temperature;
  PlantTruth truth;

  static const PlantConfig& checked(const PlantConfig& c) {
    const auto& m = c.motor;
    if (m.ls <= 0 || m.lr <= 0 || m.lm <= 0 || m.rr <= 0 || m.inertia <= 0)
      throw std::invalid_argument("plant: motor parameters incomplete");
    return c;
  }

  explicit Impl(const PlantConfig& c)
      : cfg(checked(c)), T(1.0 / c.inverter.pwm_frequency), sys(c), sensors(c.sensors), temperature(c.motor, c.temperature) {
    breakpoints = sys.mechanics.breakpoints();
    if (cfg.sine_supply.start > 0.0) breakpoints.push_back(cfg.sine_supply.start);
    if (sys.machine.rs_drifts()) {
      breakpoints.push_back(cfg.rs_drift_t0);
      breakpoints.push_back(cfg.rs_drift_t1);
    }
    std::sort(breakpoints.begin(), breakpoints.end());
    // The energy ledger is integrated by CVODE (or RK4): with it, the exact method is CVODE.
    const Integrator method = cfg.integrator.method == Integrator::exact && cfg.integrator.energy_ledger
                                  ? Integrator::cvode
                                  : cfg.integrator.method;
    // The machine with iron loss has psi_m after the quadratures (state.h): CVODE integrates all.
    const bool magnetising_states = sys.machine.form() == Machine::Form::iron_loss;
    averages_outside = method == Integrator::cvode && cfg.inverter.model == InverterModel::averaged &&
                       cfg.inverter.dc.stiff && !cfg.integrator.energy_ledger && !magnetising_states;
    // CVODE integrates the first n states: the core and the period averages, plus the energy
    // ledger only when it is asked for. Every vector operation of the solver is a loop over them,
    // and the WRMS norm was the largest single cost of a period.
    const int n = cfg.integrator.energy_ledger || magnetising_states
                      ? kStateSize
                      : (averages_outside ? kCoreStates : kStatesWithoutLedger);
    sys.y[kOmegaM] = cfg.mechanics.initial_speed;
    sys.y[kVdc] = cfg.inverter.dc.vdc_nominal;
    if (method == Integrator::rk4) {
      rk4 = std::make_unique<Rk4Integrator>(sys, cfg.integrator.rk4_step, stats);
    } else {
      cvode = std::make_unique<CvodeIntegrator>(
          sys, method == Integrator::exact ? exact_fallback_settings(cfg.integrator, sys.machine) : cfg.integrator, n, stats);
      if (method == Integrator::exact) exact = std::make_unique<ExactIntegrator>(sys, *cvode, stats);
    }
    begin_period();
    update_truth(0.0, 0.0, 0.0, 0.0, 1.0);
  }

  // The winding temperature of the period (held over it) sets Rs and Rr; the mechanics' holding
  // brake and imposed speed are decided per period too.
  void begin_period() {
    if (!temperature.active()) return;
    temperature.at(sys.t);
    sys.machine.set_winding_temperature(temperature.stator(), temperature.rotor());
  }
  // The thermal model over the period just integrated, driven by its copper loss.
  void end_period(double dt) {
    if (!temperature.active()) return;
    temperature.advance(dt, sys.machine.copper_loss(sys.y, sys.machine.rs_at(sys.t, sys.segment_mid)));
  }

  bool breakpoint_inside(double tb) const {
    for (double b : breakpoints)
      if (b > sys.t + 1e-13 && b < tb - 1e-13) return true;
    return false;
  }

  // Integrate to tb with the present inputs, splitting at input breakpoints (load, Rs drift).
  void integrate_to(double tb) {
    double& t = sys.t;
    while (tb - t > 1e-13) {
      double te = tb;
      for (double b : breakpoints)
        if (b > t + 1e-13 && b < te - 1e-13) { te = b; break; }
      sys.segment_mid = 0.5 * (t + te);
      if (need_resolve) { sys.resolve_conduction(t); need_resolve = false; }
      if (exact) exact->integrate_segment(te, reuse_first_step);
      else if (cvode) cvode->integrate_segment(te, reuse_first_step);
      else rk4->integrate_segment(te);
    }
    t = tb;
  }

  // The switching inverter's period: its intervals in turn; the exact method takes a run of
  // intervals with one equivalent circuit (a dead band and its neighbour) in one piece.
  void advance_switching(const double d[3], double t0, double t_end) {
    const PeriodPlan plan = sys.inverter.plan_period(d);
    auto end_of = [&](int s) { return plan.end[s] >= T ? t_end : t0 + plan.end[s]; };
    for (int s = 0; s < plan.count;) {
      EquivalentRun run;
      if (exact && sys.inverter.equivalent_run(plan, s, sys.y, run) && run.last > s &&
          !breakpoint_inside(end_of(run.last))) {
        sys.inverter.set_equivalent_switches(run);
        sys.segment_mid = 0.5 * (sys.t + end_of(run.last));
        sys.resolve_conduction(sys.t);
        need_resolve = true;  // whatever happens, the next interval's switches are set anew
        if (exact->try_segment(end_of(run.last))) {
          s = run.last + 1;
          continue;
        }
      }
      if (sys.inverter.set_switches(plan.sw[s])) need_resolve = true;
      integrate_to(end_of(s));
      ++s;
    }
    sys.inverter.finish_period(d);
  }

  void advance(const std::array<double, 3>& duty_in, bool gates) {
    reuse_first_step = true;
    double& t = sys.t;
    double* y = sys.y;
    sys.mechanics.begin_period(t);
    begin_period();
    const double t0 = t, t_end = t0 + T;
    const double q_va0 = y[kQVAlpha], q_vb0 = y[kQVBeta], q_ia0 = y[kQIAlpha], q_ib0 = y[kQIBeta];
    sys.sine = false;
    double d[3];
    for (int k = 0; k < 3; ++k) d[k] = std::clamp(duty_in[k], 0.0, 1.0);
    if (!gates) {
      sys.inverter.set_gates_off();
      need_resolve = true;
      integrate_to(t_end);
    } else if (cfg.inverter.model == InverterModel::averaged) {
      sys.inverter.set_averaged(d);
      need_resolve = true;
      integrate_to(t_end);
    } else {
      advance_switching(d, t0, t_end);
    }
    sys.inverter.set_gates_state(gates);
    t = t_end;
    ++stats.periods;
    if (averages_outside) {
      // Exact for the averaged legs (gates on); with the gates off, the diode voltage is taken as
      // the mean of its values at the period's ends. The current average is the trapezoid rule.
      StatorCircuit o1;
      sys.electrical(t, y, sys.inverter.cond(), o1);
      double va = o1.v[0], vb = o1.v[1];
      if (!gates) {
        va = 0.5 * (va + v_start[0]);
        vb = 0.5 * (vb + v_start[1]);
      }
      y[kQVAlpha] = q_va0 + va * T;
      y[kQVBeta] = q_vb0 + vb * T;
      y[kQIAlpha] = q_ia0 + 0.5 * (i_start[0] + y[kIAlpha]) * T;
      y[kQIBeta] = q_ib0 + 0.5 * (i_start[1] + y[kIBeta]) * T;
      v_start[0] = o1.v[0];
      v_start[1] = o1.v[1];
    }
    i_start[0] = y[kIAlpha];
    i_start[1] = y[kIBeta];
    end_period(T);
    update_truth(y[kQVAlpha] - q_va0, y[kQVBeta] - q_vb0, y[kQIAlpha] - q_ia0, y[kQIBeta] - q_ib0, T);
  }

  void advance_sine(double dt) {
    reuse_first_step = false;
    double* y = sys.y;
    const double t0 = sys.t;
    const double q_va0 = y[kQVAlpha], q_vb0 = y[kQVBeta], q_ia0 = y[kQIAlpha], q_ib0 = y[kQIBeta];
    const double i0[2] = {y[kIAlpha], y[kIBeta]};
    sys.sine = true;
    sys.mechanics.begin_period(t0);
    begin_period();
    integrate_to(t0 + dt);
    if (averages_outside) {  // not integrated by CVODE: the supply's exact mean, the current's trapezoid
      const std::complex<double> v_int = sys.sine_supply.voltage_integral_between(t0, t0 + dt);
      y[kQVAlpha] = q_va0 + v_int.real();
      y[kQVBeta] = q_vb0 + v_int.imag();
      y[kQIAlpha] = q_ia0 + 0.5 * (i0[0] + y[kIAlpha]) * dt;
      y[kQIBeta] = q_ib0 + 0.5 * (i0[1] + y[kIBeta]) * dt;
    }
    i_start[0] = y[kIAlpha];
    i_start[1] = y[kIBeta];
    end_period(dt);
    update_truth(y[kQVAlpha] - q_va0, y[kQVBeta] - q_vb0, y[kQIAlpha] - q_ia0, y[kQIBeta] - q_ib0, dt);
  }

  // Truth at the present time; iva..iib are the integrals of v and i over the last dt.
  void update_truth(double iva, double ivb, double iia, double iib, double dt) {
    const double* y = sys.y;
    PlantTruth& o = truth;
    o.t = sys.t;
    o.i_alpha = y[kIAlpha];
    o.i_beta = y[kIBeta];
    o.lam_alpha = y[kLamAlpha];
    o.lam_beta = y[kLamBeta];
    o.omega_m = y[kOmegaM];
    o.theta_m = y[kThetaM];
    o.torque_e = sys.machine.torque(y);
    o.torque_load = sys.mechanics.load_torque(sys.t, y[kOmegaM], sys.segment_mid);
    o.vdc = y[kVdc];
    if (dt > 0.0) {
      o.v_alpha = iva / dt;
      o.v_beta = ivb / dt;
      o.i_alpha_avg = iia / dt;
      o.i_beta_avg = iib / dt;
    }
    o.rs = sys.machine.rs_at(sys.t, sys.segment_mid);
    o.rr = sys.machine.rr();
    o.temperature_stator = temperature.stator();
    o.temperature_rotor = temperature.rotor();
    o.iron_loss = sys.machine.iron_loss(y);
    o.friction_torque = sys.mechanics.friction_torque(y[kOmegaM]);
    for (int k = 0; k < 3; ++k) o.i_phase[k] = phase_component(k, y[kIAlpha], y[kIBeta]);
    o.i_phase[2] = -o.i_phase[0] - o.i_phase[1];
  }

  EnergyLedger energy() const {
    const double* y = sys.y;
    EnergyLedger e;
    e.electrical_in = y[kQIn];
    e.copper_loss = y[kQCopper];
    e.mechanical_out = y[kQMech];
    e.magnetic_stored = sys.machine.magnetic_energy(y);
    e.kinetic_stored = sys.mechanics.kinetic_energy(y[kOmegaM]);
    e.friction_loss = y[kQFriction];
    e.load_work = y[kQLoad];
    e.dc_link_out = y[kQDcLink];
    e.device_loss = y[kQDevice];
    e.source_in = y[kQSource];
    e.brake_loss = y[kQBrake];
    e.iron_loss = y[kQIron];
    e.capacitor_stored = sys.dc_link.capacitor_energy(y[kVdc]);
    return e;
  }
};

namespace {
void check_phase(int phase) {
  if (phase < 0 || phase > 2) throw std::invalid_argument("plant: phase must be 0, 1 or 2");
}
}  // namespace

Plant::Plant(const PlantConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Plant::~Plant() = default;

void Plant::advance(const std::array<double, 3>& duty, bool gates_enabled) { impl_->advance(duty, gates_enabled); }
void Plant::advance_sine(double dt) { impl_->advance_sine(dt); }
AdcSample Plant::sample_adc() { return impl_->sensors.sample(impl_->truth.i_phase, impl_->truth.vdc); }
uint32_t Plant::encoder_count() const { return impl_->sensors.encoder_count(impl_->sys.y[kThetaM]); }
const PlantTruth& Plant::truth() const { return impl_->truth; }
EnergyLedger Plant::energy() const { return impl_->energy(); }
const PlantStats& Plant::stats() const { return impl_->stats; }
double Plant::period() const { return impl_->T; }
double Plant::time() const { return impl_->sys.t; }

void Plant::set_state(double i_alpha, double i_beta, double lam_alpha, double lam_beta, double omega_m) {
  Impl& s = *impl_;
  s.sys.y[kIAlpha] = i_alpha;
  s.sys.y[kIBeta] = i_beta;
  s.sys.y[kLamAlpha] = lam_alpha;
  s.sys.y[kLamBeta] = lam_beta;
  s.sys.y[kOmegaM] = omega_m;
  s.sys.machine.set_consistent_magnetising_flux(s.sys.y);
  s.sys.inverter.reset_conduction();
  s.need_resolve = true;
  s.update_truth(0.0, 0.0, 0.0, 0.0, 0.0);
}

void Plant::set_magnetising_flux(double psi_alpha, double psi_beta) {
  if (impl_->sys.machine.form() != Machine::Form::iron_loss)
    throw std::invalid_argument("plant: psi_m is a state only of a machine with iron loss");
  impl_->sys.y[kPsiMAlpha] = psi_alpha;
  impl_->sys.y[kPsiMBeta] = psi_beta;
  impl_->update_truth(0.0, 0.0, 0.0, 0.0, 0.0);
}

void Plant::set_phase_open(int phase, bool open) {
  check_phase(phase);
  Impl& s = *impl_;
  s.sys.inverter.set_open(phase, open);
  s.need_resolve = true;
  s.sys.inverter.project_open_phases(s.sys.y);
  s.i_start[0] = s.sys.y[kIAlpha];
  s.i_start[1] = s.sys.y[kIBeta];
  s.update_truth(0.0, 0.0, 0.0, 0.0, 0.0);
}

void Plant::set_current_fault_offset(int phase, double counts) {
  check_phase(phase);
  impl_->sensors.set_fault_offset(phase, counts);
}

void Plant::set_current_fault_gain(int phase, double gain_error) {
  check_phase(phase);
  impl_->sensors.set_fault_gain(phase, gain_error);
}

void Plant::set_adc_stuck(int phase, int code) {
  check_phase(phase);
  impl_->sensors.set_stuck(phase, code);
}

void Plant::set_dc_source_voltage(double volts) { impl_->sys.dc_link.set_source_voltage(volts); }

void Plant::set_imposed_speed(double omega_m) {
  impl_->sys.mechanics.impose_speed();
  impl_->sys.y[kOmegaM] = omega_m;
  impl_->update_truth(0.0, 0.0, 0.0, 0.0, 0.0);
}

}  // namespace afo::plant
