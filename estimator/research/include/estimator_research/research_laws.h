#ifndef AFODRIVE_ESTIMATOR_RESEARCH_RESEARCH_LAWS_H
#define AFODRIVE_ESTIMATOR_RESEARCH_RESEARCH_LAWS_H
// The observer's design choices selectable at run time, for the host tools' studies: the gain
// design (observer_gain_designs.h), the Rs law (the product's decoupled law or the paper's eq. (35),
// popov_rs_law.h) and the order of the exponential series (1 = forward Euler .. 4). A policy of
// est::observer_step_with with the members of est::ProductLaws; the firmware is built with
// ProductLaws, so none of these choices is a branch in the target image.
#include <stdint.h>

#include "estimator/adaptive_flux_observer.h"
#include "estimator_research/observer_gain_designs.h"
#include "estimator_research/popov_rs_law.h"

namespace afo {
namespace est {
namespace research {

enum RsLaw { kRsLawPopov = 0, kRsLawDecoupled = 1 };

// What a study selects (SI gains for eq. (35)); the defaults are the product's choices.
struct ResearchOptions {
  int16_t gain_design;   // ObserverGainDesign
  int16_t rs_law;        // RsLaw
  int16_t series_order;  // 1..4
  float popov_kp;        // K_PR [ohm] on the normalised eq. (35) signal
  float popov_ki;        // K_IR [ohm/s]
  ResearchOptions()
      : gain_design(kGainStabilised), rs_law(kRsLawDecoupled), series_order(ProductLaws<float>::kSeriesOrder),
        popov_kp(0.0f), popov_ki(200.0f) {}
  bool is_product() const {
    return gain_design == kGainStabilised && rs_law == kRsLawDecoupled &&
           series_order == ProductLaws<float>::kSeriesOrder;
  }
};

template <typename T>
struct SelectableLaws {
  ObserverGainDesign design;
  RsLaw rs_law;
  int16_t order;
  PopovRsParams<T> popov;

  int16_t series_order() const { return order; }
  detail::ObserverMatrix<T> matrix(const ObserverParams<T>& p, ObserverState<T>& s) const {
    if (design == kGainStabilised) return ProductLaws<T>().matrix(p, s);
    const GainPlan<T> plan = plan_gain(p.model, s.rs.estimate, design, p.pole_factor, p.slip_margin_step);
    const T w = s.speed.estimate * p.model.speed_to_step;
    return detail::observer_matrix(p.model, gain(plan, w), w, s.rs.estimate);
  }
  void rs_update(const ObserverParams<T>& p, ObserverState<T>& s, const detail::ObserverMatrix<T>& f,
                 const ObserverInputs<T>& in, T speed_change) const {
    if (rs_law == kRsLawDecoupled) {
      ProductLaws<T>().rs_update(p, s, f, in, speed_change);
      return;
    }
    popov_rs_step(p.rs, popov, s.rs, s.error, s.i_hat, in.adapt_rs, in.torque_current, in.stator_frequency,
                  speed_change);
  }
};

// The laws of `o` for an observer at step h [s] with impedance base z_base [ohm] and the Popov
// normalisation floor min_current_sq [pu^2].
template <typename T>
SelectableLaws<T> make_selectable_laws(const ResearchOptions& o, float h, float z_base, float min_current_sq) {
  SelectableLaws<T> l;
  l.design = static_cast<ObserverGainDesign>(o.gain_design);
  l.rs_law = static_cast<RsLaw>(o.rs_law);
  l.order = o.series_order;
  l.popov.kp = T(o.popov_kp / z_base);
  l.popov.ki_step = T(o.popov_ki / z_base * h);
  l.popov.min_current_sq = T(min_current_sq);
  return l;
}

}  // namespace research
}  // namespace est
}  // namespace afo

#endif
