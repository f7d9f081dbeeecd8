#include <filesystem>
#include <fstream>
#include <string>

#include "config/motor_params.h"
#include "firmware/identify/identified_config.h"
#include "hal_host/drive_config_io.h"
#include "scenario_sections.h"

namespace afo::host::scenario_detail {

using afo::cfg::TableView;

namespace {

// An observer-gain design name (the research options of estimator/research/).
afo::est::research::ObserverGainDesign gain_design_of(const TableView& t, const char* key) {
  namespace r = afo::est::research;
  const std::string d = t.string(key);
  if (d == "zero") return r::kGainZero;
  if (d == "pole_placement") return r::kGainPolePlacement;
  if (d == "stabilised") return r::kGainStabilised;
  if (d == "published") return r::kGainPublished;
  t.fail(key, "must be one of zero, pole_placement, stabilised, published");
}

// [mismatch]: the firmware's belief = motor file value x factor. `lm` scales the magnetising
// inductance (and a saturation table's static inductances) with the leakages unchanged (Ls and Lr move with it); `stator_leakage` and
// `rotor_leakage` scale Ls - Lm and Lr - Lm with Lm unchanged.
void read_mismatch(const TableView& t, afo::fw::MotorConfig& m) {
  auto factor = [&](const char* key) { return t.has(key) ? t.in_range(key, 0.1, 10.0, "x") : 1.0; };
  const double f_rs = factor("rs"), f_rr = factor("rr"), f_lm = factor("lm");
  const double f_lls = factor("stator_leakage"), f_llr = factor("rotor_leakage");
  m.rs *= static_cast<float>(f_rs);
  m.rr *= static_cast<float>(f_rr);
  const float l_ls = (m.ls - m.lm) * static_cast<float>(f_lls);
  const float l_lr = (m.lr - m.lm) * static_cast<float>(f_llr);
  m.lm *= static_cast<float>(f_lm);
  // A saturation table scales with lm: the belief's magnetising current at each flux is 1 / f_lm x.
  for (int16_t k = 0; k < m.saturation_points; ++k) m.saturation_current[k] /= static_cast<float>(f_lm);
  m.ls = m.lm + l_ls;
  m.lr = m.lm + l_lr;
  if (!(m.lm < m.ls)) t.fail(t.has("stator_leakage") ? "stator_leakage" : "lm", "makes Lm >= Ls");
  if (!(m.lm < m.lr)) t.fail(t.has("rotor_leakage") ? "rotor_leakage" : "lm", "makes Lm >= Lr");
}

// The estimator's research options and the run-time command keys of [estimator].
void read_estimator_extras(const TableView& t, Scenario& s) {
  namespace r = afo::est::research;
  auto& research = s.research;
  if (t.has("gain_design")) research.gain_design = static_cast<int16_t>(gain_design_of(t, "gain_design"));
  if (t.has("order")) {
    const long long o = t.integer("order");
    if (o < 1 || o > 4) t.fail("order", "must be 1 (forward Euler) to 4");
    research.series_order = static_cast<int16_t>(o);
  }
  if (t.has("rs_law")) {
    const std::string law = t.string("rs_law");
    if (law == "popov") research.rs_law = r::kRsLawPopov;
    else if (law == "decoupled") research.rs_law = r::kRsLawDecoupled;
    else t.fail("rs_law", "must be \"popov\" (eq. (35)) or \"decoupled\"");
  }
  if (t.has("popov_kp")) research.popov_kp = static_cast<float>(t.non_negative("popov_kp", "ohm"));
  if (t.has("popov_ki")) research.popov_ki = static_cast<float>(t.non_negative("popov_ki", "ohm/s"));
  s.rs_adaptation_start = t.number_or("rs_adaptation_start", -1.0);
}

// [scenario] firmware_motor: the firmware's belief is this motor file (an identified one,
// afodrive-commission), the plant keeps the scenario's motor. Its [inverter_error] becomes the
// dead-time compensation's characteristic (firmware/identify/identified_config.h).
afo::fw::DriveConfig firmware_motor_config(const TableView& sc, const std::string& path, const Scenario& s) {
  const std::string file = afo::cfg::resolve_relative(path, sc.string("firmware_motor"));
  if (!std::filesystem::is_regular_file(file) || !std::ifstream(file).good())
    sc.fail("firmware_motor", "cannot open " + file + " (must be a readable regular file)");
  const afo::cfg::MotorParams belief = afo::cfg::load_motor_file(file);
  afo::fw::BoardConfig board = board_config(s.plant);
  if (belief.inverter_error) {
    afo::fw::identify::IdentifyResult r = afo::fw::identify::IdentifyState().result;
    r.status = afo::fw::identify::kStatusValid;
    r.inverter_amplitude = static_cast<float>(belief.inverter_error->amplitude);
    r.vdc = static_cast<float>(belief.inverter_error->vdc);
    board = afo::fw::identify::identified_board(board, r);
  }
  return afo::fw::default_drive_config(motor_config(belief), board);
}

}  // namespace

void read_firmware(const TableView& root, const std::string& path, Scenario& s) {
  TableView sc = root.table("scenario");
  afo::fw::DriveConfig& c = s.drive;
  c = sc.has("firmware_motor") ? firmware_motor_config(sc, path, s) : product_drive_config(s.plant.motor, s.plant);
  if (sc.has("mode")) c.mode = static_cast<int16_t>(mode_of(sc, "mode"));
  const auto mismatch = root.optional_table("mismatch");
  if (mismatch) read_mismatch(*mismatch, c.motor);

  // A configuration file (afodrive-design --emit-config), then the scenario's own tables.
  if (sc.has("drive_config")) {
    const std::string file = afo::cfg::resolve_relative(path, sc.string("drive_config"));
    if (!std::filesystem::is_regular_file(file) || !std::ifstream(file).good())
      sc.fail("drive_config", "cannot open " + file + " (must be a readable regular file)");
    apply_drive_config_file(file, c);
  }
  read_design_overrides(root, c);
  if (auto t = root.optional_table("control"); t && t->has("current_bandwidth")) {
    // The delay-aware design (firmware/drive_params.h) needs alpha_c < 1/(1.5 h); keep margin.
    const double limit = 0.5 / (1.5 / s.plant.inverter.pwm_frequency);
    t->in_range("current_bandwidth", 1.0, limit, "rad/s");
  }
  if (auto t = root.optional_table("estimator")) {
    read_estimator_extras(*t, s);
    if (mismatch && mismatch->has("rs") && t->has("rs_initial_rel"))
      t->fail("rs_initial_rel", "conflicts with mismatch.rs: the firmware's belief already carries that factor");
  }
}

}  // namespace afo::host::scenario_detail
