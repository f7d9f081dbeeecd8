#include "sensors.h"

#include <algorithm>
#include <cmath>

#include "phases.h"

namespace afo::plant {

uint16_t Sensors::quantise(double code) const {
  const double maxc = std::ldexp(1.0, config_.adc_bits) - 1.0;
  return static_cast<uint16_t>(std::clamp(std::round(code), 0.0, maxc));
}

AdcSample Sensors::sample(const std::array<double, 3>& i_phase, double vdc) {
  const SensorConfig& s = config_;
  AdcSample a{};
  const double half = std::ldexp(1.0, s.adc_bits - 1);
  for (int k = 0; k < 3; ++k) {
    const double x = i_phase[k];
    double code;
    if (s.ideal) {
      code = half + x / s.current_full_scale * half;
    } else {
      code = half + x / s.current_full_scale * half * (1.0 + s.current[k].gain_error) + s.current[k].offset_counts;
      if (s.current_noise_counts > 0.0) code += s.current_noise_counts * gauss_(rng_);
    }
    if (fault_gain_[k] != 0.0 || fault_offset_[k] != 0.0)
      code += x / s.current_full_scale * half * fault_gain_[k] + fault_offset_[k];
    a.current[k] = quantise(code);
    if (stuck_[k]) {
      if (stuck_code_[k] < 0) stuck_code_[k] = a.current[k];
      a.current[k] = static_cast<uint16_t>(stuck_code_[k]);
    }
  }
  const double full = std::ldexp(1.0, s.adc_bits) - 1.0;
  double code;
  if (s.ideal) {
    code = vdc / s.vdc_full_scale * full;
  } else {
    code = vdc / s.vdc_full_scale * full * (1.0 + s.vdc.gain_error) + s.vdc.offset_counts;
    if (s.vdc_noise_counts > 0.0) code += s.vdc_noise_counts * gauss_(rng_);
  }
  a.vdc = quantise(code);
  return a;
}

uint32_t Sensors::encoder_count(double theta_m) const {
  const double c = std::floor(theta_m / (2.0 * kPi) * 4.0 * config_.encoder_lines);
  return static_cast<uint32_t>(static_cast<uint64_t>(static_cast<int64_t>(c)));
}

void Sensors::set_stuck(int phase, int code) {
  stuck_[phase] = true;
  stuck_code_[phase] = code < 0 ? -1 : std::min(code, static_cast<int>(std::ldexp(1.0, config_.adc_bits)) - 1);
}

}  // namespace afo::plant
