#include "hal_host/hil_simulation.h"

#include <type_traits>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace afo::host {

using afo::fw::DlogChannel;

template <typename T>
BasicHilSimulation<T>::BasicHilSimulation(const Scenario& scenario) : scenario_(scenario) {
  // The fixed-point firmware cannot hold this configuration (load_scenario found why).
  if (!std::is_same<T, float>::value && scenario_.fixed_point_error) throw *scenario_.fixed_point_error;
  plant_ = std::make_unique<afo::plant::Plant>(scenario_.plant);
  hal_ = std::make_unique<HostHal>(*plant_, scenario_.drive.board.pwm_period_counts,
                                   1.1 * scenario_.drive.protection.overcurrent);
  hal_->set_clock(scenario_.drive.board.timer_frequency, plant_->period(), scenario_.isr_time, scenario_.wall_clock);
  drive_ = make_host_drive<T>(afo::fw::make_drive_params<T>(scenario_.drive),
                              static_cast<int16_t>(scenario_.dlog_prescaler), scenario_.research, scenario_.drive);
}

template <typename T>
BasicHilSimulation<T>::~BasicHilSimulation() = default;

template <typename T>
afo::fw::DriveCommand BasicHilSimulation<T>::command_at(double t) const {
  afo::fw::DriveCommand c;
  c.run = t >= scenario_.run_start;
  c.speed_ref = static_cast<float>(scenario_.speed_reference.at(t));
  c.id_ref = static_cast<float>(scenario_.id_reference.at(t));
  c.iq_ref = static_cast<float>(scenario_.iq_reference.at(t));
  c.rs_adaptation = scenario_.rs_adaptation_start >= 0.0 && t >= scenario_.rs_adaptation_start;
  return c;
}

template <typename T>
void BasicHilSimulation<T>::step() {
  // Faults due by now act on this ISR's ADC sample and on the coming period.
  const double now = plant_->time();
  // A [supply] scenario: the sine source drives the machine, the firmware is not in the loop (its
  // trace columns stay 0) and no fault logic runs (the reader rejects [[fault]] tables).
  if (scenario_.plant.sine_supply.direct_on_line) {
    last_command_ = command_at(now);
    return;
  }
  while (next_fault_ < scenario_.faults.size() && scenario_.faults[next_fault_].time <= now + 0.5 * plant_->period()) {
    const FaultEvent& f = scenario_.faults[next_fault_++];
    using K = FaultEvent::Kind;
    switch (f.kind) {
      case K::open_phase: plant_->set_phase_open(f.channel, true); break;
      case K::current_offset_step: plant_->set_current_fault_offset(f.channel, f.value); break;
      case K::current_gain_step: plant_->set_current_fault_gain(f.channel, f.value); break;
      case K::adc_stuck: plant_->set_adc_stuck(f.channel, f.code); break;
      case K::dc_sag:
      case K::dc_surge: plant_->set_dc_source_voltage(f.value); break;
      case K::isr_overrun: hal_->overrun_next_isr(f.value); break;
      case K::dc_loss: plant_->set_dc_source_voltage(0.0); break;
      case K::current_saturation: {
        // The codes of +-limit around the converter's zero code (2^(bits-1), bipolar).
        const auto& sensors = scenario_.plant.sensors;
        const double half = std::ldexp(1.0, sensors.adc_bits - 1);
        const double counts = f.value / sensors.current_full_scale * half;
        hal_->saturate_current_channel(f.channel, static_cast<uint16_t>(std::ceil(half - counts)),
                                       static_cast<uint16_t>(std::floor(half + counts)));
        break;
      }
      case K::load_step:
      case K::rs_drift: break;  // in the plant configuration
    }
    if (first_injection_ < 0.0) first_injection_ = now;
  }
  const afo::hal::DlogRecord before = hal_->last_record();
  prev_v_alpha_ = before.channel[afo::fw::kDlogValpha];
  prev_v_beta_ = before.channel[afo::fw::kDlogVbeta];
  last_command_ = command_at(plant_->time());
  drive_->on_pwm_interrupt(*hal_, last_command_);
  logged_duty_ = hal_->active_duty();
}

template <typename T>
std::vector<double> BasicHilSimulation<T>::trace_row() const {
  const afo::plant::PlantTruth& x = plant_->truth();
  const afo::hal::DlogRecord& r = hal_->last_record();
  const auto ch = [&](DlogChannel c) { return static_cast<double>(r.channel[c]); };
  return {x.t,
          static_cast<double>(last_command_.speed_ref),
          x.omega_m,
          ch(afo::fw::kDlogSpeed),
          ch(afo::fw::kDlogThetaE),
          x.torque_e,
          x.torque_load,
          x.i_phase[0],
          x.i_phase[1],
          x.i_phase[2],
          ch(afo::fw::kDlogIsd),
          ch(afo::fw::kDlogIsq),
          ch(afo::fw::kDlogVsd),
          ch(afo::fw::kDlogVsq),
          ch(afo::fw::kDlogPsiHat),
          x.rs,
          ch(afo::fw::kDlogRsHat),
          x.vdc,
          ch(afo::fw::kDlogFault),
          ch(afo::fw::kDlogState),
          ch(afo::fw::kDlogSpeedObserver),
          ch(afo::fw::kDlogTorqueRef),
          static_cast<double>(prev_v_alpha_),
          static_cast<double>(prev_v_beta_),
          x.i_alpha,
          x.i_beta,
          std::hypot(x.lam_alpha, x.lam_beta),
          ch(afo::fw::kDlogFluxModel),
          ch(afo::fw::kDlogFluxRef),
          ch(afo::fw::kDlogRsActive),
          logged_duty_[0],
          logged_duty_[1],
          logged_duty_[2],
          ch(afo::fw::kDlogEpsN),
          ch(afo::fw::kDlogInnovation)};
}

