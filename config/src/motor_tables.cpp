#include "motor_tables.h"

#include <cmath>
#include <complex>
#include <sstream>
#include <string>
#include <vector>

namespace afo::cfg::detail {

namespace {
constexpr double kPi = 3.14159265358979323846;
const double kSqrt2 = std::sqrt(2.0);
const double kSqrt3 = std::sqrt(3.0);

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Exactly one of two alternative keys; returns true for `a`. `what` completes "give ...".
bool exactly_one(const TableView& t, const char* a, const char* b, const std::string& what) {
  const bool ha = t.has(a), hb = t.has(b);
  if (ha && hb) t.fail(b, std::string("give ") + a + " or " + b + ", not both");
  if (!ha && !hb) t.fail("", "give " + what);
  return ha;
}

// A pair that must come together: returns true if both are present, false if neither.
bool both_or_neither(const TableView& t, const char* a, const char* b) {
  const bool ha = t.has(a), hb = t.has(b);
  if (ha != hb) t.fail(ha ? a : b, std::string("needs ") + (ha ? b : a) + " too");
  return ha;
}

// --- [saturation] --------------------------------------------------------------------------

// A table array: at least two finite values, positive except that the first point may be the
// origin (value 0), which the curve contains anyway.
std::vector<double> curve_array(const TableView& t, const char* key, const char* unit) {
  std::vector<double> v = t.number_array(key);
  if (v.size() < 2) t.fail(key, "a curve needs at least two points");
  for (size_t k = 0; k < v.size(); ++k)
    if (!(v[k] > 0.0) && !(k == 0 && v[k] == 0.0))
      t.fail(key, "point " + std::to_string(k + 1) + ": must be positive [" + unit + "], got " + num(v[k]));
  return v;
}

void same_length(const TableView& t, const char* a, const std::vector<double>& va, const char* b,
                 const std::vector<double>& vb) {
  if (va.size() != vb.size())
    t.fail(b, std::string("has ") + std::to_string(vb.size()) + " points, " + a + " has " +
                  std::to_string(va.size()));
}

// Checks that (i_k, psi_k) rise strictly, drops a leading origin, and builds the curve. The key
// named for a fault is the one whose values broke the order.
MagnetisingCurve checked_curve(const TableView& t, std::vector<double> i, std::vector<double> psi,
                               const char* current_key, const char* flux_key) {
  size_t first = 1;  // the file's number of the first point kept
  if (i.front() == 0.0 || psi.front() == 0.0) {
    if (i.front() != 0.0 || psi.front() != 0.0)
      t.fail(i.front() == 0.0 ? flux_key : current_key,
             "point 1: zero current must have zero flux (the origin)");
    i.erase(i.begin());
    psi.erase(psi.begin());
    first = 2;
  }
  for (size_t k = 1; k < i.size(); ++k) {
    const std::string point = "point " + std::to_string(k + first);
    if (!(i[k] > i[k - 1]))
      t.fail(current_key, point + ": magnetising current " + num(i[k]) + " A is not above the previous point's " +
                              num(i[k - 1]) + " A (the points must be in increasing order)");
    if (!(psi[k] > psi[k - 1]))
      t.fail(flux_key, point + ": magnetising flux " + num(psi[k]) + " Wb is not above the previous point's " +
                           num(psi[k - 1]) + " Wb at a higher current: psi_m(i_m) must increase strictly "
                           "(incremental inductance > 0)");
  }
  return MagnetisingCurve::table(std::move(i), std::move(psi));
}

MagnetisingCurve read_saturation_table(const TableView& t) {
  const bool has_i = t.has("current"), has_psi = t.has("flux"), has_l = t.has("lm");
  if (has_i + has_psi + has_l != 2)
    t.fail("", "a table gives exactly two of current [A peak], flux [Wb peak] and lm [H]");
  if (has_i && has_psi) {
    std::vector<double> i = curve_array(t, "current", "A peak"), psi = curve_array(t, "flux", "Wb peak");
    same_length(t, "current", i, "flux", psi);
    return checked_curve(t, std::move(i), std::move(psi), "current", "flux");
  }
  std::vector<double> l = curve_array(t, "lm", "H");
  for (size_t k = 0; k < l.size(); ++k)
    if (!(l[k] > 0.0)) t.fail("lm", "point " + std::to_string(k + 1) + ": must be positive [H], got " + num(l[k]));
  if (has_i) {  // static Lm against current: psi_m = Lm i_m
    std::vector<double> i = curve_array(t, "current", "A peak");
    same_length(t, "current", i, "lm", l);
    std::vector<double> psi(i.size());
    for (size_t k = 0; k < i.size(); ++k) psi[k] = l[k] * i[k];
    return checked_curve(t, std::move(i), std::move(psi), "current", "lm");
  }
  // static Lm against flux: i_m = psi_m / Lm
  std::vector<double> psi = curve_array(t, "flux", "Wb peak");
  same_length(t, "flux", psi, "lm", l);
  std::vector<double> i(psi.size());
  for (size_t k = 0; k < psi.size(); ++k) i[k] = psi[k] / l[k];
  return checked_curve(t, std::move(i), std::move(psi), "lm", "flux");
}

// The air-gap (magnetising-branch) voltage E [V rms phase] and magnetising current I_m [A rms]
// of one no-load point: terminal voltage V and current I0 [rms phase], stator Z_s = Rs + j X_ls,
// core-loss resistance r_fe (0: none). With E as the reference phasor the core-loss current
// E / r_fe is in phase and I_m lags by 90 degrees, I0^2 = (E / r_fe)^2 + I_m^2, and
// V = E + Z_s (E / r_fe - j I_m). Without r_fe this is closed form,
// E = sqrt(V^2 - (Rs I0)^2) - X_ls I0; with it, |V(E)| = V is solved by bisection.
// Returns false if no E in (0, V] fits.
bool no_load_point(double v, double i0, double rs, double x_ls, double r_fe, double& e, double& i_m) {
  if (r_fe <= 0.0) {
    const double d = v * v - rs * rs * i0 * i0;
    if (d <= 0.0) return false;
    e = std::sqrt(d) - x_ls * i0;
    i_m = i0;
    return e > 0.0;
  }
  const std::complex<double> z_s(rs, x_ls);
  auto mismatch = [&](double ee) {
    const double ife = ee / r_fe;
    const double im = std::sqrt(std::max(i0 * i0 - ife * ife, 0.0));
    return std::abs(ee + z_s * std::complex<double>(ife, -im)) - v;
  };
  double lo = 0.0, hi = std::min(v, r_fe * i0);
  if (!(mismatch(lo) < 0.0 && mismatch(hi) > 0.0)) return false;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (mismatch(mid) < 0.0 ? lo : hi) = mid;
  }
  e = 0.5 * (lo + hi);
  i_m = std::sqrt(std::max(i0 * i0 - (e / r_fe) * (e / r_fe), 0.0));
  return e > 0.0 && i_m > 0.0;
}

MagnetisingCurve read_saturation_no_load(const TableView& t, const MotorParams& m) {
  const bool line_line = exactly_one(t, "voltage_ll_rms", "voltage_phase_rms",
                                     "voltage_ll_rms or voltage_phase_rms [V rms] with current_rms [A rms]");
  const char* v_key = line_line ? "voltage_ll_rms" : "voltage_phase_rms";
  std::vector<double> v = curve_array(t, v_key, "V rms");
  std::vector<double> i0 = curve_array(t, "current_rms", "A rms");
  same_length(t, v_key, v, "current_rms", i0);
  const double f = t.has("frequency") ? t.positive("frequency", "Hz") : m.rated_frequency;
  const double w = 2.0 * kPi * f;
  const double r_fe = m.iron_loss ? m.iron_loss->r_fe : 0.0;
  std::vector<double> i_m(v.size()), psi_m(v.size());
  for (size_t k = 0; k < v.size(); ++k) {
    if (v[k] == 0.0 && i0[k] == 0.0) continue;  // the origin
    double e = 0.0, im = 0.0;
    const double v_phase = line_line ? v[k] / kSqrt3 : v[k];
    if (!no_load_point(v_phase, i0[k], m.rs, w * (m.ls - m.lm), r_fe, e, im))
      t.fail(v_key, "point " + std::to_string(k + 1) + ": " + num(v[k]) + " V at " + num(i0[k]) +
                        " A leaves no magnetising voltage after the stator drop (and core-loss current) "
                        "of the equivalent circuit");
    psi_m[k] = kSqrt2 * e / w;
    i_m[k] = kSqrt2 * im;
  }
  return checked_curve(t, std::move(i_m), std::move(psi_m), "current_rms", v_key);
}

}  // namespace

