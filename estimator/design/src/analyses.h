#pragma once
// The analyses of afodrive-design, one function each (docs/analysis.md has what each shows and
// how it compares with the paper). Each writes its CSV table(s) under `out` and its section of
// the summary to `md`; they run in this order and the speed-adaptation PI of section 4 feeds the
// later ones.
#include <ostream>
#include <string>

#include "design_output.h"

namespace afo::design::tool {

// The summary's title block: motor, design file, gain, flux and the motor's time constants.
void summary_header(const Ctx& c, std::ostream& md);
// 1. observer_gains.csv: K1, K2, H1, H2 and the motor and observer poles against speed, for every
// compared gain design; the pole-placement error against k x the motor poles.
void observer_gain_table(const Ctx& c, const fs::path& out, std::ostream& md);
// 2. gs.csv, gs_poles_zeros.csv: G(s) = eps / Delta_omega from the state space at the design
// file's speeds and loads, with the closed-form G(0) and the paper's Appendix D as printed.
void transfer_functions(const Ctx& c, const fs::path& out, std::ostream& md);
// 3. bode.csv: the flux-normalised G(j w) at no load, 0.1 .. 10^4 rad/s.
void bode_table(const Ctx& c, const fs::path& out);

// 4. The speed-adaptation PI at the reference point: the design file's gains ([adaptation] kp,
// ki) verified, or designed by the bandwidth rule; with its margins there.
struct SpeedAdaptation {
  PiDesign pi;
  Margins margins;  // at the reference point
};
SpeedAdaptation speed_adaptation(const Ctx& c, std::ostream& md);
// 4. margins_vs_speed.csv: slowest eigenvalue, gain and phase margins of that PI against speed at
// no load and +-half rated torque.
void margins_over_speed(const Ctx& c, const PiDesign& pi, const fs::path& out, std::ostream& md);
// 4b. regions.csv: the (Kp, Ki) plane by Lienard-Chipart, cross-checked by eigenvalues.
void kp_ki_regions(const Ctx& c, const PiDesign& pi, const fs::path& out, std::ostream& md);
// 5. root_locus.csv: closed-loop poles against a common factor on (Kp, Ki).
void root_loci(const Ctx& c, const PiDesign& pi, const fs::path& out);
// 6. stability_map.csv: G(0), observer and closed-loop stability over (speed, load), and the
// regenerating band's boundary.
void stability_map(const Ctx& c, const PiDesign& pi, const fs::path& out, std::ostream& md);
// 7. sensitivity.csv: the speed estimate's steady-state error against Rs_hat / Rs.
void rs_sensitivity(const Ctx& c, const PiDesign& pi, const fs::path& out, std::ostream& md);

// --emit-config: the whole firmware configuration (firmware/config_fields.h) that the design
// implies, written to `p`.
void write_emit_config(const fs::path& p, const Ctx& c, const PiDesign& pi, const Margins& mg,
                       const std::string& scenario_path);

// --stability-map: the low-speed (speed x load) map of every design; grids as FIRST:LAST:POINTS.
struct LowSpeedMapOptions {
  std::string speeds, loads, designs;
  double kp = 0, ki = 0, slow = 0;
  bool no_plots = false;
};
void low_speed_map(const DesignSpec& spec, const fs::path& out, const LowSpeedMapOptions& o);

}  // namespace afo::design::tool
