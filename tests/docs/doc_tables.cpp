#include "doc_tables.h"

#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace afo::docs_test {

namespace {
std::string trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}
std::string first_word_lower(const std::string& s) {
  std::string w;
  for (char ch : trim(s)) {
    if (std::isspace(static_cast<unsigned char>(ch)) || ch == '(' || ch == '/') break;
    w += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return w;
}
// table.key, with "[]" after a part for an array of tables: [a-z_][a-z0-9_]*(\[\])? joined by '.'.
// (No std::regex: GCC 12's <regex> trips -Wmaybe-uninitialized under the sanitizer build.)
bool is_key_path(const std::string& k) {
  size_t i = 0;
  while (true) {
    if (i >= k.size() || !(std::islower(static_cast<unsigned char>(k[i])) || k[i] == '_')) return false;
    while (i < k.size() && (std::islower(static_cast<unsigned char>(k[i])) || std::isdigit(static_cast<unsigned char>(k[i])) || k[i] == '_'))
      ++i;
    if (k.compare(i, 2, "[]") == 0) i += 2;
    if (i == k.size()) return true;
    if (k[i] != '.') return false;
    ++i;
  }
}
bool is_rule(const std::string& line) {  // |---|---|
  const std::string t = trim(line);
  return t.size() > 2 && t[0] == '|' && t.find_first_not_of("|-: ") == std::string::npos;
}
}  // namespace

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> split_row(const std::string& line) {
  std::vector<std::string> cells;
  const std::string t = trim(line);
  if (t.empty() || t[0] != '|') return cells;
  std::string cur;
  bool code = false;
  for (size_t i = 1; i < t.size(); ++i) {
    const char ch = t[i];
    if (ch == '`') code = !code;
    if (ch == '|' && !code) {
      cells.push_back(trim(cur));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  return cells;
}

std::vector<std::string> backticked(const std::string& cell) {
  std::vector<std::string> out;
  size_t p = 0;
  while ((p = cell.find('`', p)) != std::string::npos) {
    const size_t q = cell.find('`', p + 1);
    if (q == std::string::npos) break;
    out.push_back(cell.substr(p + 1, q - p - 1));
    p = q + 1;
  }
  return out;
}

std::vector<DocRow> key_rows(const std::string& markdown, const std::string& heading) {
  std::istringstream in(markdown);
  std::string line;
  int n = 0;
  bool inside = false, found = false;
  std::vector<std::string> header;
  std::string prev;
  std::vector<DocRow> rows;
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("## ", 0) == 0) {
      inside = line.rfind("## " + heading, 0) == 0;
      found = found || inside;
      header.clear();
    }
    if (!inside) {
      prev = line;
      continue;
    }
    if (is_rule(line)) {
      header.clear();
      for (const std::string& h : split_row(prev)) header.push_back(first_word_lower(h));
    } else if (trim(line).empty() || trim(line)[0] != '|') {
      header.clear();
    } else if (!header.empty() && header[0] == "key") {
      const std::vector<std::string> cells = split_row(line);
      const std::vector<std::string> first = backticked(cells.empty() ? "" : cells[0]);
      if (first.size() == 1 && cells[0] == "`" + first[0] + "`" && is_key_path(first[0])) {
        DocRow r;
        r.key = first[0];
        r.line = n;
        for (size_t i = 1; i < cells.size() && i < header.size(); ++i) r.cells[header[i]] = cells[i];
        if (!r.cells.count("default"))
          throw std::runtime_error("docs line " + std::to_string(n) + ": key `" + r.key +
                                   "` in a table without a 'default' column");
        rows.push_back(r);
      }
    }
    prev = line;
  }
  if (!found) throw std::runtime_error("docs: no section '## " + heading + "'");
  return rows;
}

}  // namespace afo::docs_test
