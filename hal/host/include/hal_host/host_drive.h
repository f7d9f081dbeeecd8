#pragma once
// The firmware as the host closed loop runs it: the product's Drive<T>, or, when a study selects
// research options of the estimator (Scenario::research, estimator/research/), the same firmware
// instantiated with est::research::SelectableLaws. One interface for both, so that the runner and
// the tests need not know which.
#include <memory>

#include "estimator_research/research_laws.h"
#include "firmware/isr.h"
#include "hal_host/host_hal.h"

namespace afo::host {

template <typename T>
class HostDrive {
 public:
  virtual ~HostDrive() = default;
  virtual void on_pwm_interrupt(HostHal& hal, const afo::fw::DriveCommand& command) = 0;
  virtual const afo::fw::DriveState<T>& state() const = 0;
  virtual const afo::fw::DriveParams<T>& params() const = 0;
  // The product firmware, exactly as the target builds it; nullptr when research options are
  // selected (they do not exist on target, so such a run cannot be replayed there).
  virtual afo::fw::Drive<T>* product() = 0;
};

// The firmware of `params` (made from `config`) with the estimator laws of `research`.
template <typename T>
std::unique_ptr<HostDrive<T>> make_host_drive(const afo::fw::DriveParams<T>& params, int16_t dlog_prescaler,
                                              const afo::est::research::ResearchOptions& research,
                                              const afo::fw::DriveConfig& config);

}  // namespace afo::host
