// afodrive-sweep and the regeneration scenarios (docs/sweep.md).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "hal_host/trace.h"
#include "hal_host/trace_stats.h"
#include "sweep.h"

namespace {

const std::string kSrc = AFO_SOURCE_DIR;
const std::string kBase = kSrc + "/scenarios/regen_8rads_50pct_ideal.toml";

afo::sweep::SweepSpec small_spec() {
  // 2 speeds x 2 loads, one point in the regenerating band (+8 rad/s, -0.75 N m)
  return afo::sweep::make_spec(kBase, "-8:8:2", "-0.75:0.75:2", 1.5, 1.0, "", -1.0);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("afo_test_sweep_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST(Sweep, AxisParsing) {
  const auto a = afo::sweep::parse_axis("-30:30:31");
  EXPECT_EQ(a.points, 31);
  EXPECT_DOUBLE_EQ(a.at(0), -30.0);
  EXPECT_DOUBLE_EQ(a.at(15), 0.0);
  EXPECT_DOUBLE_EQ(a.at(30), 30.0);
  EXPECT_DOUBLE_EQ(afo::sweep::parse_axis("2.5").at(0), 2.5);
  EXPECT_THROW(afo::sweep::parse_axis("1:2"), std::invalid_argument);
  EXPECT_THROW(afo::sweep::parse_axis("1:2:0"), std::invalid_argument);
  EXPECT_THROW(afo::sweep::parse_axis("1:x:3"), std::invalid_argument);
}

TEST(Sweep, CaseScenarioReplacesReferenceAndLoad) {
  const auto spec = small_spec();
  ASSERT_EQ(spec.cases(), 4);
  const auto s = afo::sweep::case_scenario(spec, 3);  // speed index 1, load index 1
  EXPECT_DOUBLE_EQ(s.speed_reference.at(0.0), 8.0);
  EXPECT_DOUBLE_EQ(s.speed_reference.at(1.4), 8.0);
  ASSERT_EQ(s.plant.mechanics.load.size(), 1u);
  EXPECT_DOUBLE_EQ(s.plant.mechanics.load[0].torque, 0.75);
  EXPECT_DOUBLE_EQ(s.plant.mechanics.brake_release, 0.4);
  EXPECT_DOUBLE_EQ(s.duration, 1.5);
  const auto pp = afo::sweep::make_spec(kBase, "8", "0", 1.5, 1.0, "pole_placement", 1.5);
  EXPECT_EQ(afo::sweep::case_scenario(pp, 0).research.gain_design, 1);
  EXPECT_FLOAT_EQ(afo::sweep::case_scenario(pp, 0).drive.estimator.pole_factor, 1.5f);
  const auto pub = afo::sweep::make_spec(kBase, "8", "0", 1.5, 1.0, "published", -1.0);
  EXPECT_EQ(afo::sweep::case_scenario(pub, 0).research.gain_design, 3);
  EXPECT_THROW(afo::sweep::make_spec(kBase, "8", "0", 1.5, 1.0, "kubota", -1.0), std::invalid_argument);
  // Commanded stator frequency: p_p omega + Rr T / (1.5 p_p lam^2) (paper motor, 0.85 Wb, no friction
  // in the motor file): 16 - 9.693 at +8 rad/s, -0.75 N m.
  EXPECT_NEAR(afo::sweep::commanded_stator_frequency(spec, 8.0, -0.75), 16.0 - 28.0136 * 0.75 / (3.0 * 0.85 * 0.85), 0.02);
}

// The parallel run agrees exactly with the same points run one by one.
TEST(Sweep, ParallelEqualsOneByOne) {
  const auto spec = small_spec();
  int calls = 0;
  const auto par = afo::sweep::run_sweep(spec, 0, 1, 4, [&](int done, int total, const afo::sweep::CaseResult&) {
    ++calls;
    EXPECT_EQ(done, calls);
    EXPECT_EQ(total, 4);
  });
  ASSERT_EQ(par.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const auto one = afo::sweep::run_case(spec, k);
    EXPECT_EQ(afo::sweep::csv_row(par[k]), afo::sweep::csv_row(one)) << "case " << k;
    EXPECT_EQ(par[k].mean_err_hat, one.mean_err_hat);
    EXPECT_EQ(par[k].max_err_hat, one.max_err_hat);
    EXPECT_EQ(par[k].omega_e, one.omega_e);
    EXPECT_EQ(par[k].fault, one.fault);
    // omega_e of the run = omega_e_cmd + p_p (omega_m - omega_ref) (the runs are 1.5 s: not settled)
    if (one.stable) {
      EXPECT_NEAR(one.omega_e, one.omega_e_cmd, 2.0 * one.abs_mean_track + 0.3) << "case " << k;
    }
    std::printf("case %d: speed %g load %g omega_e %.3f mean|err| %.4f |track| %.4f fault %d stable %d\n", k, one.speed,
                one.load, one.omega_e, one.mean_err_hat, one.abs_mean_track, one.fault, one.stable);
  }
  // plausibility: the motoring points are stable, omega_e has the sign of speed + slip
  EXPECT_TRUE(par[0].stable);  // -8 rad/s, -0.75 N m: motoring in reverse
  EXPECT_TRUE(par[3].stable);  // +8 rad/s, +0.75 N m: motoring
  EXPECT_LT(par[0].omega_e, -20.0);
  EXPECT_GT(par[3].omega_e, 20.0);
}

// 2 shards merged are byte for byte the file of a single run (through the program).
TEST(Sweep, ShardsMergeToTheSingleRun) {
  const auto d = temp_dir("shards");
  const std::string bin = AFO_SWEEP_BIN;
  const std::string common = " --scenario '" + kBase + "' --speeds -8:8:2 --loads -0.75:0.75:2 --duration 1.5 --settle 1 --no-plot";
  auto run = [&](const std::string& args) { return std::system((bin + args + " > /dev/null 2>&1").c_str()); };
  ASSERT_EQ(run(common + " --out " + (d / "all.csv").string()), 0);
  ASSERT_EQ(run(common + " --jobs 1 --shard 0/2 --out " + (d / "s0.csv").string()), 0);
  ASSERT_EQ(run(common + " --jobs 1 --shard 1/2 --out " + (d / "s1.csv").string()), 0);
  // shard files in either order
  ASSERT_EQ(run(" merge --no-plot " + (d / "merged.csv").string() + " " + (d / "s1.csv").string() + " " + (d / "s0.csv").string()), 0);
  const std::string all = slurp((d / "all.csv").string());
  EXPECT_FALSE(all.empty());
  EXPECT_EQ(slurp((d / "merged.csv").string()), all);
  // shard 0 holds cases 0 and 2
  const std::string s0 = slurp((d / "s0.csv").string());
  EXPECT_NE(s0.find("\n0,"), std::string::npos);
  EXPECT_NE(s0.find("\n2,"), std::string::npos);
  EXPECT_EQ(s0.find("\n1,"), std::string::npos);
  // the library merge says the same; a missing shard and a duplicate are errors
  EXPECT_EQ(afo::sweep::merge_csv({(d / "s0.csv").string(), (d / "s1.csv").string()}), all);
  EXPECT_THROW(afo::sweep::merge_csv({(d / "s0.csv").string()}), std::runtime_error);
  EXPECT_THROW(afo::sweep::merge_csv({(d / "s0.csv").string(), (d / "s0.csv").string()}), std::runtime_error);
  EXPECT_NE(run(" merge --no-plot " + (d / "bad.csv").string() + " " + (d / "s0.csv").string()), 0);
  // a shard of a different grid is rejected
  ASSERT_EQ(run(" --scenario '" + kBase + "' --speeds -8:8:2 --loads -0.75:0.75:2 --duration 1.6 --settle 1 --no-plot --shard 1/2 --out " +
                (d / "other.csv").string()), 0);
  EXPECT_THROW(afo::sweep::merge_csv({(d / "s0.csv").string(), (d / "other.csv").string()}), std::runtime_error);
  std::filesystem::remove_all(d);
}

TEST(Sweep, BadArgumentsExit2) {
  const std::string bin = AFO_SWEEP_BIN;
  auto code = [&](const std::string& args) {
    const int s = std::system((bin + args + " > /dev/null 2>&1").c_str());
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  };
  EXPECT_EQ(code(" --scenario '" + kBase + "' --speeds 1:2 --loads 0"), 2);
  EXPECT_EQ(code(" --scenario '" + kBase + "' --speeds 1 --loads 0 --shard 2/2"), 2);
  EXPECT_EQ(code(" --scenario /nonexistent.toml --speeds 1 --loads 0"), 2);
  EXPECT_EQ(code(" --scenario '" + kBase + "' --speeds 1 --loads 0 --gain-design foo"), 2);
}

// --- Regeneration must-show with the product design (stabilised gain + low-speed speed loop), both variants ---

namespace {
// gain_design < 0: the scenario's own (the product's stabilised gain); else the est::research::ObserverGainDesign
// to run with. The regeneration scenarios trace at full rate ([log] decimation = 1).
afo::host::Trace run_scenario(const std::string& name, int gain_design = -1) {
  const auto d = temp_dir(name);
  const std::string path = (d / (name + ".csv")).string();
  {
    afo::host::Scenario s = afo::host::load_scenario(kSrc + "/scenarios/" + name + ".toml");
    if (gain_design >= 0) s.research.gain_design = static_cast<int16_t>(gain_design);
    afo::host::TraceWriter tw(path, afo::host::trace_columns());
    afo::host::HilSimulation sim(s);
    sim.run(&tw);
    tw.close();
  }
  afo::host::Trace t = afo::host::read_trace(path);
  std::filesystem::remove_all(d);
  return t;
}
}  // namespace

// +8 rad/s with -0.75 N m and +15 rad/s with -1.5 N m (generating, inside the regenerating band of
// the paper's design): |omega_hat - omega_m| <= 0.5 and |mean omega_m - ref| <= 0.5 from 1 s on
// (10 ms means of the full-rate trace), no trip; both variants.
class RegenMustShow : public ::testing::TestWithParam<const char*> {};
TEST_P(RegenMustShow, ProductDesign) {
  const afo::host::Trace raw = run_scenario(GetParam());
  ASSERT_GT(raw.col("t").size(), 50000u) << "the must-show needs the full-rate trace";
  const afo::host::Trace c = afo::host::smooth_trace(raw, 0.01);
  const double err = afo::host::window_stat(c, 1.0, 5.4, afo::host::WindowExpr::abs_err_hat, afo::host::WindowOp::max);
  const afo::host::SegmentStats seg = afo::host::segment_stats(c, 1.0);
  std::printf("%s: max |omega_hat - omega_m| from 1 s: %.4f rad/s, |mean omega_m - ref|: %.4f rad/s\n", GetParam(), err,
              seg.worst_track);
  EXPECT_LE(err, 0.5);
  ASSERT_EQ(seg.segments, 1);
  EXPECT_LE(seg.worst_track, 0.5);
  EXPECT_LT(afo::host::first_fault_time(raw), 0.0);
}
INSTANTIATE_TEST_SUITE_P(Scenarios, RegenMustShow,
                         ::testing::Values("regen_8rads_50pct_ideal", "regen_8rads_50pct", "regen_15rads_rated_ideal",
                                           "regen_15rads_rated"));

// +30 -> -30 rad/s over 6 s with rated active load: no trip, time with |omega_hat - omega_m| > 2
// rad/s under 0.5 s, both variants.
class SlowReversal : public ::testing::TestWithParam<const char*> {};
TEST_P(SlowReversal, MustShow) {
  const afo::host::Trace raw = run_scenario(GetParam());
  const afo::host::Trace c = afo::host::smooth_trace(raw, 0.01);
  const double above = afo::host::time_above(c, 1.0, 8.0, 2.0);
  const double err = afo::host::window_stat(c, 1.0, 8.0, afo::host::WindowExpr::abs_err_hat, afo::host::WindowOp::max);
  const double track = afo::host::window_stat(c, 1.0, 8.0, afo::host::WindowExpr::abs_track, afo::host::WindowOp::max);
  std::printf("%s: time above 2 rad/s %.4f s, max |omega_hat - omega_m| %.4f, max |omega_m - ref| %.4f rad/s\n", GetParam(),
              above, err, track);
  EXPECT_LT(afo::host::first_fault_time(raw), 0.0);
  EXPECT_LT(above, 0.5);
  EXPECT_LT(track, 2.0);  // no loss of control: the speed follows the ramp within 2 rad/s
  // the run really passes through zero stator frequency in generation (speed below -9.7 rad/s)
  const auto& wm = raw.col("omega_m");
  EXPECT_LT(*std::min_element(wm.begin(), wm.end()), -25.0);
}
INSTANTIATE_TEST_SUITE_P(Variants, SlowReversal, ::testing::Values("slow_reversal_rated_ideal", "slow_reversal_rated"));

// The published design (research::kGainPublished)
// still meets the ideal 8 rad/s case; its other outcomes are reported in docs/sweep.md.
TEST(RegenPublishedDesign, Regen8rads50pctIdeal) {
  const afo::host::Trace raw = run_scenario("regen_8rads_50pct_ideal", 3);
  const afo::host::Trace c = afo::host::smooth_trace(raw, 0.01);
  const double err = afo::host::window_stat(c, 1.0, 5.4, afo::host::WindowExpr::abs_err_hat, afo::host::WindowOp::max);
  std::printf("regen_8rads_50pct_ideal (published): max |omega_hat - omega_m| from 1 s: %.4f rad/s\n", err);
  EXPECT_LE(err, 0.5);
  EXPECT_LT(afo::host::first_fault_time(raw), 0.0);
}
