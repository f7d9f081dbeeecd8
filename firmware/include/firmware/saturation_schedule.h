#ifndef AFODRIVE_FIRMWARE_SATURATION_SCHEDULE_H
#define AFODRIVE_FIRMWARE_SATURATION_SCHEDULE_H
// Main-flux saturation in the drive (docs/equations.md 8.11): the coefficients that depend on the
// magnetising inductance, at the static inductance of the present rotor flux. The flux follows its
// reference through the rotor time constant (tens of ms), so they are a slow task
// (kSlowTaskSaturation, firmware/drive.h); between the table's knots they are interpolated in the
// flux, and the rotor-flux model's inductance is the curve's own lam / i_m(lam), so that its steady
// state is the curve's. Only a motor with a saturation table runs this; a linear one uses the
// constant coefficients of DriveParams, bit for bit as without the table.
#include <stdint.h>

#include "control/magnetising_curve.h"
#include "control/rotor_flux_model.h"
#include "estimator/adaptive_flux_observer.h"
#include "firmware/drive_params.h"

namespace afo {
namespace fw {

// The scheduled coefficients (derived data: a function of the parameters and the flux).
template <typename T>
struct SaturationState {
  ctl::RotorFluxModelParams<T> flux_model;   // lm_pu, decay and slip_gain at the flux
  T torque_per_current_flux;                 // Lm / Lr at the flux
  est::ObserverParams<typename EstimatorScalar<T>::type> observer;  // p.observer with the model at the flux
};

template <typename T>
inline T lerp(T a, T b, T f) {
  return a + f * (b - a);
}

// The coefficients at the rotor flux lam [pu] (the drive's flux model).
template <typename T>
inline void saturation_update(const DriveParams<T>& p, SaturationState<T>& s, T lam) {
  typedef typename EstimatorScalar<T>::type TE;
  const ctl::MagnetisingCurveParams<T>& c = p.magnetising;
  const T a = num::max_of(lam, T(0.0f));
  const int16_t k = ctl::curve_segment(c, a);
  const SaturationKnot<T>& lo = p.saturation_knot[k > 0 ? k - 1 : 0];
  const SaturationKnot<T>& hi = p.saturation_knot[k];
  const T f = ctl::curve_fraction(c, k, a);
  s.flux_model.lm_pu = ctl::static_inductance(c, k, a);
  s.flux_model.decay = lerp(lo.flux_model_decay, hi.flux_model_decay, f);
  s.flux_model.slip_gain = lerp(lo.slip_gain, hi.slip_gain, f);
  s.torque_per_current_flux = lerp(lo.torque_per_current_flux, hi.torque_per_current_flux, f);
  est::interpolate_model(lo.observer, hi.observer, num::convert<TE>(f), s.observer.model);
}

// At reset: the constant parameters, then the coefficients at zero flux.
template <typename T>
inline void saturation_reset(const DriveParams<T>& p, SaturationState<T>& s) {
  s.flux_model = p.flux_model;
  s.torque_per_current_flux = p.torque_per_current_flux;
  s.observer = p.observer;
  if (p.magnetising.points > 0) saturation_update(p, s, T(0.0f));
}

}  // namespace fw
}  // namespace afo

#endif
