#ifndef AFODRIVE_CONTROL_FLUX_REFERENCE_H
#define AFODRIVE_CONTROL_FLUX_REFERENCE_H
// Rotor-flux reference with field weakening above base speed.
//
// Below the field-weakening speed omega_fw the flux is rated. Above it the flux falls as
// omega_fw / |omega_e| (constant-power region) so that the back-EMF stays inside the voltage the
// inverter can produce; omega_fw is designed at init from the steady-state stator voltage at
// rated flux and the design torque (docs/equations.md). A slow voltage-feedback loop trims the
// flux further when the current controller still runs out of voltage (parameter error, low DC
// link), and releases it again when voltage is available.
#include "numeric/scalar.h"

namespace afo {
namespace ctl {

template <typename T>
struct FluxReferenceParams {
  T rated_flux;       // [pu]
  T min_flux;         // floor [pu]
  T omega_fw;         // field-weakening start, electrical [pu]
  T trim_gain_step;   // voltage-loop integral gain times the step [flux pu per voltage pu]
  T voltage_margin;   // target |v| as a fraction of the available circle
};

template <typename T>
struct FluxReferenceState {
  T trim;  // <= 0, flux reduction from the voltage loop [pu]
  FluxReferenceState() : trim(T(0.0f)) {}
};

// omega_e: stator frequency estimate [pu]; v_mag / v_max: last voltage command and the circle;
// floor: the flux below which weakening stops adding voltage room (voltage_limit.h), [pu].
template <typename T>
inline T flux_reference(const FluxReferenceParams<T>& p, FluxReferenceState<T>& s, T omega_e, T v_mag,
                        T v_max, T floor) {
  const T w = num::abs(omega_e);
  T lam = p.rated_flux;
  if (w > p.omega_fw) lam = num::div(p.rated_flux * p.omega_fw, w);
  const T lowest = num::min_of(num::max_of(floor, p.min_flux), p.rated_flux);
  const T voltage_error = p.voltage_margin * v_max - v_mag;  // < 0: out of voltage
  // The trim never takes the flux below the floor (it would only make the voltage worse).
  const T trim_min = num::min_of(lowest - lam, T(0.0f));
  s.trim = num::clamp(s.trim + p.trim_gain_step * voltage_error, trim_min, T(0.0f));
  return num::max_of(lam + s.trim, lowest);
}

}  // namespace ctl
}  // namespace afo

#endif
