#include <cmath>
#include <sstream>
#include <string>

#include "config/motor_params.h"
#include "config/toml_reader.h"
#include "motor_tables.h"

namespace afo::cfg {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void validate(const MotorParams& m, const TableView& ec, const TableView& lim) {
  if (!(m.lm < m.ls)) ec.fail("lm", "magnetising inductance must be below ls (Lm < Ls), else sigma <= 0");
  if (!(m.lm < m.lr)) ec.fail("lm", "magnetising inductance must be below lr (Lm < Lr), else sigma <= 0");
  if (m.max_current * m.max_current <= std::pow(m.rated_flux / m.lm, 2))
    lim.fail("max_current", "must exceed the magnetising current rated_flux/lm, or no torque is possible");
}
}  // namespace

MotorParams load_motor_file(const std::string& path) {
  TomlReader doc(path);
  TableView root = doc.root();
  MotorParams m;
  m.source_file = path;

  TableView motor = root.table("motor");
  m.name = motor.string("name");
  long long pp = motor.integer("pole_pairs");
  if (pp < 1 || pp > 32) motor.fail("pole_pairs", "must be an integer in [1, 32]");
  m.pole_pairs = static_cast<int>(pp);

  TableView np = root.table("nameplate");
  m.rated_power = np.positive("power", "W");
  m.rated_voltage_ll_rms = np.positive("voltage_ll_rms", "V");
  m.rated_frequency = np.positive("frequency", "Hz");
  m.rated_torque = np.positive("torque", "N m");
  m.rated_current_rms = np.positive("current_rms", "A");
  if (np.has("speed_rpm")) {
    const double n_sync = 60.0 * m.rated_frequency / m.pole_pairs;
    const double n = np.positive("speed_rpm", "rpm");
    if (!(n < n_sync))
      np.fail("speed_rpm", "must lie below the synchronous speed 60 f / p = " + num(n_sync) +
                               " rpm (a rated motoring point has positive slip)");
    m.rated_speed = n * 2.0 * kPi / 60.0;
  }
  if (np.has("power_factor")) m.rated_power_factor = np.in_range("power_factor", 0.01, 1.0, "-");
  if (np.has("efficiency")) {
    const double eta = np.number("efficiency");
    if (!(eta > 0.0 && eta < 1.0)) np.fail("efficiency", "must lie in (0, 1) (a fraction, not percent)");
    m.rated_efficiency = eta;
  }
  if (np.has("connection")) {
    const std::string c = np.string("connection");
    if (c == "star") m.connection = Connection::kStar;
    else if (c == "delta") m.connection = Connection::kDelta;
    else np.fail("connection", "must be \"star\" or \"delta\" (the equivalent circuit is per phase of the "
                               "equivalent star either way)");
  }

  TableView ec = root.table("equivalent_circuit");
  std::string units = ec.string("units");
  double z_base = 1.0, l_base = 1.0;
  if (units == "pu") {
    z_base = ec.positive("base_impedance", "ohm");
    double f_base = ec.positive("base_frequency", "Hz");
    l_base = z_base / (2.0 * kPi * f_base);
  } else if (units != "si") {
    ec.fail("units", "must be \"si\" (ohm, H) or \"pu\" (with base_impedance and base_frequency)");
  }
  m.rs = ec.positive("rs", units == "pu" ? "pu" : "ohm") * z_base;
  m.rr = ec.positive("rr", units == "pu" ? "pu" : "ohm") * z_base;
  m.ls = ec.positive("ls", units == "pu" ? "pu" : "H") * l_base;
  m.lr = ec.positive("lr", units == "pu" ? "pu" : "H") * l_base;
  m.lm = ec.positive("lm", units == "pu" ? "pu" : "H") * l_base;

  TableView mech = root.table("mechanics");
  m.inertia = mech.positive("inertia", "kg m^2");
  m.viscous_friction = mech.number_or("viscous_friction", 0.0);
  if (m.viscous_friction < 0.0) mech.fail("viscous_friction", "must not be negative [N m s/rad]");

  TableView lim = root.table("operating_limits");
  m.rated_flux = lim.positive("rated_flux", "Wb peak");
  m.max_current = lim.positive("max_current", "A peak");
  m.max_speed = lim.positive("max_speed", "rad/s mech");

  validate(m, ec, lim);

  // Optional tables, after the required ones whose values their conversions use; iron loss
  // before saturation (a no-load curve subtracts the core-loss current).
  if (auto t = root.optional_table("iron_loss")) m.iron_loss = detail::read_iron_loss(*t, m);
  if (auto t = root.optional_table("saturation")) m.saturation = detail::read_saturation(*t, m);
  if (auto t = root.optional_table("friction"))
    m.friction = detail::read_friction(*t, m, mech.has("viscous_friction"));
  if (auto t = root.optional_table("thermal")) m.thermal = detail::read_thermal(*t, m);
  if (auto t = root.optional_table("inverter_error")) {
    InverterError e;
    e.amplitude = t->non_negative("amplitude", "V");
    e.vdc = t->positive("vdc", "V");
    if (t->has("current") || t->has("voltage")) {
      e.current = t->number_array("current");
      e.voltage = t->number_array("voltage");
      if (e.current.size() != e.voltage.size()) t->fail("voltage", "must have as many points as current");
      for (size_t k = 1; k < e.current.size(); ++k)
        if (!(e.current[k] > e.current[k - 1])) t->fail("current", "must increase");
    }
    m.inverter_error = e;
  }
  doc.reject_unread_keys();
  return m;
}

MotorParams paper_motor() {
  MotorParams m;
  m.name = "Zaky 2009 Table I (250 W, 4 poles), base of docs/equations.md section 10";
  m.pole_pairs = 2;
  m.rated_power = 250.0;
  m.rated_voltage_ll_rms = 380.0;
  m.rated_frequency = 50.0;
  m.rated_torque = 1.5;
  m.rated_current_rms = 0.866;
  const double z_base = 380.0 * 380.0 / 250.0;
  const double l_base = z_base / (2.0 * kPi * 50.0);
  m.rs = 0.0658 * z_base;
  m.rr = 0.0485 * z_base;
  m.ls = 0.6274 * l_base;
  m.lr = 0.6274 * l_base;
  m.lm = 0.5406 * l_base;
  m.inertia = 0.0007;
  m.viscous_friction = 0.0;
  m.rated_flux = 0.85;
  m.max_current = 2.5;
  m.max_speed = 300.0;
  return m;
}

}  // namespace afo::cfg
