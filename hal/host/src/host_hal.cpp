#include "hal_host/host_hal.h"

#include <algorithm>
#include <cmath>

namespace afo::host {

afo::hal::AdcFrame HostHal::read_adc() {
  const afo::plant::AdcSample s = plant_.sample_adc();
  afo::hal::AdcFrame f{};
  for (int k = 0; k < 3; ++k) f.current[k] = s.current[k];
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
}

}  // namespace afo::host
