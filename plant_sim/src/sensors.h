#pragma once
// Sensors sampled at the carrier peak: bipolar current ADC codes and the DC-link voltage code,
// with gain and offset errors, seeded Gaussian noise and quantisation; the injected sensor faults
// (offset and gain steps, a stuck channel); the quadrature encoder.
#include <array>
#include <cstdint>
#include <random>

#include "plant_sim/plant.h"
#include "plant_sim/plant_config.h"

namespace afo::plant {

class Sensors {
 public:
  explicit Sensors(const SensorConfig& config) : config_(config), rng_(config.noise_seed) {}

  AdcSample sample(const std::array<double, 3>& i_phase, double vdc);
  // floor(theta_m / (2 pi) 4 lines) mod 2^32
  uint32_t encoder_count(double theta_m) const;

  void set_fault_offset(int phase, double counts) { fault_offset_[phase] = counts; }
  void set_fault_gain(int phase, double gain_error) { fault_gain_[phase] = gain_error; }
  // code < 0: stuck at the code of the next sample
  void set_stuck(int phase, int code);

 private:
  uint16_t quantise(double code) const;

  SensorConfig config_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double fault_offset_[3] = {0, 0, 0};
  double fault_gain_[3] = {0, 0, 0};
  bool stuck_[3] = {false, false, false};
  int stuck_code_[3] = {-1, -1, -1};
};

}  // namespace afo::plant
