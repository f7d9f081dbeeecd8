# Cortex-M4F (hard float, single-precision FPv4-SP-D16) with the GNU Arm Embedded toolchain
# (Debian: gcc-arm-none-eabi, libnewlib-arm-none-eabi). Used for the processor-in-the-loop build
# that runs under QEMU's mps2-an386 board (hal/cortex_m):
#
#   cmake -S . -B build/m4 -DCMAKE_TOOLCHAIN_FILE=toolchain/arm-none-eabi-gcc.cmake -DAFO_HOST_TOOLS=OFF
#   cmake -S hal/cortex_m -B build/m4 -DCMAKE_TOOLCHAIN_FILE=toolchain/arm-none-eabi-gcc.cmake  # standalone
#
# No C++ standard library on target: -fno-exceptions -fno-rtti, linked by the C driver (hal/cortex_m
# sets LINKER_LANGUAGE C), so libstdc++ is never pulled in; newlib
# (nano) provides libm (expf at initialisation; the ISR's sin/cos are our own, numeric/scalar.h)
# and memcpy.
# Semihosting (file I/O, exit code) is our own, hal/cortex_m/src/semihosting.cpp, not rdimon.
#
# -ffp-contract=off: the FPU has fused multiply-add (VFMA) and GCC would contract a*b+c into it in
# GNU modes; the host build (x86-64 SSE, no FMA) does not, so contraction would break the
# bit-for-bit comparison with the host build. It is also what the C++ standard's ISO modes imply.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m4)

find_program(AFO_ARM_GCC arm-none-eabi-gcc REQUIRED)
find_program(AFO_ARM_GXX arm-none-eabi-g++ REQUIRED)
set(CMAKE_C_COMPILER ${AFO_ARM_GCC})
set(CMAKE_CXX_COMPILER ${AFO_ARM_GXX})
set(CMAKE_ASM_COMPILER ${AFO_ARM_GCC})
# No executable can be linked before the startup file and linker script exist.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(AFO_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${AFO_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off")
set(CMAKE_CXX_FLAGS_INIT
    "${AFO_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections -ffp-contract=off -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${AFO_ARM_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${AFO_ARM_CPU_FLAGS} -nostartfiles --specs=nano.specs -Wl,--gc-sections")

find_program(AFO_ARM_SIZE arm-none-eabi-size)
find_program(AFO_ARM_OBJDUMP arm-none-eabi-objdump)
find_program(AFO_QEMU_ARM qemu-system-arm)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
