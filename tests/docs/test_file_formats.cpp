// docs/file-formats.md against the readers. The key tables of the doc are data (doc_tables.h):
//  - every key a reader asks for, over every input file of the repository and the variants in
//    tests/docs/variants, is documented in its format's section, and every documented key is
//    asked for by its reader (so it is accepted: the readers reject keys they did not read);
//  - every documented literal default is the code's: a file with the key set to it reads the
//    same as the file without the key, and a file with another value reads differently (so the
//    comparison sees the key at all);
//  - the configuration table lists every field of firmware/config_fields.h with its unit, its
//    range and the product configuration's value on the paper motor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "../common/scratch_dir.h"
#include "../common/source_path.h"
#include "config/config_error.h"
#include "config/toml_reader.h"
#include "doc_tables.h"
#include "fingerprint.h"
#include "firmware/config_fields.h"
#include "hal_host/drive_config_io.h"

namespace {

namespace fs = std::filesystem;
using afo::docs_test::DocRow;
using afo::test::source_path;

enum class Format { motor, scenario, design, configuration };
const Format kFormats[] = {Format::motor, Format::scenario, Format::design, Format::configuration};

const char* heading(Format f) {
  switch (f) {
    case Format::motor: return "1. Motor file";
    case Format::scenario: return "2. Scenario file";
    case Format::design: return "3. Design file";
    case Format::configuration: return "4. Configuration file";
  }
  return "";
}

const std::string& doc() {
  static const std::string text = afo::docs_test::read_text(source_path("docs/file-formats.md"));
  return text;
}

std::vector<DocRow> rows(Format f) { return afo::docs_test::key_rows(doc(), heading(f)); }

bool is_design_table_key(const std::string& key) {
  const std::string table = key.substr(0, key.find('.'));
  return afo::host::is_design_table(table.c_str());
}

// The documented keys of a format. A scenario's [control], [estimator] and [protection] tables
// take the configuration fields of section 4 (and section 2 lists the scenario-only keys).
std::map<std::string, DocRow> documented(Format f) {
  std::map<std::string, DocRow> out;
  for (const DocRow& r : rows(f)) {
    EXPECT_FALSE(out.count(r.key)) << "docs/file-formats.md:" << r.line << ": `" << r.key << "` documented twice";
    out[r.key] = r;
  }
  if (f == Format::scenario)
    for (const DocRow& r : rows(Format::configuration))
      if (is_design_table_key(r.key)) {
        EXPECT_FALSE(out.count(r.key)) << "docs/file-formats.md:" << r.line << ": `" << r.key
                                       << "` in both the scenario and the configuration tables";
        out[r.key] = r;
      }
  return out;
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(source_path(dir)))
    if (e.path().extension() == ".toml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// ---- files as TOML tables ---------------------------------------------------------------------

// The keys that hold a path relative to their file.
const char* const kPathKeys[][2] = {{"scenario", "motor"}, {"scenario", "drive_config"}, {"design", "motor"}};

// A file of the corpus as a table whose paths are absolute, so that it can be written anywhere.
toml::table parse_absolute(const std::string& path) {
  toml::table t = toml::parse_file(path);
  for (const auto& pk : kPathKeys)
    if (auto* sub = t[pk[0]].as_table())
      if (auto v = (*sub)[pk[1]].value<std::string>()) sub->insert_or_assign(pk[1], afo::cfg::resolve_relative(path, *v));
  return t;
}

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::string cur;
  for (char ch : key) {
    if (ch == '.') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  parts.push_back(cur);
  return parts;
}

// The table that holds the key's last part: element `element` of each "name[]" part, created
// (empty) where `create` and missing; nullptr if absent.
toml::table* parent_of(toml::table& root, const std::string& key, int element, bool create) {
  const std::vector<std::string> parts = split_key(key);
  toml::table* t = &root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    std::string name = parts[i];
    const bool array = name.size() > 2 && name.compare(name.size() - 2, 2, "[]") == 0;
    if (array) {
      name.resize(name.size() - 2);
      toml::array* a = (*t)[name].as_array();
      if (!a || element < 0 || static_cast<size_t>(element) >= a->size()) return nullptr;
      t = (*a)[static_cast<size_t>(element)].as_table();
      if (!t) return nullptr;
    } else {
      toml::table* sub = (*t)[name].as_table();
      if (!sub) {
        if (!create || (*t).contains(name)) return nullptr;
        t->insert(name, toml::table{});
        sub = (*t)[name].as_table();
      }
      t = sub;
    }
  }
  return t;
}

// How many elements the key's array of tables has in `root` (1 for a key outside arrays).
int elements(toml::table& root, const std::string& key) {
  const size_t p = key.find("[]");
  if (p == std::string::npos) return 1;
  toml::table copy = root;
  const std::vector<std::string> parts = split_key(key.substr(0, p));
  toml::table* t = &copy;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    t = (*t)[parts[i]].as_table();
    if (!t) return 0;
  }
  const toml::array* a = (*t)[parts.back()].as_array();
  return a ? static_cast<int>(a->size()) : 0;
}

