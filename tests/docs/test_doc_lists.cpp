// The lists of the docs against the code: every program of tools/ and afodrive-design has a
// section in docs/tools.md (and every program section there exists); the trace columns of
// docs/trace-columns.md (its table headed "# | column | ...") are trace_columns(), in order.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <set>
#include <sstream>

#include "../common/source_path.h"
#include "doc_tables.h"
#include "hal_host/trace.h"

namespace {

namespace fs = std::filesystem;
using afo::docs_test::backticked;
using afo::docs_test::read_text;
using afo::docs_test::split_row;
using afo::test::source_path;

// The programs: the executables that tools/ and estimator/design add, and the scripts of tools/.
std::set<std::string> programs() {
  std::set<std::string> out;
  std::vector<fs::path> lists = {source_path("estimator/design/CMakeLists.txt")};
  for (const auto& e : fs::recursive_directory_iterator(source_path("tools"))) {
    if (e.path().filename() == "CMakeLists.txt") lists.push_back(e.path());
    if (e.path().extension() == ".py") out.insert(e.path().filename().string());
  }
  for (const fs::path& p : lists) {
    // add_executable(NAME ...); no std::regex (GCC 12's <regex> trips -Wmaybe-uninitialized
    // under the sanitizer build).
    const std::string text = read_text(p.string());
    const std::string call = "add_executable(";
    for (size_t at = text.find(call); at != std::string::npos; at = text.find(call, at + 1)) {
      size_t i = at + call.size();
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      std::string name;
      while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_' || text[i] == '-')) name += text[i++];
      if (!name.empty()) out.insert(name);
    }
  }
  return out;
}

// The programs docs/tools.md has a section for: the backticked names in its headings.
std::map<std::string, int> documented_programs() {
  std::map<std::string, int> out;
  std::istringstream in(read_text(source_path("docs/tools.md")));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("#", 0) != 0) continue;
    for (const std::string& t : backticked(line)) {
      const std::string name = t.substr(0, t.find(' '));
      if (name.rfind("afodrive-", 0) == 0 || name.rfind("afo_", 0) == 0 || name.rfind("afo-", 0) == 0 ||
          (name.size() > 3 && name.compare(name.size() - 3, 3, ".py") == 0))
        out.emplace(name, n);
    }
  }
  return out;
}

TEST(ToolsDoc, EveryProgramHasASectionAndEverySectionAProgram) {
  const std::set<std::string> progs = programs();
  const auto docs = documented_programs();
  ASSERT_GE(progs.size(), 6u) << "the program list of tools/ was not found";
  for (const std::string& p : progs)
    EXPECT_TRUE(docs.count(p)) << "docs/tools.md has no section (a heading naming `" << p << "`) for the program " << p;
  for (const auto& [name, line] : docs) {
    // Programs outside tools/ that docs/tools.md documents as well (the plant and PIL benches).
    if (name == "afo_bench_plant" || name == "afo-pil-bench" || name == "plot_design.py" || name == "plot_stability_map.py")
      continue;
    EXPECT_TRUE(progs.count(name)) << "docs/tools.md:" << line << ": `" << name << "` is not a program of tools/";
  }
}

TEST(TraceColumnsDoc, TheTableListsEveryColumnInOrder) {
  std::istringstream in(read_text(source_path("docs/trace-columns.md")));
  std::string line, prev;
  std::vector<std::string> header;
  int column_cell = -1;
  std::vector<std::string> documented;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split_row(line);
    if (cells.empty()) {
      column_cell = -1;
    } else if (line.find("|---") != std::string::npos) {
      // The column table: its first header cell is "#" (the band table also has a "column").
      const std::vector<std::string> h = split_row(prev);
      column_cell = -1;
      for (size_t i = 0; i < h.size() && !h.empty() && h[0] == "#"; ++i)
        if (h[i] == "column") column_cell = static_cast<int>(i);
    } else if (column_cell >= 0 && static_cast<int>(cells.size()) > column_cell) {
      for (const std::string& t : backticked(cells[static_cast<size_t>(column_cell)])) documented.push_back(t);
    }
    prev = line;
  }
  EXPECT_EQ(documented, afo::host::trace_columns())
      << "docs/trace-columns.md: the `column` cells of its tables must name every column of trace_columns() "
         "(hal/host/src/trace.cpp), in order";
}

}  // namespace
