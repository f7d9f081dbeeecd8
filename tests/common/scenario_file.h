#pragma once
// Scenario files written on the fly for closed-loop tests, in the process's scratch directory
// (removed at exit).
#include <fstream>
#include <string>

#include "scratch_dir.h"
#include "source_path.h"

namespace afo::test {

// Writes NAME.toml whose [scenario] table names the paper motor; `body` adds the rest.
inline std::string write_scenario(const std::string& name, const std::string& mode, double duration,
                                  const std::string& body) {
  const std::string path = scratch_file("afo_scenarios_", name + ".toml");
  std::ofstream f(path);
  f << "[scenario]\nname = \"" << name << "\"\nmotor = \"" << source_path("motors/paper_250w.toml")
    << "\"\nduration = " << duration << "\nmode = \"" << mode << "\"\n\n"
    << body << "\n";
  return path;
}

}  // namespace afo::test
