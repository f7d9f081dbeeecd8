// Trace files (hal_host/trace.h, docs/trace-columns.md): plain and gzip-compressed CSV hold the same
// values, the compressed file is smaller, a damaged one is rejected with file and line; the
// regression-trace columns; afodrive-trace pack and compare on both formats.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "../common/run_command.h"
#include "../common/scratch_dir.h"
#include "config/config_error.h"
#include "hal_host/trace.h"
#include "hal_host/trace_compare.h"

using afo::host::Trace;

namespace {

std::string scratch(const std::string& name) { return afo::test::scratch_file("afo_test_trace_", name); }

// A trace with every column of trace_columns(): 2000 rows of smooth signals and some exact values
// (0, -0, whole numbers, 7 and 9 significant digits).
std::string write_sample(const std::string& path, int precision = 9) {
  const auto& cols = afo::host::trace_columns();
  afo::host::TraceWriter w(path, cols, precision);
  std::vector<double> row(cols.size());
  for (int i = 0; i < 2000; ++i) {
    for (size_t k = 0; k < cols.size(); ++k)
      row[k] = k == 0 ? i * 1e-3 : std::sin(0.01 * i * static_cast<double>(k + 1)) * std::pow(10.0, static_cast<double>(k % 5) - 2.0);
    row[18] = i > 1500 ? 7.0 : 0.0;  // fault
    row[1] = i % 3 == 0 ? -0.0 : 1.234567;
    w.row(row);
  }
  w.close();
  return path;
}

void expect_same(const Trace& a, const Trace& b) {
  ASSERT_EQ(a.names, b.names);
  for (const std::string& n : a.names) {
    const auto& x = a.col(n);
    const auto& y = b.col(n);
    ASSERT_EQ(x.size(), y.size()) << n;
    for (size_t i = 0; i < x.size(); ++i) {
      ASSERT_EQ(std::memcmp(&x[i], &y[i], sizeof(double)), 0) << n << " row " << i << ": " << x[i] << " vs " << y[i];
    }
  }
}

TEST(TraceFormat, CompressedAndPlainHoldTheSameValues) {
  const Trace plain = afo::host::read_trace(write_sample(scratch("sample.csv")));
  const Trace packed = afo::host::read_trace(write_sample(scratch("sample.csv.gz")));
  expect_same(plain, packed);
  EXPECT_EQ(plain.rows(), 2000u);
  // The compressed file starts with the gzip magic bytes and is several times smaller.
  const std::string gz = afo::test::read_file(scratch("sample.csv.gz"));
  const std::string csv = afo::test::read_file(scratch("sample.csv"));
  ASSERT_GE(gz.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);
  EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8b);
  EXPECT_EQ(csv.compare(0, 2, "t,"), 0);
  EXPECT_LT(gz.size() * 2, csv.size());
}

// write_trace of a trace read back keeps the text of every value written with up to 9 digits:
// a plain 7-digit trace (afodrive-hil --fixed-columns) re-written compressed decompresses to the
// same bytes for the columns kept.
TEST(TraceFormat, RewritingKeepsTheTextOfEachValue) {
  const std::string src = write_sample(scratch("seven.csv"), 7);
  const Trace t = afo::host::read_trace(src);
  const std::vector<std::string> all = afo::host::trace_columns();
  afo::host::write_trace(t, all, scratch("seven_again.csv"));
  EXPECT_EQ(afo::test::read_file(scratch("seven_again.csv")), afo::test::read_file(src));
  afo::host::write_trace(t, all, scratch("seven_again.csv.gz"));
  ASSERT_EQ(afo::test::run_command("gzip -dc '" + scratch("seven_again.csv.gz") + "' > '" + scratch("seven_unpacked.csv") + "'"), 0);
  EXPECT_EQ(afo::test::read_file(scratch("seven_unpacked.csv")), afo::test::read_file(src));
}

