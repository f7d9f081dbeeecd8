// --emit-config: the whole firmware configuration (firmware/config_fields.h) that the design
// implies: the product configuration of the motor (firmware/default_config.h) on the scenario's
// power stage (or the default one), with the design's pole factor and speed-adaptation gains. A
// scenario applies it with [scenario] drive_config (hal_host/drive_config_io.h).
#include <stdexcept>

#include "analyses.h"
#include "hal_host/drive_config_io.h"
#include "hal_host/scenario.h"

namespace afo::design::tool {

void write_emit_config(const fs::path& p, const Ctx& c, const PiDesign& pi, const Margins& mg,
                       const std::string& scenario_path) {
  if (c.d.gain != GainDesign::stabilised)
    throw std::invalid_argument("--emit-config: the firmware has only the stabilised gain (observer.gain = \"" +
                                std::string(to_string(c.d.gain)) + "\" is a research option of the host tools)");
  afo::fw::DriveConfig config;
  if (scenario_path.empty()) {
    afo::plant::PlantConfig plant;  // the default power stage of docs/file-formats.md
    config = afo::host::product_drive_config(c.m, plant);
  } else {
    const afo::host::Scenario s = afo::host::load_scenario(scenario_path);
    if (fs::weakly_canonical(s.plant.motor.source_file) != fs::weakly_canonical(c.d.motor_file))
      throw std::invalid_argument("--emit-config: scenario " + scenario_path + " runs motor " + s.plant.motor.source_file +
                                  ", the design is for " + c.d.motor_file);
    config = s.drive;
  }
  config.estimator.pole_factor = static_cast<float>(c.d.k);
  config.estimator.speed_kp = static_cast<float>(pi.kp);
  config.estimator.speed_ki = static_cast<float>(pi.ki);
  std::ofstream f(p);
  if (!f) throw std::runtime_error("cannot write " + p.string());
  f << std::setprecision(10);
  f << "# Firmware configuration designed by afodrive-design from " << c.d.source_file << "\n"
    << "# motor: " << c.d.motor_file << " (" << c.m.name << ")"
    << (scenario_path.empty() ? std::string(", default power stage") : ", power stage of " + scenario_path) << "\n"
    << "# Speed-adaptation gains on the flux-normalised signal eps / |lam_hat|^2; reference point "
    << c.d.reference_speed << " rad/s mech, " << c.d.reference_load << " N m: slowest closed-loop eigenvalue "
    << pi.slowest << " 1/s, gain margin " << mg.gain_low << " .. " << mg.gain_high << ", phase margin "
    << mg.phase_margin_deg << " deg.\n"
    << "# Every field the firmware uses (docs/file-formats.md, configuration files); a scenario names this\n"
    << "# file in [scenario] drive_config.\n\n";
  afo::host::write_drive_config(f, config);
}

}  // namespace afo::design::tool
