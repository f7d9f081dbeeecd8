#pragma once
// The magnetising branch of the T circuit for the plant: the motor file's curve psi_m(i_m)
// (config/magnetising_curve.h, magnitudes of collinear space vectors: the branch is isotropic) or
// the linear lm, with what the machine equations need of it (machine.h).
#include <optional>

#include "config/magnetising_curve.h"
#include "config/motor_params.h"

namespace afo::plant {

class MagnetisingBranch {
 public:
  explicit MagnetisingBranch(const afo::cfg::MotorParams& motor);

  bool saturates() const { return curve_.has_value(); }
  // |i_m| [A] for the flux magnitude psi >= 0 [Wb].
  double current(double psi) const;
  // The branch in series with the rotor leakage llr, driven by w = i_s + lam / Llr: the i_m >= 0
  // and psi = psi_m(i_m) with i_m + psi / llr = w (no iron loss: i_s + i_r = i_m and
  // lam = Llr i_r + psi_m), and the incremental inductance there.
  void solve_with_leakage(double w, double llr, double& psi, double& i_m, double& l_incremental) const;
  // Stored energy per unit of 3/2: int_0^psi i_m(p) dp [J] (psi >= 0).
  double energy(double psi) const;
  double lm_at_origin() const;  // [H]

 private:
  std::optional<afo::cfg::MagnetisingCurve> curve_;
  double lm_;
};

}  // namespace afo::plant
