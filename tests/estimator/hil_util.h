#pragma once
// Helpers for closed-loop tests: scenario files written on the fly, trace statistics.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "hal_host/hil_simulation.h"
#include "hal_host/scenario.h"

namespace afo::test {

inline std::string source_path(const std::string& rel) { return std::string(AFO_SOURCE_DIR) + "/" + rel; }

// Writes a scenario whose [scenario] table names the paper motor; `body` adds the rest.
inline std::string write_scenario(const std::string& name, const std::string& mode, double duration,
                                  const std::string& body) {
  const std::string path = testing::TempDir() + name + ".toml";
  std::ofstream f(path);
  f << "[scenario]\nname = \"" << name << "\"\nmotor = \"" << source_path("motors/paper_250w.toml")
    << "\"\nduration = " << duration << "\nmode = \"" << mode << "\"\n\n"
    << body << "\n";
  return path;
}

}  // namespace afo::test
