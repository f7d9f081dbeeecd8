#include <string>

#include "scenario_sections.h"

namespace afo::host {

double Profile::at(double t) const {
  if (points.empty()) return 0.0;
  if (t <= points.front().first) return interpolation == Interpolation::step && t < points.front().first ? 0.0 : points.front().second;
  for (size_t k = 1; k < points.size(); ++k) {
    if (t < points[k].first) {
      if (interpolation == Interpolation::step) return points[k - 1].second;
      const auto& [t0, v0] = points[k - 1];
      const auto& [t1, v1] = points[k];
      return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
    }
  }
  return points.back().second;
}

namespace scenario_detail {

using afo::cfg::TableView;

Profile read_profile(const TableView& t) {
  Profile p;
  std::string interp = t.string_or("interpolation", "step");
  if (interp == "linear") p.interpolation = Profile::Interpolation::linear;
  else if (interp != "step") t.fail("interpolation", "must be \"step\" or \"linear\"");
  // points = [[t, value], ...]
  auto times = t.number_array("times");
  auto values = t.number_array("values");
  if (times.size() != values.size() || times.empty())
    t.fail("values", "needs one value per entry of times (got " + std::to_string(values.size()) + " values for " +
                         std::to_string(times.size()) + " times)");
  for (size_t k = 0; k < times.size(); ++k) {
    if (k > 0 && !(times[k] > times[k - 1])) t.fail("times", "must be strictly increasing");
    p.points.emplace_back(times[k], values[k]);
  }
  return p;
}

afo::plant::LoadTerm read_load(const TableView& t) {
  afo::plant::LoadTerm l;
  using K = afo::plant::LoadTerm::Kind;
  std::string kind = t.string("kind");
  if (kind == "constant") {
    l.kind = K::constant;
    l.torque = t.number("torque");
  } else if (kind == "passive") {
    l.kind = K::passive;
    l.torque = t.non_negative("torque", "N m");
    l.speed_band = t.has("speed_band") ? t.positive("speed_band", "rad/s") : 0.05;
  } else if (kind == "step") {
    l.kind = K::step;
    l.torque = t.number("torque");
    l.t_start = t.non_negative("time", "s");
  } else if (kind == "ramp") {
    l.kind = K::ramp;
    l.torque = t.number("torque");
    l.t_start = t.non_negative("t_start", "s");
    l.t_end = t.number("t_end");
    if (!(l.t_end > l.t_start)) t.fail("t_end", "must be after t_start");
  } else if (kind == "viscous") {
    l.kind = K::viscous;
    l.coefficient = t.number("coefficient");
  } else {
    t.fail("kind", "must be one of constant, passive, step, ramp, viscous");
  }
  return l;
}

}  // namespace scenario_detail
}  // namespace afo::host
