#include "hal_host/host_hal.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace afo::host {

afo::hal::AdcFrame HostHal::read_adc() {
  const afo::plant::AdcSample s = plant_.sample_adc();
  afo::hal::AdcFrame f{};
  for (int k = 0; k < 3; ++k) f.current[k] = std::clamp(s.current[k], clip_lo_[k], clip_hi_[k]);
  f.vdc = s.vdc;
  // Hardware overcurrent comparator on the true phase currents (trip-zone input on target).
  const auto& i = plant_.truth().i_phase;
  const bool over = std::max({std::fabs(i[0]), std::fabs(i[1]), std::fabs(i[2])}) > trip_current_;
  f.fault_inputs = over ? 1u : 0u;
  return f;
}

std::array<double, 3> HostHal::active_duty() const {
  std::array<double, 3> d{};
  for (int k = 0; k < 3; ++k) d[k] = std::clamp(static_cast<double>(active_.compare[k]) / period_counts_, 0.0, 1.0);
  return d;
}

void HostHal::advance_plant() {
  plant_.advance(active_duty(), active_.enable);
  active_ = pending_;
  ++period_index_;
  if (reads_this_period_ > 0) injected_isr_time_ = -1.0;  // an injected duration lasts one ISR
  reads_this_period_ = 0;
}

void HostHal::set_clock(double frequency, double period, double isr_time, bool wall) {
  clock_frequency_ = frequency;
  ticks_per_period_ = frequency * period;
  isr_time_ = isr_time;
  wall_clock_ = wall;
}

uint32_t HostHal::timer_ticks() {
  const auto wrap = [](double ticks) { return static_cast<uint32_t>(static_cast<uint64_t>(std::llround(ticks))); };
  if (wall_clock_) {
    const double ns = static_cast<double>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
    return wrap(std::fmod(ns * 1e-9 * clock_frequency_, 4294967296.0));
  }
  const double start = std::fmod(static_cast<double>(period_index_) * ticks_per_period_, 4294967296.0);
  const double duration = injected_isr_time_ >= 0.0 ? injected_isr_time_ : isr_time_;
  return wrap(start + (reads_this_period_++ == 0 ? 0.0 : duration * clock_frequency_));
}

}  // namespace afo::host
