// Fig. 11's experiment (zero speed against an active load, the observer's Rs wrong, Rs adaptation
// from 3 s) varied the way a real bench varies it, each variant against Fig. 11's own limits
// (must_show.h; docs/results.md, "Figure 11 variants"): the holding brake released late (0.8 s
// instead of at the end of magnetising), the observer's Rs 20 % low and 30 % high instead of 20 %
// high, half the load (10 % of rated), and, in the realistic variant, six other noise seeds.
// Each variant is the committed scenario file with one line changed, so the rest of the
// experiment is the paper's. CTest runs the variants the drive meets (tests/regression/CMakeLists.txt);
// the observer Rs 0.8 x and 1.3 x and the ideal 10 % load do not meet the limits yet (docs/results.md gives
// their figures): `test_fig11_variants` without a filter runs them all.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "../common/run_command.h"
#include "../common/scratch_dir.h"
#include "../common/source_path.h"
#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"
#include "must_show.h"

using afo::test::source_path;

namespace {

struct Variant {
  std::string label;
  bool ideal;
  std::string from, to;  // the one line of the committed scenario that the variant changes
  std::string name() const { return label + (ideal ? "_ideal" : "_realistic"); }
};

void PrintTo(const Variant& v, std::ostream* os) { *os << v.name(); }

void replace_line(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find("\n" + from + "\n");
  ASSERT_NE(at, std::string::npos) << "line '" << from << "' not in the committed scenario";
  text.replace(at + 1, from.size(), to);
}

class Fig11Variant : public testing::TestWithParam<Variant> {};

TEST_P(Fig11Variant, MeetsFig11Limits) {
  const Variant& v = GetParam();
  const std::string base = "paper_fig11_zero_speed_rs_mismatch";
  std::string text = afo::test::read_file(source_path("scenarios/" + base + (v.ideal ? "_ideal" : "") + ".toml"));
  replace_line(text, "motor = \"../motors/paper_250w.toml\"",
               "motor = \"" + source_path("motors/paper_250w.toml") + "\"");
  replace_line(text, v.from, v.to);
  const std::string path = afo::test::scratch_file("afo_fig11_", v.name() + ".toml");
  std::ofstream(path) << text;

  const afo::host::Scenario sc = afo::host::load_scenario(path);
  const afo::host::Trace run = afo::host::run_scenario_trace(sc);
  bool all = true;
  const std::string report = afo::test::report(afo::test::must_show(base, v.ideal, run), all);
  std::printf("%s (%s -> %s)\n%s", v.name().c_str(), v.from.c_str(), v.to.c_str(), report.c_str());
  RecordProperty("must_show", report);
  EXPECT_TRUE(all) << v.name() << "\n" << report;
}

std::vector<Variant> variants() {
  std::vector<Variant> out;
  for (bool ideal : {true, false}) {
    out.push_back({"brake_0p8s", ideal, "brake_release = 0.4", "brake_release = 0.8"});
    out.push_back({"rs_0p8", ideal, "rs = 1.2", "rs = 0.8"});
    out.push_back({"rs_1p3", ideal, "rs = 1.2", "rs = 1.3"});
    out.push_back({"load_10pct", ideal, "torque = 0.3", "torque = 0.15"});
  }
  for (int seed : {1, 2, 3, 4, 5, 6})
    out.push_back({"seed_" + std::to_string(seed), false, "noise_seed = 11", "noise_seed = " + std::to_string(seed)});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Bench, Fig11Variant, testing::ValuesIn(variants()),
                         [](const testing::TestParamInfo<Variant>& i) { return i.param.name(); });

}  // namespace
