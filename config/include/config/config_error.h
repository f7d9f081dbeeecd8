#pragma once
// Every rejected input names the file, the line and the key, and says why.
#include <stdexcept>
#include <string>

namespace afo::cfg {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, std::string key, std::string reason)
      : std::runtime_error(format(file, line, key, reason)),
        file_(std::move(file)), line_(line), key_(std::move(key)), reason_(std::move(reason)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& reason) {
    std::string s = file + ":" + std::to_string(line) + ": ";
    if (!key.empty()) s += "key '" + key + "': ";
    return s + reason;
  }
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

}  // namespace afo::cfg