// A TOML value from its text ("537", "\"exact\"", "[0, 0, 0]", "true").
std::optional<toml::table> value_table(const std::string& literal) {
  try {
    return toml::parse("v = " + literal);
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

std::string write_scratch(const toml::table& t, Format f) {
  static int n = 0;
  const char* suffix = f == Format::motor ? ".motor.toml" : f == Format::configuration ? ".config.toml" : ".toml";
  const std::string path = afo::test::scratch_file("docs_test", "f" + std::to_string(++n) + suffix);
  std::ofstream out(path);
  out << toml::toml_formatter(t) << "\n";
  return path;
}

// ---- reading -----------------------------------------------------------------------------------

// The product configuration of a scenario on the paper motor with the default power stage.
const afo::fw::DriveConfig& paper_drive_config() {
  static const afo::fw::DriveConfig c = [] {
    toml::table t;
    t.insert("scenario", toml::table{{"name", "docs"}, {"motor", source_path("motors/paper_250w.toml")}, {"duration", 0.1}});
    return afo::host::load_scenario(write_scratch(t, Format::scenario)).drive;
  }();
  return c;
}

// What a file of the format reads as (fingerprint.h); throws ConfigError.
std::string read_as(Format f, const std::string& path) {
  switch (f) {
    case Format::motor: return afo::docs_test::fingerprint(afo::cfg::load_motor_file(path));
    case Format::scenario: return afo::docs_test::fingerprint(afo::host::load_scenario(path));
    case Format::design: return afo::docs_test::fingerprint(afo::design::load_design_file(path));
    case Format::configuration: {
      afo::fw::DriveConfig c = paper_drive_config();
      afo::host::apply_drive_config_file(path, c);
      std::ostringstream s;
      afo::host::write_drive_config(s, c);
      return s.str();
    }
  }
  return "";
}

std::optional<std::string> try_read(Format f, const toml::table& t, std::string* error = nullptr) {
  try {
    return read_as(f, write_scratch(t, f));
  } catch (const afo::cfg::ConfigError& e) {
    if (error) *error = e.what();
    return std::nullopt;
  }
}

// The minimal files on the paper motor with the default power stage.
toml::table minimal(Format f) {
  toml::table t;
  const std::string motor = source_path("motors/paper_250w.toml");
  if (f == Format::motor) return toml::parse_file(motor);
  if (f == Format::scenario) t.insert("scenario", toml::table{{"name", "docs"}, {"motor", motor}, {"duration", 0.1}});
  if (f == Format::design) t.insert("design", toml::table{{"motor", motor}});
  if (f == Format::configuration) {
    std::ostringstream s;
    afo::host::write_drive_config(s, paper_drive_config());
    t = toml::parse(s.str());
  }
  return t;
}

// The repository's files of a format, and the variants of tests/docs/variants (NAME.FORMAT.toml).
std::vector<std::string> corpus(Format f) {
  std::vector<std::string> out;
  if (f == Format::motor) out = files_in("motors");
  if (f == Format::scenario) out = files_in("scenarios");
  // designs/ holds design files and the configuration files designed from them.
  for (const std::string& p : files_in("designs"))
    if (toml::parse_file(p).contains("design") == (f == Format::design) && (f == Format::design || f == Format::configuration))
      out.push_back(p);
  const char* tag = f == Format::motor ? ".motor.toml" : f == Format::scenario ? ".scenario.toml"
                    : f == Format::design ? ".design.toml" : ".config.toml";
  for (const std::string& v : files_in("tests/docs/variants"))
    if (v.size() > std::strlen(tag) && v.compare(v.size() - std::strlen(tag), std::strlen(tag), tag) == 0) out.push_back(v);
  return out;
}

Format format_of_logged(const std::string& file, Format top, const std::string& top_file) {
  if (file == top_file) return top;
  auto ends = [&](const char* s) {
    const size_t n = std::strlen(s);
    return file.size() >= n && file.compare(file.size() - n, n, s) == 0;
  };
  if (ends(".config.toml") || ends("_config.toml")) return Format::configuration;
  if (ends(".motor.toml") || file.find("/motors/") != std::string::npos) return Format::motor;
  ADD_FAILURE() << "a reader read " << file << ": not a file of a known format";
  return top;
}

// Keys of `asked` that are tables or arrays of tables of documented keys.
bool is_table_of(const std::string& k, const std::map<std::string, DocRow>& docs) {
  for (const auto& [d, row] : docs)
    if (d.rfind(k + ".", 0) == 0 || d.rfind(k + "[].", 0) == 0) return true;
  return false;
}

// Every key each reader asks for, over the corpus (and the minimal files), by format.
std::map<Format, std::set<std::string>> asked_keys() {
  std::map<Format, std::set<std::string>> out;
  for (Format f : kFormats) {
    std::vector<std::string> files = corpus(f);
    files.push_back(write_scratch(minimal(f), f));
    for (const std::string& file : files) {
      afo::cfg::KeyLog log;
      try {
        read_as(f, file);
      } catch (const afo::cfg::ConfigError& e) {
        // Variants may be rejected on purpose after their keys were read; the keys still count.
        if (file.find("tests/docs/variants") == std::string::npos) ADD_FAILURE() << "corpus file rejected: " << e.what();
      }
      for (const auto& [logged, keys] : log.keys()) {
        const Format lf = format_of_logged(logged, f, file);
        out[lf].insert(keys.begin(), keys.end());
      }
    }
  }
  return out;
}

TEST(FileFormatsDoc, EveryKeyAReaderAsksForIsDocumentedAndEveryDocumentedKeyIsRead) {
  const auto asked = asked_keys();
  for (Format f : kFormats) {
    const auto docs = documented(f);
    const std::set<std::string>& keys = asked.at(f);
    for (const std::string& k : keys)
      if (!docs.count(k) && !is_table_of(k, docs))
        ADD_FAILURE() << "the " << heading(f) << " reader reads `" << k
                      << "`, which docs/file-formats.md section \"" << heading(f) << "\" does not document";
    for (const auto& [k, row] : docs)
      if (!keys.count(k))
        ADD_FAILURE() << "docs/file-formats.md:" << row.line << ": `" << k << "` is documented for the "
                      << heading(f) << ", but its reader never reads it (over every file of the corpus, "
                      << "tests/docs/variants included): not a key of this format";
  }
}

// ---- defaults ----------------------------------------------------------------------------------

struct Default {
  enum Kind { none, literal, paper_motor, same_as_key } kind = none;
  std::string text;  // the literal, or the key whose value it is
};

// The default a row documents: "required" / "none ..." / "-": no value when absent; a cell with
// "paper motor: `X`": X on the paper motor with the default power stage; a first backticked token
// that is a documented key of the same format: that key's value; else the first backticked token,
// a TOML literal.
Default documented_default(const DocRow& r, const std::map<std::string, DocRow>& docs) {
  const std::string& cell = r.cells.at("default");
  Default d;
  if (cell.rfind("required", 0) == 0 || cell.rfind("none", 0) == 0 || cell == "-") return d;
  const size_t pm = cell.find("paper motor: `");
  if (pm != std::string::npos) {
    const size_t a = pm + std::strlen("paper motor: `"), b = cell.find('`', a);
    d.kind = Default::paper_motor;
    d.text = cell.substr(a, b - a);
    return d;
  }
  const auto ticks = afo::docs_test::backticked(cell);
  if (ticks.empty()) {
    ADD_FAILURE() << "docs/file-formats.md:" << r.line << ": `" << r.key << "`: default '" << cell
                  << "' is neither required, none, a value in backticks nor a rule with its paper-motor value";
    return d;
  }
  d.text = ticks[0];
  d.kind = docs.count(d.text) ? Default::same_as_key : Default::literal;
  return d;
}

std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  while (true) {
    const bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "";
    if (la != lb || ga != gb) return "'" + (ga ? la : std::string("(end)")) + "' becomes '" + (gb ? lb : std::string("(end)")) + "'";
  }
}

// Other values for a key whose default is `v`: numbers scaled and shifted, booleans flipped,
// strings from the row's backticked string literals, arrays scaled.
std::vector<toml::table> other_values(const toml::table& v, const DocRow& r) {
  std::vector<std::string> lits;
  const toml::node& n = *v.get("v");
  if (auto b = n.value_exact<bool>()) lits.push_back(*b ? "false" : "true");
  if (auto i = n.value_exact<int64_t>())
    for (int64_t x : {*i + 1, *i - 1, *i * 2, *i + 7}) lits.push_back(std::to_string(x));
  if (auto x = n.value<double>(); x && !n.is_boolean()) {
    // Also small steps: a number whose range is narrow near its default (a dead time of 0 s).
    for (double y : {*x * 1.25 + 0.125, *x * 0.8, *x + 1.0, 0.5, *x * 0.5 + 1e-3, *x * 1.01 + 1e-6}) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.9g", y);
      std::string s = buf;
      if (s.find_first_of(".en") == std::string::npos) s += ".0";
      lits.push_back(s);
    }
  } else if (n.is_string()) {
    for (const auto& [name, cell] : r.cells)
      for (const std::string& t : afo::docs_test::backticked(cell))
        if (t.size() > 1 && t.front() == '"' && t != *n.value<std::string>() && "\"" + *n.value<std::string>() + "\"" != t)
          lits.push_back(t);
    lits.push_back("\"docs test\"");
  } else if (const toml::array* a = n.as_array()) {
    std::string s = "[";
    for (size_t k = 0; k < a->size(); ++k) s += (k ? ", " : "") + std::to_string((*a)[k].value<double>().value_or(0) * 1.25 + 0.5);
    lits.push_back(s + "]");
    lits.push_back(a->empty() ? "[1.0]" : "[" + std::to_string((*a)[0].value<double>().value_or(0) * 1.5 + 1.0) + "]");
  }
  std::vector<toml::table> out;
  for (const std::string& l : lits)
    if (auto t = value_table(l)) out.push_back(*t);
  return out;
}

