#pragma once
// A thin layer over toml++ that remembers the file name, reports errors as ConfigError with the
// line of the offending node, checks units/ranges in one place, and rejects keys nobody read
// (a misspelt key is an error, not a silently ignored setting).
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "config/config_error.h"

namespace afo::cfg {

class TomlReader;

// A view of one table of a file, with dotted key paths for messages.
class TableView {
 public:
  TableView(TomlReader& doc, const toml::table* table, std::string path, int line);

  bool has(std::string_view key) const;
  double number(std::string_view key) const;  // required
  double number_or(std::string_view key, double fallback) const;
  std::optional<double> optional_number(std::string_view key) const;
  long long integer(std::string_view key) const;
  long long integer_or(std::string_view key, long long fallback) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  std::string string(std::string_view key) const;
  std::string string_or(std::string_view key, std::string fallback) const;
  std::vector<double> number_array(std::string_view key) const;
  TableView table(std::string_view key) const;  // required sub-table
  std::optional<TableView> optional_table(std::string_view key) const;
  std::vector<TableView> array_of_tables(std::string_view key) const;  // [[key]]; empty if absent

  // Error helpers: the line of a key if it exists, else of this table.
  [[noreturn]] void fail(std::string_view key, const std::string& reason) const;
  int line_of(std::string_view key) const;
  std::string key_path(std::string_view key) const;
  const std::string& path() const { return path_; }
  int line() const { return line_; }

  // Range checks with the unit in the message.
  double positive(std::string_view key, const char* unit) const;
  double non_negative(std::string_view key, const char* unit) const;
  double in_range(std::string_view key, double lo, double hi, const char* unit) const;

 private:
  const toml::node* node(std::string_view key) const;
  TomlReader* doc_;
  const toml::table* table_;
  std::string path_;
  int line_;
};

class TomlReader {
 public:
  // Parses the file; a syntax error becomes ConfigError with the parser's line.
  explicit TomlReader(std::string file);
  static TomlReader from_string(std::string_view text, std::string file_label);

  TableView root();
  const std::string& file() const { return file_; }

  // Throws ConfigError for the first key that exists in the file but was never read.
  void reject_unread_keys() const;

  void mark_read(const std::string& dotted) { read_.insert(dotted); }

 private:
  TomlReader(std::string file, toml::table table);
  void collect_unread(const toml::table& t, const std::string& prefix,
                      std::vector<std::pair<std::string, int>>& out) const;
  std::string file_;
  toml::table table_;
  std::set<std::string> read_;
};

// The keys the readers ask for (has, a value or a table; whether the file has them or not), by
// file, with array indices as "[]" ("fault[].kind"). While a KeyLog lives, every TableView of
// this thread records into it (the innermost one, if several). tests/docs compares these keys
// with the tables of docs/file-formats.md.
class KeyLog {
 public:
  KeyLog();
  ~KeyLog();
  KeyLog(const KeyLog&) = delete;
  KeyLog& operator=(const KeyLog&) = delete;
  const std::map<std::string, std::set<std::string>>& keys() const { return keys_; }
  static void record(const std::string& file, const std::string& dotted);  // no-op without a log

 private:
  std::map<std::string, std::set<std::string>> keys_;
  KeyLog* previous_;
};

// Relative paths inside a file are taken relative to that file's folder.
std::string resolve_relative(const std::string& referring_file, const std::string& path);

}  // namespace afo::cfg
