#ifndef AFODRIVE_HAL_CORTEX_M_SEMIHOSTING_H
#define AFODRIVE_HAL_CORTEX_M_SEMIHOSTING_H
// ARM semihosting (the debugger or QEMU services `bkpt 0xAB` with r0 = operation, r1 = argument
// block): file I/O, the command line and the exit code. Only what the PIL replay needs; no C
// library behind it.
#include <stdint.h>

namespace afo {
namespace semihosting {

enum Operation {
  kSysOpen = 0x01,
  kSysClose = 0x02,
  kSysWrite = 0x05,
  kSysRead = 0x06,
  kSysFlen = 0x0C,
  kSysGetCmdline = 0x15,
  kSysExitExtended = 0x20
};
enum OpenMode { kModeReadBinary = 1, kModeWriteBinary = 5 };

int32_t call(int32_t op, const void* args);
int32_t open(const char* name, int32_t mode);  // handle, or -1
bool close(int32_t handle);
bool read(int32_t handle, char* buf, int32_t n);         // all n bytes or false
bool write(int32_t handle, const char* buf, int32_t n);  // all n bytes or false
// Command line given to QEMU with -semihosting-config ...,arg=...; false if unavailable.
bool command_line(char* buf, int32_t size);
// Ends the program with `code` as the emulator's exit status (SYS_EXIT_EXTENDED).
void exit(int32_t code) __attribute__((noreturn));

}  // namespace semihosting
}  // namespace afo

#endif