// A truncated or corrupted compressed trace is an error naming the file and a line, not a
// silently shorter or different trace: the gzip trailer's CRC is checked at the end, so even
// damage that still decodes to numbers is caught.
TEST(TraceFormat, DamagedCompressedTraceIsRejected) {
  const std::string good = afo::test::read_file(write_sample(scratch("whole.csv.gz")));
  std::ofstream(scratch("truncated.csv.gz"), std::ios::binary) << good.substr(0, good.size() / 2);
  std::string crc = good;
  crc[crc.size() - 8] = static_cast<char>(crc[crc.size() - 8] ^ 0x01);  // CRC-32 of the trailer
  std::ofstream(scratch("crc.csv.gz"), std::ios::binary) << crc;
  std::string middle = good;
  for (size_t i = good.size() / 3; i < good.size() / 3 + 64; ++i) middle[i] = static_cast<char>(middle[i] ^ 0x5a);
  std::ofstream(scratch("middle.csv.gz"), std::ios::binary) << middle;
  struct Case {
    const char* name;
    const char* reason;  // part of the message, "" for any
  };
  for (const Case c : {Case{"truncated.csv.gz", "damaged compressed trace"}, Case{"crc.csv.gz", "damaged compressed trace"},
                       Case{"middle.csv.gz", ""}}) {
    try {
      afo::host::read_trace(scratch(c.name));
      ADD_FAILURE() << c.name << " accepted";
    } catch (const afo::cfg::ConfigError& e) {
      EXPECT_EQ(e.file(), scratch(c.name));
      EXPECT_GT(e.line(), 1) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.reason), std::string::npos) << e.what();
    }
  }
  // A cell that is not a number is reported as in a plain trace.
  ASSERT_EQ(afo::test::run_command("printf 't,omega_m\\n0,1\\n0.001,x\\n' | gzip > '" + scratch("nan.csv.gz") + "'"), 0);
  try {
    afo::host::read_trace(scratch("nan.csv.gz"));
    ADD_FAILURE() << "accepted";
  } catch (const afo::cfg::ConfigError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "omega_m");
  }
}

// The regression columns: t, every band's column, and the plots' context columns, in
// trace_columns() order.
TEST(TraceFormat, RegressionColumnsCoverEveryBand) {
  const std::vector<std::string> cols = afo::host::regression_trace_columns();
  EXPECT_EQ(cols, (std::vector<std::string>{"t", "omega_ref", "omega_m", "omega_hat", "torque_e", "torque_load", "i_sd", "i_sq",
                                            "psi_r_hat", "rs_true", "rs_hat", "vdc", "fault"}));
  for (const auto& b : afo::host::default_compare_options().bands)
    EXPECT_NE(std::find(cols.begin(), cols.end(), b.column), cols.end()) << b.column;
}

// afodrive-trace pack writes the regression columns; compare reads plain and compressed traces
// alike: a trace agrees with its packed self (both ways), a changed signal is reported (exit 1),
// a damaged file is bad input (exit 2).
TEST(TraceTool, PackAndCompareOnBothFormats) {
  const std::string bin = AFO_TRACE_BIN;
  const std::string plain = write_sample(scratch("tool.csv"));
  ASSERT_EQ(afo::test::run_command(bin + " pack '" + plain + "' '" + scratch("tool.csv.gz") + "' > /dev/null"), 0);
  const Trace packed = afo::host::read_trace(scratch("tool.csv.gz"));
  EXPECT_EQ(packed.names, afo::host::regression_trace_columns());
  EXPECT_EQ(packed.rows(), 2000u);
  EXPECT_EQ(afo::test::run_command(bin + " compare '" + scratch("tool.csv.gz") + "' '" + plain + "' > /dev/null"), 0);
  EXPECT_EQ(afo::test::run_command(bin + " compare '" + plain + "' '" + scratch("tool.csv.gz") + "' > /dev/null"), 0);
  // omega_m 0.1 rad/s off from row 1000: outside its band (0.02 + 0.2 %).
  Trace changed = afo::host::read_trace(plain);
  for (size_t i = 1000; i < changed.rows(); ++i) changed.cols["omega_m"][i] += 0.1;
  afo::host::write_trace(changed, afo::host::regression_trace_columns(), scratch("changed.csv.gz"));
  const std::string log = scratch("compare.txt");
  EXPECT_EQ(afo::test::run_command(bin + " compare '" + scratch("tool.csv.gz") + "' '" + scratch("changed.csv.gz") + "' > '" + log + "'"), 1);
  EXPECT_NE(afo::test::read_file(log).find("'omega_m'"), std::string::npos) << afo::test::read_file(log);
  // Bad input: a missing regression column for pack, a damaged file for compare.
  {
    afo::host::TraceWriter w(scratch("short.csv"), {"t", "omega_m"});
    w.row({0.0, 1.0});
    w.close();
  }
  EXPECT_EQ(afo::test::run_command(bin + " pack '" + scratch("short.csv") + "' '" + scratch("short.csv.gz") + "' 2> '" + log + "'"), 2);
  EXPECT_NE(afo::test::read_file(log).find(scratch("short.csv") + ":1: key 'omega_ref': missing column"), std::string::npos)
      << afo::test::read_file(log);
  const std::string gz = afo::test::read_file(scratch("tool.csv.gz"));
  std::ofstream(scratch("cut.csv.gz"), std::ios::binary) << gz.substr(0, gz.size() / 2);
  EXPECT_EQ(afo::test::run_command(bin + " compare '" + scratch("cut.csv.gz") + "' '" + plain + "' 2> '" + log + "'"), 2);
  EXPECT_NE(afo::test::read_file(log).find(scratch("cut.csv.gz") + ":"), std::string::npos) << afo::test::read_file(log);
}

}  // namespace