template <typename T>
RunSummary BasicHilSimulation<T>::run(TraceWriter* trace, const std::function<void(const std::vector<double>&)>& on_row) {
  RunSummary s;
  const double period = plant_->period();
  const uint64_t n = static_cast<uint64_t>(std::llround(scenario_.duration / period));
  const double final_window = std::min(0.5, 0.5 * scenario_.duration);
  double sq_track = 0.0, sq_current = 0.0;
  uint64_t n_final = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (uint64_t k = 0; k < n; ++k) {
    step();
    const double t = plant_->time();
    const afo::plant::PlantTruth& x = plant_->truth();
    const auto& st = drive_->state();
    if (st.fault != afo::fw::kFaultNone && s.fault == 0) {
      s.fault = st.fault;
      s.fault_time = t;
    }
    const double ipk = std::max({std::fabs(x.i_phase[0]), std::fabs(x.i_phase[1]), std::fabs(x.i_phase[2])});
    s.peak_phase_current = std::max(s.peak_phase_current, ipk);
    if (s.fault != 0 && t > s.fault_time + 0.5 * period) {
      s.peak_current_after_trip = std::max(s.peak_current_after_trip, ipk);
      s.pwm_on_after_trip = s.pwm_on_after_trip || hal_->active_command().enable;
    }
    if (!std::isfinite(ipk) || !std::isfinite(x.omega_m) || !std::isfinite(x.lam_alpha) || !std::isfinite(x.lam_beta) ||
        !std::isfinite(x.vdc))
      s.non_finite = true;
    for (float c : hal_->last_record().channel) s.non_finite = s.non_finite || !std::isfinite(c);
    if (st.id == afo::fw::kStateRunning) {
      const double est = static_cast<double>(afo::num::to_float(st.observer.speed.estimate)) *
                         drive_->params().base.mech_speed;
      s.max_estimate_error = std::max(s.max_estimate_error, std::fabs(est - x.omega_m));
    }
    if (t >= scenario_.duration - final_window) {
      const double e = x.omega_m - last_command_.speed_ref;
      sq_track += e * e;
      s.final_tracking_max = std::max(s.final_tracking_max, std::fabs(e));
      sq_current += (x.i_phase[0] * x.i_phase[0] + x.i_phase[1] * x.i_phase[1] + x.i_phase[2] * x.i_phase[2]) / 3.0;
      ++n_final;
    }
    if (k % static_cast<uint64_t>(scenario_.log_decimation) == 0 && (trace || on_row)) {
      const std::vector<double> row = trace_row();
      if (trace) trace->row(row);
      if (on_row) on_row(row);
    }
    if (scenario_.plant.sine_supply.direct_on_line) plant_->advance_sine(period);
    else hal_->advance_plant();
  }
  s.injection_time = first_injection_;
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.simulated = plant_->time();
  s.periods = n;
  s.solver_steps = plant_->stats().solver_steps;
  if (scenario_.drive.board.timer_frequency > 0.0f)
    s.max_isr_time = static_cast<double>(drive_->state().isr_ticks_max) / scenario_.drive.board.timer_frequency;
  if (n_final) {
    s.final_tracking_rms = std::sqrt(sq_track / static_cast<double>(n_final));
    s.rms_phase_current = std::sqrt(sq_current / static_cast<double>(n_final));
  }
  return s;
}

template class BasicHilSimulation<float>;
template class BasicHilSimulation<FixedScalar>;

Trace run_scenario_trace(const Scenario& scenario, RunSummary* summary, bool fixed_point) {
  Trace t;
  t.names = trace_columns();
  std::vector<std::vector<double>*> cols;
  for (const auto& n : t.names) cols.push_back(&t.cols[n]);
  const auto on_row = [&](const std::vector<double>& row) {
    for (size_t k = 0; k < cols.size(); ++k) cols[k]->push_back(row[k]);
  };
  RunSummary s;
  if (fixed_point) {
    FixedHilSimulation sim(scenario);
    s = sim.run(nullptr, on_row);
  } else {
    HilSimulation sim(scenario);
    s = sim.run(nullptr, on_row);
  }
  if (summary) *summary = s;
  return t;
}

}  // namespace afo::host
