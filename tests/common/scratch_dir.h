#pragma once
// A scratch directory for a test process: under the test temp dir (TEST_TMPDIR or /tmp), named
// with the prefix and the process id (ctest runs the cases of one file in parallel processes),
// created on first use and removed with everything in it when the process exits, so repeated
// runs leave nothing behind. One directory per prefix.
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>

namespace afo::test {

inline const std::string& scratch_dir(const std::string& prefix) {
  struct Dir {
    std::string path;
    explicit Dir(const std::string& p) : path(p) { std::filesystem::create_directories(path); }
    Dir(const Dir&) = delete;
    Dir& operator=(const Dir&) = delete;
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static std::map<std::string, Dir> dirs;  // destroyed at exit
  auto it = dirs.find(prefix);
  if (it == dirs.end())
    it = dirs.emplace(std::piecewise_construct, std::forward_as_tuple(prefix),
                      std::forward_as_tuple(testing::TempDir() + prefix + std::to_string(::getpid())))
             .first;
  return it->second.path;
}

// scratch_dir(prefix) + "/" + name.
inline std::string scratch_file(const std::string& prefix, const std::string& name) {
  return scratch_dir(prefix) + "/" + name;
}

}  // namespace afo::test
