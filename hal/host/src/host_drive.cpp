#include "hal_host/host_drive.h"

#include "hal_host/hil_simulation.h"  // FixedScalar

namespace afo::host {
namespace {

template <typename T, class Laws>
class HostDriveOf final : public HostDrive<T> {
 public:
  HostDriveOf(const afo::fw::DriveParams<T>& p, int16_t prescaler, const Laws& laws) : drive_(p, prescaler, laws) {}
  void on_pwm_interrupt(HostHal& hal, const afo::fw::DriveCommand& command) override {
    drive_.on_pwm_interrupt(hal, command);
  }
  const afo::fw::DriveState<T>& state() const override { return drive_.state(); }
  const afo::fw::DriveParams<T>& params() const override { return drive_.params(); }
  afo::fw::Drive<T>* product() override {
    if constexpr (std::is_same_v<afo::fw::Drive<T, Laws>, afo::fw::Drive<T>>) return &drive_;
    return nullptr;
  }

 private:
  afo::fw::Drive<T, Laws> drive_;
};

}  // namespace

template <typename T>
std::unique_ptr<HostDrive<T>> make_host_drive(const afo::fw::DriveParams<T>& params, int16_t dlog_prescaler,
                                              const afo::est::research::ResearchOptions& research,
                                              const afo::fw::DriveConfig& config) {
  using TE = typename afo::fw::EstimatorScalar<T>::type;
  if (research.is_product())
    return std::make_unique<HostDriveOf<T, typename afo::fw::ProductLaws<T>::type>>(
        params, dlog_prescaler, typename afo::fw::ProductLaws<T>::type());
  // The eq. (35) signal's normalisation floor: 1 % of the rated magnetising current squared.
  const float i_mag = config.motor.rated_flux / config.motor.lm / params.base.current;
  const auto laws = afo::est::research::make_selectable_laws<TE>(research, 1.0f / config.board.pwm_frequency,
                                                                 params.base.impedance, 0.01f * i_mag * i_mag);
  return std::make_unique<HostDriveOf<T, afo::est::research::SelectableLaws<TE>>>(params, dlog_prescaler, laws);
}

template std::unique_ptr<HostDrive<float>> make_host_drive(const afo::fw::DriveParams<float>&, int16_t,
                                                           const afo::est::research::ResearchOptions&,
                                                           const afo::fw::DriveConfig&);
template std::unique_ptr<HostDrive<FixedScalar>> make_host_drive(const afo::fw::DriveParams<FixedScalar>&, int16_t,
                                                                 const afo::est::research::ResearchOptions&,
                                                           const afo::fw::DriveConfig&);

}  // namespace afo::host