// A file where the key can be set: (table, element). Corpus files whose key's table exists first,
// then the same with the table created empty; for a paper-motor default only the minimal file.
struct Candidate {
  toml::table file;
  int element;
  std::string name;
};
std::vector<Candidate> candidates(Format f, const std::string& key, bool paper_only) {
  std::vector<Candidate> out;
  std::vector<std::pair<std::string, toml::table>> files;
  files.emplace_back("the minimal " + std::string(heading(f)), minimal(f));
  if (!paper_only)
    for (const std::string& p : corpus(f)) files.emplace_back(p, parse_absolute(p));
  for (bool create : {false, true})
    for (auto& [name, t] : files) {
      const int n = elements(t, key);
      for (int e = 0; e < std::max(n, 1); ++e) {
        toml::table copy = t;
        const bool exists = parent_of(copy, key, e, false) != nullptr;
        if (exists == create || !parent_of(copy, key, e, create)) continue;
        out.push_back(Candidate{copy, e, name});
      }
    }
  return out;
}

// Checks one documented default; returns an empty string or the failure.
std::string check_default(Format f, const DocRow& r, const Default& d) {
  const std::string last = split_key(r.key).back();
  std::string reasons;
  for (Candidate& c : candidates(f, r.key, d.kind == Default::paper_motor)) {
    toml::table a = c.file;
    parent_of(a, r.key, c.element, true)->erase(last);
    std::optional<toml::table> v;
    if (d.kind == Default::same_as_key) {
      toml::table* src = parent_of(a, d.text, 0, false);
      const toml::node* n = src ? src->get(split_key(d.text).back()) : nullptr;
      if (!n) continue;
      toml::table t;
      t.insert("v", *n);
      v = t;
    } else {
      v = value_table(d.text);
      if (!v) return "default `" + d.text + "` is not a TOML value";
    }
    toml::table b = a;
    parent_of(b, r.key, c.element, true)->insert_or_assign(last, *v->get("v"));
    std::string err_a, err_b;
    const auto fa = try_read(f, a, &err_a);
    const auto fb = try_read(f, b, &err_b);
    if (!fa || !fb) {
      reasons += "\n  " + c.name + ": " + (fa ? err_b : err_a);
      continue;
    }
    if (*fa != *fb)
      return "documented default `" + d.text + "` is not the code's (in " + c.name + ", setting it changes: " +
             first_difference(*fa, *fb) + ")";
    for (const toml::table& other : other_values(*v, r)) {
      toml::table p = a;
      parent_of(p, r.key, c.element, true)->insert_or_assign(last, *other.get("v"));
      const auto fp = try_read(f, p);
      if (fp && *fp != *fa) return "";
    }
    reasons += "\n  " + c.name + ": no other value changes what the file reads as";
  }
  return "no file of the corpus shows the default (set to it, then to other values):" + reasons;
}

