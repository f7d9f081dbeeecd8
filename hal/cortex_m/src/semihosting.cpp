#include "hal_cortex_m/semihosting.h"

namespace afo {
namespace semihosting {

int32_t call(int32_t op, const void* args) {
  register int32_t r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = args;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

namespace {
int32_t length(const char* s) {
  int32_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}
}  // namespace

int32_t open(const char* name, int32_t mode) {
  const uint32_t args[3] = {reinterpret_cast<uint32_t>(name), static_cast<uint32_t>(mode),
                            static_cast<uint32_t>(length(name))};
  return call(kSysOpen, args);
}

bool close(int32_t handle) {
  const uint32_t args[1] = {static_cast<uint32_t>(handle)};
  return call(kSysClose, args) == 0;
}

bool read(int32_t handle, char* buf, int32_t n) {
  const uint32_t args[3] = {static_cast<uint32_t>(handle), reinterpret_cast<uint32_t>(buf), static_cast<uint32_t>(n)};
  return call(kSysRead, args) == 0;  // returns the number of bytes not read
}

bool write(int32_t handle, const char* buf, int32_t n) {
  const uint32_t args[3] = {static_cast<uint32_t>(handle), reinterpret_cast<uint32_t>(buf), static_cast<uint32_t>(n)};
  return call(kSysWrite, args) == 0;  // returns the number of bytes not written
}

bool command_line(char* buf, int32_t size) {
  uint32_t args[2] = {reinterpret_cast<uint32_t>(buf), static_cast<uint32_t>(size)};
  return call(kSysGetCmdline, args) == 0;
}

void exit(int32_t code) {
  const uint32_t args[2] = {0x20026u /* ADP_Stopped_ApplicationExit */, static_cast<uint32_t>(code)};
  call(kSysExitExtended, args);
  for (;;) {
  }
}

}  // namespace semihosting
}  // namespace afo
