// afodrive-zoo: the standard scenario set on every motor of a folder, scaled to each motor's
// ratings, ideal and realistic, one table (docs/tools.md, docs/results.md "Motor zoo").
//   afodrive-zoo [--motors DIR_OR_FILES...] [--out DIR] [--jobs N] [--seeds N] [--scenarios A,B]
//                [--fixed-point]
// Writes OUT/scenarios/*.toml (rerun one with afodrive-hil), OUT/zoo.csv, OUT/zoo.md and
// OUT/zoo_summary.md (one row per motor, scenario and variant: the worst over the seeds); exits 1
// if any row misses its limit, 2 on bad input.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "config/config_error.h"
#include "hal_host/scenario.h"
#include "zoo.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  CLI::App app{"afodrive-zoo: the standard scenarios on every motor of a folder, ideal and realistic"};
  std::vector<std::string> motors_arg{"motors"};
  std::string out_dir = "out/zoo";
  int jobs = 0, seeds = 5, first_seed = 11;
  std::string only;
  bool fixed_point = false;
  std::vector<std::string> overrides;
  app.add_option("--motors", motors_arg, "motor folder or motor files (default motors/)");
  app.add_option("--out", out_dir, "output folder: scenarios/, zoo.csv, zoo.md");
  app.add_option("--jobs", jobs, "parallel runs (default: the number of cores)")->check(CLI::Range(0, 256));
  app.add_option("--seeds", seeds, "ADC noise seeds per realistic case (default 5)")->check(CLI::Range(1, 1000));
  app.add_option("--first-seed", first_seed, "first noise seed (default 11)");
  app.add_option("--scenarios", only, "comma-separated subset of the standard set (default: all)");
  app.add_flag("--fixed-point", fixed_point, "run the firmware built in fixed point (control Q24, estimator Q26, firmware/scalar_groups.h)");
  app.add_option("--set", overrides, "table.key=value set in every generated scenario (a study; TOML value text)");
  CLI11_PARSE(app, argc, argv);

  std::vector<std::string> motor_files;
  for (const std::string& a : motors_arg) {
    if (fs::is_directory(a)) {
      for (const auto& e : fs::directory_iterator(a))
        if (e.is_regular_file() && e.path().extension() == ".toml") motor_files.push_back(e.path().string());
    } else if (fs::is_regular_file(a)) {
      motor_files.push_back(a);
    } else {
      std::fprintf(stderr, "afodrive-zoo: %s: no such motor file or folder\n", a.c_str());
      return 2;
    }
  }
  std::sort(motor_files.begin(), motor_files.end());
  if (motor_files.empty()) {
    std::fprintf(stderr, "afodrive-zoo: no motor files (*.toml) given\n");
    return 2;
  }
  std::vector<afo::zoo::Kind> kinds;
  for (afo::zoo::Kind k : afo::zoo::all_kinds())
    if (only.empty() || ("," + only + ",").find(std::string(",") + afo::zoo::kind_name(k) + ",") != std::string::npos)
      kinds.push_back(k);
  if (kinds.empty()) {
    std::fprintf(stderr, "afodrive-zoo: --scenarios %s names none of the standard set\n", only.c_str());
    return 2;
  }

  const std::string scen_dir = out_dir + "/scenarios";
  std::vector<afo::zoo::MotorRatings> ratings;
  ratings.reserve(motor_files.size());
  std::vector<afo::zoo::Case> cases;
  try {
    for (const std::string& f : motor_files) ratings.push_back(afo::zoo::motor_ratings(f));
    for (const afo::zoo::MotorRatings& m : ratings) {
      // The firmware's own magnetising time for this motor: read from a probe of the generated set.
      const afo::zoo::Case probe = afo::zoo::make_case(m, kinds.front(), afo::zoo::Variant::ideal, first_seed, scen_dir, 0.0, overrides);
      const double t_mag = afo::host::load_scenario(probe.scenario_path).drive.control.magnetise_time;
      for (afo::zoo::Kind k : kinds) {
        cases.push_back(afo::zoo::make_case(m, k, afo::zoo::Variant::ideal, first_seed, scen_dir, t_mag, overrides));
        for (int s = 0; s < seeds; ++s)
          cases.push_back(afo::zoo::make_case(m, k, afo::zoo::Variant::realistic, first_seed + s, scen_dir, t_mag, overrides));
      }
    }
  } catch (const std::exception& e) {  // a bad motor file (file:line: key) or override
    std::fprintf(stderr, "afodrive-zoo: %s\n", e.what());
    return 2;
  }

  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<afo::zoo::Row> rows(cases.size());
  std::atomic<size_t> next{0};
  std::mutex mu;
  size_t done = 0;
  const auto worker = [&] {
    for (;;) {
      const size_t i = next.fetch_add(1);
      if (i >= cases.size()) return;
      rows[i] = afo::zoo::run_case(cases[i], fixed_point);
      std::lock_guard<std::mutex> lock(mu);
      ++done;
      std::fprintf(stderr, "[%zu/%zu] %s: %s (%.1f s)\n", done, cases.size(), cases[i].name.c_str(),
                   rows[i].pass() ? "pass" : rows[i].misses.c_str(), rows[i].wall);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(jobs, static_cast<int>(cases.size())); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  fs::create_directories(out_dir);
  std::ofstream csv(out_dir + "/zoo.csv"), md(out_dir + "/zoo.md");
  csv << afo::zoo::csv_header() << "\n";
  md << afo::zoo::markdown_header() << "\n";
  std::printf("%-18s %-16s %-9s %4s %5s %9s %9s %9s %8s %8s %6s %6s %5s %7s  %s\n", "motor", "scenario", "variant", "seed",
              "arith", "err_hat", "track", "limit", "zero_x", "hold", "fw_psi", "fw_v", "trip", "wall", "result");
  int missed = 0;
  for (const afo::zoo::Row& r : rows) {
    csv << afo::zoo::csv_row(r) << "\n";
    md << afo::zoo::markdown_row(r) << "\n";
    const auto o = [](double v) { return v < 0.0 ? std::string("-") : std::to_string(v).substr(0, 7); };
    std::printf("%-18s %-16s %-9s %4d %5s %9.4f %9.4f %9.4f %8s %8s %6s %6s %5d %7.1f  %s\n", r.motor.c_str(),
                r.scenario.c_str(), r.variant.c_str(), r.seed, r.fixed_point ? "fixed" : "float", r.err_hat, r.track,
                r.limits.steady, o(r.zero_crossing).c_str(), o(r.zero_hold).c_str(), o(r.fw_flux_rel).c_str(),
                o(r.fw_voltage_rel).c_str(), r.fault, r.wall, r.pass() ? "pass" : r.misses.c_str());
    if (!r.pass()) ++missed;
  }
  // The summary: one row per motor, scenario and variant, the worst over the seeds.
  {
    std::ofstream sum(out_dir + "/zoo_summary.md");
    sum << "| motor | scenario | variant | runs | est. error [rad/s] | tracking [rad/s] | limit [rad/s] | zero crossing "
           "[rad/s] | zero hold [rad/s] | FW flux / design | FW voltage / limit | trips | passed |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (size_t i = 0; i < rows.size();) {
      size_t j = i;
      afo::zoo::Row w = rows[i];
      int trips = 0, passed = 0;
      std::string trip_codes;
      for (; j < rows.size() && rows[j].motor == rows[i].motor && rows[j].scenario == rows[i].scenario &&
             rows[j].variant == rows[i].variant;
           ++j) {
        const afo::zoo::Row& r = rows[j];
        w.err_hat = std::max(w.err_hat, r.err_hat);
        w.track = std::max(w.track, r.track);
        w.zero_crossing = std::max(w.zero_crossing, r.zero_crossing);
        w.zero_hold = std::max(w.zero_hold, r.zero_hold);
        if (r.fw_flux_rel >= 0.0 && std::fabs(r.fw_flux_rel - 1.0) > std::fabs(w.fw_flux_rel - 1.0)) w.fw_flux_rel = r.fw_flux_rel;
        if (r.fw_voltage_rel >= 0.0) w.fw_voltage_rel = std::min(w.fw_voltage_rel, r.fw_voltage_rel);
        if (r.fault) {
          ++trips;
          trip_codes += (trip_codes.empty() ? " (" : ", ") + std::to_string(r.fault);
        }
        if (r.pass()) ++passed;
      }
      const auto f = [](double v) {
        char b[32];
        if (v < 0.0) return std::string("-");
        std::snprintf(b, sizeof b, "%.4g", v);
        return std::string(b);
      };
      const size_t n = j - i;
      sum << "| " << w.motor << " | " << w.scenario << " | " << w.variant << " | " << n << " | " << f(w.err_hat) << " | "
          << f(w.track) << " | " << f(w.limits.steady) << " | " << f(w.zero_crossing) << " | " << f(w.zero_hold) << " | "
          << f(w.fw_flux_rel) << " | " << f(w.fw_voltage_rel) << " | " << trips << (trips ? trip_codes + ")" : "") << " | "
          << (static_cast<size_t>(passed) == n ? "all" : std::to_string(passed) + " of " + std::to_string(n)) << " |\n";
      i = j;
    }
  }
  std::printf("%zu rows, %d missed their limits; table in %s/zoo.csv and %s/zoo.md (worst over the seeds: zoo_summary.md), "
              "scenarios in %s\n",
              rows.size(), missed, out_dir.c_str(), out_dir.c_str(), scen_dir.c_str());
  return missed ? 1 : 0;
}
