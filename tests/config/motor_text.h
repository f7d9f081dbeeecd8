#pragma once
// Helpers of the motor-file tests: text edits, scratch files that the process removes at exit,
// and the line of a piece of text (what a ConfigError must name).
#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "../common/scratch_dir.h"
#include "config/config_error.h"
#include "config/motor_params.h"

namespace afo::test {

inline std::string read_text(const std::string& path) {
  std::ifstream f(path);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

inline std::string write_motor(const std::string& name, const std::string& text) {
  const std::string path = scratch_file("afo_test_config_", name);
  std::ofstream(path) << text;
  return path;
}

// Replaces the first occurrence; the test fails if `from` is not in `s`.
inline std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos == std::string::npos) return s;
  return s.replace(pos, from.size(), to);
}

// 1-based line of the first occurrence of `needle`.
inline int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

// Writes `text` as the motor file `name` and expects the reader to reject it with a ConfigError
// that starts with the file's path and names `line`, `key` and a reason containing `reason_part`.
inline void expect_rejected(const std::string& name, const std::string& text, const std::string& key, int line,
                            const std::string& reason_part) {
  const std::string path = write_motor(name, text);
  try {
    cfg::load_motor_file(path);
    ADD_FAILURE() << "accepted the motor file " << name;
  } catch (const cfg::ConfigError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason_part), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
  }
}

}  // namespace afo::test
