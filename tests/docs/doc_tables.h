#pragma once
// The key tables of the docs, read as data: in a table whose first header cell is "key", a row
// whose first cell is one backticked key (`table.key`, `load[].torque`) documents that key; the
// header names the other cells ("default", "unit", "range", ...). docs/file-formats.md states
// this convention.
#include <map>
#include <string>
#include <vector>

namespace afo::docs_test {

struct DocRow {
  std::string key;                            // "inverter.dc_link.capacitance", "load[].torque"
  std::map<std::string, std::string> cells;   // header (lower case, first word) -> cell text
  int line = 0;                               // in the markdown file
};

// The cells of one markdown table row; a '|' inside backticks is text.
std::vector<std::string> split_row(const std::string& line);
// The key rows of the section whose "## " heading starts with `heading` (up to the next "## ").
// A key row in a table without a "default" column is an error (std::runtime_error).
std::vector<DocRow> key_rows(const std::string& markdown, const std::string& heading);
// The backticked tokens of a cell, in order.
std::vector<std::string> backticked(const std::string& cell);
// The whole file (std::runtime_error if it cannot be read).
std::string read_text(const std::string& path);

}  // namespace afo::docs_test
