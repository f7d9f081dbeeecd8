// libFuzzer targets for every input parser: motor files, scenario files, trace CSV. Each input is
// written to a file and parsed as a user's file would be; a parser may reject it (ConfigError or
// another std::exception with a message) but must not crash, hang, leak or trip a sanitizer.
// One source, three targets (AFO_FUZZ_MOTOR / AFO_FUZZ_SCENARIO / AFO_FUZZ_TRACE).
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

namespace {
// One file per process, removed when the fuzzer exits.
struct ScratchFile {
  std::string path = "/tmp/afo_fuzz_" + std::to_string(::getpid()) +
#if defined(AFO_FUZZ_TRACE)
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
#else
#error "define AFO_FUZZ_MOTOR, AFO_FUZZ_SCENARIO or AFO_FUZZ_TRACE"
#endif
  } catch (const afo::cfg::ConfigError&) {
    // rejected with file, line and key: the expected outcome for most inputs
  } catch (const std::exception&) {
    // rejected with a message
  }
  return 0;
}
