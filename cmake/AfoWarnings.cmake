# Warning sets, both with -Werror: a warning stops the build, in the release and asan presets and
# in the Cortex-M4F image, so none accumulates. Target code gets the strict set, including
# float-to-double promotion, because the C28x has a 32-bit double under COFF and a silent
# promotion means a different result on target.
add_library(afo_warnings INTERFACE)
target_compile_options(afo_warnings INTERFACE -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion -Werror)

add_library(afo_target_warnings INTERFACE)
target_compile_options(afo_target_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wdouble-promotion -Wfloat-conversion -Wcast-align -Wundef -Werror)

# The target's language for the host-side compile checks of target code: C++03 (TI cl2000's
# level), no exceptions and no RTTI (as on target, toolchain/arm-none-eabi-gcc.cmake).
add_library(afo_target_language INTERFACE)
target_compile_options(afo_target_language INTERFACE -std=c++03 -pedantic-errors -fno-exceptions -fno-rtti)
