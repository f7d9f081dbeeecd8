#pragma once
// The DC link: stiff (an ideal source at vdc_nominal) or a capacitor
// C dv/dt = i_source - i_inverter - i_brake, fed through the source resistance by a source that
// cannot absorb regenerated energy when it is a rectifier, with a brake chopper (hysteresis).
#include "plant_sim/plant_config.h"

namespace afo::plant {

struct DcLinkFlows {
  double i_source = 0.0;  // into the capacitor node from the source [A]
  double i_brake = 0.0;   // through the chopper resistor [A]
  double dvdc = 0.0;      // dv/dt [V/s]
};

class DcLink {
 public:
  explicit DcLink(const DcLinkConfig& config) : config_(config), source_voltage_(config.vdc_nominal) {}

  bool stiff() const { return config_.stiff; }
  // Currents and dv/dt of a finite link at voltage vdc with the inverter drawing i_inverter.
  DcLinkFlows flows(double vdc, double i_inverter) const;
  // The chopper switches at the zero of this root function (finite link with a brake resistor).
  bool has_brake() const { return !config_.stiff && config_.brake_resistance > 0.0; }
  double brake_root(double vdc) const {
    return vdc - (brake_on_ ? config_.brake_on_voltage - config_.brake_hysteresis : config_.brake_on_voltage);
  }
  void toggle_brake() { brake_on_ = !brake_on_; }
  double capacitor_energy(double vdc) const {
    return config_.stiff ? 0.0 : 0.5 * config_.capacitance * vdc * vdc;
  }
  void set_source_voltage(double volts) { source_voltage_ = volts; }

 private:
  DcLinkConfig config_;
  double source_voltage_;
  bool brake_on_ = false;
};

}  // namespace afo::plant