MagnetisingCurve read_saturation(const TableView& t, const MotorParams& m) {
  const std::string kind = t.string("kind");
  if (kind == "table") return read_saturation_table(t);
  if (kind == "no_load") return read_saturation_no_load(t, m);
  if (kind == "inverse_power")
    return MagnetisingCurve::inverse_power(t.positive("lm_unsaturated", "H"), t.positive("beta", "1/Wb"),
                                           t.positive("exponent", "-"));
  t.fail("kind", "must be \"table\", \"no_load\" or \"inverse_power\", got \"" + kind + "\"");
}

// --- [iron_loss] ---------------------------------------------------------------------------

IronLoss read_iron_loss(const TableView& t, const MotorParams& m) {
  IronLoss out;
  if (exactly_one(t, "r_fe", "loss", "r_fe [ohm], or loss [W] with voltage_ll_rms or emf_ll_rms [V]")) {
    out.r_fe = t.positive("r_fe", "ohm");
    return out;
  }
  const double p = t.positive("loss", "W");
  const bool terminal = exactly_one(t, "voltage_ll_rms", "emf_ll_rms",
                                    "the voltage the loss holds at: voltage_ll_rms (terminals, no load) or "
                                    "emf_ll_rms (magnetising branch) [V rms line-line]");
  const double f = t.has("frequency") ? t.positive("frequency", "Hz") : m.rated_frequency;
  double e_ll = 0.0;  // air-gap voltage, line-line rms
  if (terminal) {
    // No load (rotor branch open): the divider jX_m / (Rs + jX_s).
    const double w = 2.0 * kPi * f;
    e_ll = t.positive("voltage_ll_rms", "V") * w * m.lm / std::hypot(m.rs, w * m.ls);
  } else {
    e_ll = t.positive("emf_ll_rms", "V");
  }
  // 3 phases of the equivalent star, each across E_ll / sqrt(3): P = 3 (E_ll / sqrt(3))^2 / r_fe.
  out.r_fe = e_ll * e_ll / p;
  return out;
}

