#include "config/toml_reader.h"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace afo::cfg {

namespace {
thread_local KeyLog* active_key_log = nullptr;

int line_of_node(const toml::node* n, int fallback) {
  if (n && n->source().begin.line > 0) return static_cast<int>(n->source().begin.line);
  return fallback;
}
std::string fmt_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

TableView::TableView(TomlReader& doc, const toml::table* table, std::string path, int line)
    : doc_(&doc), table_(table), path_(std::move(path)), line_(line) {}

std::string TableView::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const toml::node* TableView::node(std::string_view key) const {
  KeyLog::record(doc_->file(), key_path(key));
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  if (n) doc_->mark_read(key_path(key));
  return n;
}

bool TableView::has(std::string_view key) const {
  KeyLog::record(doc_->file(), key_path(key));
  return table_ && table_->get(key) != nullptr;
}

int TableView::line_of(std::string_view key) const {
  const toml::node* n = table_ ? table_->get(key) : nullptr;
  return line_of_node(n, line_);
}

void TableView::fail(std::string_view key, const std::string& reason) const {
  throw ConfigError(doc_->file(), line_of(key), key.empty() ? path_ : key_path(key), reason);
}

double TableView::number(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "required number is missing (in table [" + path_ + "])");
  if (auto v = n->value<double>()) {
    if (!std::isfinite(*v)) fail(key, "must be a finite number");
    return *v;
  }
  fail(key, "must be a number");
}

std::optional<double> TableView::optional_number(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return number(key);
}

double TableView::number_or(std::string_view key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

long long TableView::integer(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "required integer is missing (in table [" + path_ + "])");
  if (auto v = n->value_exact<int64_t>()) return *v;
  fail(key, "must be an integer");
}

long long TableView::integer_or(std::string_view key, long long fallback) const {
  return has(key) ? integer(key) : fallback;
}

bool TableView::boolean_or(std::string_view key, bool fallback) const {
  if (!has(key)) return fallback;
  const toml::node* n = node(key);
  if (auto v = n->value_exact<bool>()) return *v;
  fail(key, "must be true or false");
}

std::string TableView::string(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "required string is missing (in table [" + path_ + "])");
  if (auto v = n->value_exact<std::string>()) return *v;
  fail(key, "must be a string");
}

std::string TableView::string_or(std::string_view key, std::string fallback) const {
  return has(key) ? string(key) : fallback;
}

std::vector<double> TableView::number_array(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "required array is missing");
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of numbers");
  std::vector<double> out;
  for (const toml::node& e : *a) {
    auto v = e.value<double>();
    if (!v || !std::isfinite(*v)) fail(key, "every element must be a finite number");
    out.push_back(*v);
  }
  return out;
}

TableView TableView::table(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) fail(key, "required table [" + key_path(key) + "] is missing");
  const toml::table* t = n->as_table();
  if (!t) fail(key, "must be a table");
  return TableView(*doc_, t, key_path(key), line_of_node(n, line_));
}

std::optional<TableView> TableView::optional_table(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return table(key);
}

std::vector<TableView> TableView::array_of_tables(std::string_view key) const {
  std::vector<TableView> out;
  if (!has(key)) return out;
  const toml::node* n = node(key);
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of tables ([[" + key_path(key) + "]])");
  int i = 0;
  for (const toml::node& e : *a) {
    const toml::table* t = e.as_table();
    if (!t) fail(key, "every element must be a table");
    std::string p = key_path(key) + "[" + std::to_string(i++) + "]";
    doc_->mark_read(p);
    out.emplace_back(*doc_, t, p, line_of_node(&e, line_));
  }
  return out;
}

double TableView::positive(std::string_view key, const char* unit) const {
  double v = number(key);
  if (!(v > 0.0)) fail(key, "must be positive [" + std::string(unit) + "], got " + fmt_number(v));
  return v;
}

double TableView::non_negative(std::string_view key, const char* unit) const {
  double v = number(key);
  if (v < 0.0) fail(key, "must not be negative [" + std::string(unit) + "], got " + fmt_number(v));
  return v;
}

double TableView::in_range(std::string_view key, double lo, double hi, const char* unit) const {
  double v = number(key);
  if (v < lo || v > hi)
    fail(key, "must lie in [" + fmt_number(lo) + ", " + fmt_number(hi) + "] [" + unit + "], got " +
                  fmt_number(v));
  return v;
}

TomlReader::TomlReader(std::string file) : file_(std::move(file)) {
  try {
    table_ = toml::parse_file(file_);
  } catch (const toml::parse_error& e) {
    throw ConfigError(file_, static_cast<int>(e.source().begin.line), "",
                      "TOML syntax error: " + std::string(e.description()));
  }
}

TomlReader::TomlReader(std::string file, toml::table table)
    : file_(std::move(file)), table_(std::move(table)) {}

TomlReader TomlReader::from_string(std::string_view text, std::string file_label) {
  try {
    return TomlReader(file_label, toml::parse(text, file_label));
  } catch (const toml::parse_error& e) {
    throw ConfigError(file_label, static_cast<int>(e.source().begin.line), "",
                      "TOML syntax error: " + std::string(e.description()));
  }
}

TableView TomlReader::root() { return TableView(*this, &table_, "", 1); }

void TomlReader::collect_unread(const toml::table& t, const std::string& prefix,
                                std::vector<std::pair<std::string, int>>& out) const {
  for (const auto& [k, v] : t) {
    std::string p = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = v.as_table()) {
      if (read_.count(p)) collect_unread(*sub, p, out);
      else out.emplace_back(p, line_of_node(&v, 1));
    } else if (const toml::array* a = v.as_array(); a && a->is_array_of_tables()) {
      if (!read_.count(p)) { out.emplace_back(p, line_of_node(&v, 1)); continue; }
      int i = 0;
      for (const toml::node& e : *a) {
        std::string pe = p + "[" + std::to_string(i++) + "]";
        collect_unread(*e.as_table(), pe, out);
      }
    } else if (!read_.count(p)) {
      out.emplace_back(p, line_of_node(&v, 1));
    }
  }
}

void TomlReader::reject_unread_keys() const {
  std::vector<std::pair<std::string, int>> unread;
  collect_unread(table_, "", unread);
  if (!unread.empty())
    throw ConfigError(file_, unread.front().second, unread.front().first,
                      "unknown key (misspelt, or not valid in this section)");
}

KeyLog::KeyLog() : previous_(active_key_log) { active_key_log = this; }
KeyLog::~KeyLog() { active_key_log = previous_; }

void KeyLog::record(const std::string& file, const std::string& dotted) {
  if (!active_key_log) return;
  std::string key;  // "fault[3].kind" -> "fault[].kind"
  for (size_t i = 0; i < dotted.size(); ++i) {
    key += dotted[i];
    if (dotted[i] == '[') {
      while (i + 1 < dotted.size() && dotted[i + 1] != ']') ++i;
    }
  }
  active_key_log->keys_[file].insert(key);
}

std::string resolve_relative(const std::string& referring_file, const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.is_absolute()) return path;
  return (fs::path(referring_file).parent_path() / p).lexically_normal().string();
}

}  // namespace afo::cfg
