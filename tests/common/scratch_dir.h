#pragma once
// A scratch directory for a test process: under the test temp dir (TEST_TMPDIR or /tmp), named
// with the process id (ctest runs the cases of one file in parallel processes), created on first
// use and removed with everything in it when the process exits, so repeated runs leave nothing
// behind.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace afo::test {

inline const std::string& scratch_dir(const std::string& prefix) {
  struct Dir {
    std::string path;
    explicit Dir(const std::string& p) : path(p) { std::filesystem::create_directories(path); }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir(testing::TempDir() + prefix + std::to_string(::getpid()));
  return dir.path;
}

// scratch_dir(prefix) + "/" + name.
inline std::string scratch_file(const std::string& prefix, const std::string& name) {
  return scratch_dir(prefix) + "/" + name;
}

}  // namespace afo::test
