// libFuzzer targets for every input parser: motor files, scenario files, trace CSV, the design
// file of afodrive-design (estimator/design) and the trace input of afodrive-replay (its columns,
// voltages and sample period). Each input is written to a file and parsed as a user's file would
// be; a parser may reject it (ConfigError or another std::exception with a message) but must not
// crash, hang, leak or trip a sanitizer. One source, five targets (AFO_FUZZ_MOTOR /
// AFO_FUZZ_SCENARIO / AFO_FUZZ_TRACE / AFO_FUZZ_DESIGN / AFO_FUZZ_REPLAY).
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <unistd.h>

#include "config/config_error.h"
#include "config/motor_params.h"
#include "hal_host/scenario.h"
#include "hal_host/trace.h"
#if defined(AFO_FUZZ_DESIGN)
#include "design/design_file.h"
#endif
#if defined(AFO_FUZZ_REPLAY)
#include "hal_host/estimator_replay.h"
#endif

namespace {
// One file per process, removed when the fuzzer exits.
struct ScratchFile {
  std::string path = "/tmp/afo_fuzz_" + std::to_string(::getpid()) +
#if defined(AFO_FUZZ_TRACE) || defined(AFO_FUZZ_REPLAY)
                     ".csv";
#else
                     ".toml";
#endif
  ~ScratchFile() { std::remove(path.c_str()); }
};
std::string scratch_file() {
  static const ScratchFile file;
  return file.path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = scratch_file();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
#if defined(AFO_FUZZ_MOTOR)
    afo::cfg::load_motor_file(path);
#elif defined(AFO_FUZZ_SCENARIO)
    afo::host::load_scenario(path);
#elif defined(AFO_FUZZ_TRACE)
    afo::host::read_trace(path);
#elif defined(AFO_FUZZ_DESIGN)
    afo::design::load_design_file(path);
#elif defined(AFO_FUZZ_REPLAY)
    afo::host::read_replay_input(path);
#else
#error "define AFO_FUZZ_MOTOR, AFO_FUZZ_SCENARIO, AFO_FUZZ_TRACE, AFO_FUZZ_DESIGN or AFO_FUZZ_REPLAY"
#endif
  } catch (const afo::cfg::ConfigError&) {
    // rejected with file, line and key: the expected outcome for most inputs
  } catch (const std::exception&) {
    // rejected with a message
  }
  return 0;
}
