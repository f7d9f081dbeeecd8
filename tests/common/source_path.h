#pragma once
// A file of the repository, from a test: AFO_SOURCE_DIR is the source tree (each test target
// that reads repository files defines it).
#include <string>

namespace afo::test {

inline std::string source_path(const std::string& rel) { return std::string(AFO_SOURCE_DIR) + "/" + rel; }

}  // namespace afo::test