// --- [friction] ----------------------------------------------------------------------------

Friction read_friction(const TableView& t, MotorParams& m, bool mechanics_has_viscous) {
  Friction out;
  out.coulomb = t.has("coulomb") ? t.non_negative("coulomb", "N m") : 0.0;
  if (t.has("viscous")) {
    if (mechanics_has_viscous)
      t.fail("viscous", "the viscous coefficient is also given as mechanics.viscous_friction: give it once");
    m.viscous_friction = t.non_negative("viscous", "N m s/rad");
  }
  const bool has_t = t.has("windage"), has_p = t.has("windage_loss");
  if (has_t && has_p) t.fail("windage_loss", "give windage or windage_loss, not both");
  if (has_t || has_p) {
    const char* key = has_t ? "windage" : "windage_loss";
    if (!m.rated_speed)
      t.fail(key, "is given at the rated speed: the nameplate needs speed_rpm");
    out.windage_speed = *m.rated_speed;
    out.windage = has_t ? t.non_negative("windage", "N m")
                        : t.non_negative("windage_loss", "W") / out.windage_speed;
  }
  return out;
}

// --- [thermal] -----------------------------------------------------------------------------

Thermal read_thermal(const TableView& t, const MotorParams& m) {
  Thermal out;
  out.stator_reference_temperature = t.in_range("reference_temperature", -50.0, 250.0, "deg C");
  out.rotor_reference_temperature = t.has("rotor_reference_temperature")
                                        ? t.in_range("rotor_reference_temperature", -50.0, 250.0, "deg C")
                                        : out.stator_reference_temperature;
  if (t.has("stator_temperature_coefficient"))
    out.stator_temperature_coefficient = t.in_range("stator_temperature_coefficient", 1e-4, 1e-2, "1/K");
  if (t.has("rotor_temperature_coefficient"))
    out.rotor_temperature_coefficient = t.in_range("rotor_temperature_coefficient", 1e-4, 1e-2, "1/K");
  if (t.has("ambient_temperature")) out.ambient_temperature = t.in_range("ambient_temperature", -50.0, 100.0, "deg C");
  const bool rc = both_or_neither(t, "thermal_resistance", "thermal_capacitance");
  const bool tau = both_or_neither(t, "time_constant", "rated_temperature_rise");
  if (rc && tau) t.fail("time_constant", "give thermal_resistance and thermal_capacitance, or time_constant and "
                                         "rated_temperature_rise, not both");
  if (rc) {
    out.thermal_resistance = t.positive("thermal_resistance", "K/W");
    out.thermal_capacitance = t.positive("thermal_capacitance", "J/K");
  } else if (tau) {
    if (!m.rated_efficiency)
      t.fail("rated_temperature_rise", "needs the rated losses: the nameplate needs efficiency");
    // Rated losses P (1/eta - 1) heat the windings by the rated rise in steady state.
    const double losses = m.rated_power * (1.0 / *m.rated_efficiency - 1.0);
    out.thermal_resistance = t.positive("rated_temperature_rise", "K") / losses;
    out.thermal_capacitance = t.positive("time_constant", "s") / *out.thermal_resistance;
  }
  return out;
}

}  // namespace afo::cfg::detail