TEST(FileFormatsDoc, EveryDocumentedDefaultIsTheCodes) {
  int checked = 0;
  for (Format f : {Format::motor, Format::scenario, Format::design}) {
    const auto docs = documented(f);
    for (const DocRow& r : rows(f)) {
      const Default d = documented_default(r, docs);
      if (d.kind == Default::none) continue;
      const std::string failure = check_default(f, r, d);
      EXPECT_EQ(failure, "") << "docs/file-formats.md:" << r.line << ": `" << r.key << "`: " << failure;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50) << "the doc's default columns are not being read";
}

// ---- the configuration fields ------------------------------------------------------------------

std::string unit_cell(const afo::fw::ConfigField& f) { return f.unit[0] ? std::string("`") + f.unit + "`" : "-"; }

std::string range_cell(const afo::fw::ConfigField& f) {
  char buf[96];
  if (std::strcmp(f.unit, "bool") == 0) return "`true`, `false`";
  if (std::strcmp(f.key, "mode") == 0) return "`\"vf\"`, `\"current\"`, `\"sensored\"`, `\"sensorless\"`";
  if (f.max >= 1e29f) return f.min_exclusive ? "`> 0`" : (f.min == 0.0f ? "`>= 0`" : "`>= " + std::to_string(f.min) + "`");
  std::snprintf(buf, sizeof buf, "`%s%g, %g]`", f.min_exclusive ? "(" : "[", static_cast<double>(f.min), static_cast<double>(f.max));
  return buf;
}

struct ValueText {
  const afo::fw::ConfigField* want;
  std::string text;
  void put(const afo::fw::ConfigField& f, const std::string& s) {
    if (std::strcmp(f.table, want->table) == 0 && std::strcmp(f.key, want->key) == 0) text = s;
  }
  void operator()(const afo::fw::ConfigField& f, float& x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", static_cast<double>(x));
    put(f, buf);
  }
  void operator()(const afo::fw::ConfigField& f, int16_t& x) {
    put(f, std::strcmp(f.key, "mode") == 0 ? std::string("\"") + afo::host::mode_name(x) + "\"" : std::to_string(x));
  }
  void operator()(const afo::fw::ConfigField& f, uint16_t& x) { put(f, std::to_string(x)); }
  void operator()(const afo::fw::ConfigField& f, bool& x) { put(f, x ? "true" : "false"); }
};

struct FieldList {
  std::vector<afo::fw::ConfigField> fields;
  template <typename X>
  void operator()(const afo::fw::ConfigField& f, X&) { fields.push_back(f); }
};

bool same_value(const std::string& doc_value, const std::string& code_value) {
  if (doc_value == code_value) return true;
  char* end = nullptr;
  const double a = std::strtod(doc_value.c_str(), &end);
  if (*end) return false;
  const double b = std::strtod(code_value.c_str(), &end);
  if (*end) return false;
  return std::abs(a - b) <= 1e-5 * std::max(std::abs(a), std::abs(b)) + 1e-30;
}

TEST(FileFormatsDoc, ConfigurationTableIsTheFieldList) {
  afo::fw::DriveConfig c = paper_drive_config();
  FieldList list;
  afo::fw::visit_config_fields(list, c);
  const auto docs = documented(Format::configuration);
  std::set<std::string> listed;
  for (const afo::fw::ConfigField& f : list.fields) {
    const std::string key = std::string(f.table) + "." + f.key;
    listed.insert(key);
    ValueText v{&f, ""};
    afo::fw::visit_config_fields(v, c);
    const std::string expected_row = "| `" + key + "` | " + unit_cell(f) + " | " + range_cell(f) + " | RULE (paper motor: `" +
                                     v.text + "`) |";
    auto it = docs.find(key);
    if (it == docs.end()) {
      ADD_FAILURE() << "docs/file-formats.md section 4 lacks the field `" << key << "`; its row: " << expected_row;
      continue;
    }
    const DocRow& r = it->second;
    EXPECT_EQ(r.cells.count("unit") ? r.cells.at("unit") : "", unit_cell(f)) << "docs/file-formats.md:" << r.line << ": unit of `" << key << "`";
    EXPECT_EQ(r.cells.count("range") ? r.cells.at("range") : "", range_cell(f)) << "docs/file-formats.md:" << r.line << ": range of `" << key << "`";
    const Default d = documented_default(r, docs);
    EXPECT_TRUE(d.kind == Default::paper_motor || d.kind == Default::literal)
        << "docs/file-formats.md:" << r.line << ": `" << key << "` needs its value on the paper motor: " << expected_row;
    EXPECT_TRUE(same_value(d.text, v.text)) << "docs/file-formats.md:" << r.line << ": `" << key << "` is `" << v.text
                                            << "` on the paper motor with the default power stage, the doc says `" << d.text << "`";
  }
  for (const auto& [key, r] : docs)
    EXPECT_TRUE(listed.count(key)) << "docs/file-formats.md:" << r.line << ": `" << key << "` is not a field of firmware/config_fields.h";
}

}  // namespace
