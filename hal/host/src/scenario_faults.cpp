#include <cmath>
#include <string>

#include "scenario_sections.h"

namespace afo::host {

const char* fault_kind_name(FaultEvent::Kind kind) {
  switch (kind) {
    case FaultEvent::Kind::open_phase: return "open_phase";
    case FaultEvent::Kind::current_offset_step: return "current_offset_step";
    case FaultEvent::Kind::current_gain_step: return "current_gain_step";
    case FaultEvent::Kind::adc_stuck: return "adc_stuck";
    case FaultEvent::Kind::dc_sag: return "dc_sag";
    case FaultEvent::Kind::dc_surge: return "dc_surge";
    case FaultEvent::Kind::load_step: return "load_step";
    case FaultEvent::Kind::rs_drift: return "rs_drift";
    case FaultEvent::Kind::isr_overrun: return "isr_overrun";
    case FaultEvent::Kind::dc_loss: return "dc_loss";
    case FaultEvent::Kind::current_saturation: return "current_saturation";
  }
  return "unknown";
}

namespace scenario_detail {

using afo::cfg::TableView;

namespace {
int read_phase(const TableView& t, const char* key) {
  const std::string ph = t.string(key);
  if (ph == "a") return 0;
  if (ph == "b") return 1;
  if (ph == "c") return 2;
  t.fail(key, "must be \"a\", \"b\" or \"c\"");
}

}  // namespace

FaultEvent read_fault(const TableView& t, Scenario& s, bool& rs_drift_given) {
  using K = FaultEvent::Kind;
  FaultEvent f;
  const std::string kind = t.string("kind");
  f.time = t.non_negative("time", "s");
  if (!(f.time < s.duration)) t.fail("time", "must be before the end of the run (scenario.duration)");
  const double full_code = std::ldexp(1.0, s.plant.sensors.adc_bits) - 1.0;
  const auto& dc = s.plant.inverter.dc;
  if (kind == "open_phase") {
    f.kind = K::open_phase;
    f.channel = read_phase(t, "phase");
  } else if (kind == "current_offset_step") {
    f.kind = K::current_offset_step;
    f.channel = read_phase(t, "channel");
    f.value = t.number("counts");
    if (std::fabs(f.value) > full_code) t.fail("counts", "must be within the ADC range (+-" + std::to_string(static_cast<long long>(full_code)) + " counts)");
  } else if (kind == "current_gain_step") {
    f.kind = K::current_gain_step;
    f.channel = read_phase(t, "channel");
    f.value = t.in_range("gain_error", -1.0, 10.0, "relative");
  } else if (kind == "adc_stuck") {
    f.kind = K::adc_stuck;
    f.channel = read_phase(t, "channel");
    if (t.has("code")) {
      const long long c = t.integer("code");
      if (c < 0 || static_cast<double>(c) > full_code)
        t.fail("code", "must be in [0, " + std::to_string(static_cast<long long>(full_code)) + "] (sensors.adc_bits)");
      f.code = static_cast<int>(c);
    }
  } else if (kind == "dc_sag" || kind == "dc_surge") {
    f.kind = kind == "dc_sag" ? K::dc_sag : K::dc_surge;
    if (dc.stiff) t.fail("kind", "acts through the finite DC link: needs inverter.dc_link.stiff = false");
    f.value = t.positive("voltage", "V");
    if (f.kind == K::dc_sag && !(f.value < dc.vdc_nominal))
      t.fail("voltage", "a sag must be below the nominal DC link (inverter.vdc)");
    if (f.kind == K::dc_surge && !(f.value > dc.vdc_nominal))
      t.fail("voltage", "a surge must be above the nominal DC link (inverter.vdc)");
    if (f.kind == K::dc_surge && !(f.value < 2.0 * dc.vdc_nominal))
      t.fail("voltage", "a surge must be below twice the nominal DC link");
  } else if (kind == "load_step") {
    f.kind = K::load_step;
    f.value = t.number("torque");
    if (f.value == 0.0) t.fail("torque", "must not be zero");
    afo::plant::LoadTerm l;
    l.kind = afo::plant::LoadTerm::Kind::step;
    l.torque = f.value;
    l.t_start = f.time;
    s.plant.mechanics.load.push_back(l);
  } else if (kind == "rs_drift") {
    f.kind = K::rs_drift;
    if (rs_drift_given) t.fail("kind", "only one Rs drift per scenario ([motor_drift] or one [[fault]] rs_drift)");
    rs_drift_given = true;
    f.value = t.in_range("rs_rel", -0.9, 10.0, "relative");
    const double ramp = t.positive("ramp_time", "s");
    s.plant.rs_drift_rel = f.value;
    s.plant.rs_drift_t0 = f.time;
    s.plant.rs_drift_t1 = f.time + ramp;
  } else if (kind == "isr_overrun") {
    f.kind = K::isr_overrun;
    // The ISR at `time` takes this long on the HAL's simulated clock (hal_host/host_hal.h).
    f.value = t.positive("duration", "s");
    if (f.value > 1.0) t.fail("duration", "must be at most 1 s (the 32-bit tick counter of the ISR deadline)");
  } else if (kind == "dc_loss") {
    // The supply is lost: the source behind the rectifier goes to 0 V, the capacitor discharges
    // into the inverter.
    f.kind = K::dc_loss;
    if (dc.stiff) t.fail("kind", "acts through the finite DC link: needs inverter.dc_link.stiff = false");
    if (!dc.rectifier) t.fail("kind", "needs the rectifier (inverter.dc_link.rectifier = true): a 0 V source without it is a short");
  } else if (kind == "current_saturation") {
    // The channel's sensor saturates: its reading is limited to +-limit (the code of that current
    // around the converter's zero code).
    f.kind = K::current_saturation;
    f.channel = read_phase(t, "channel");
    f.value = t.positive("limit", "A");
    if (!(f.value < s.plant.sensors.current_full_scale))
      t.fail("limit", "must be below the current full scale (sensors.current_full_scale)");
  } else {
    t.fail("kind", "must be one of open_phase, current_offset_step, current_gain_step, adc_stuck, dc_sag, dc_surge, "
                   "dc_loss, current_saturation, load_step, rs_drift, isr_overrun");
  }
  return f;
}

}  // namespace scenario_detail
}  // namespace afo::host
