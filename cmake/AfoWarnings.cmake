# Warning sets. Target code gets the strict set, including float-to-double promotion, because the
# C28x has a 32-bit double under COFF and a silent promotion means a different result on target.
add_library(afo_warnings INTERFACE)
target_compile_options(afo_warnings INTERFACE -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion)

add_library(afo_target_warnings INTERFACE)
target_compile_options(afo_target_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wdouble-promotion -Wfloat-conversion -Wcast-align -Wundef)

# The target's language for the host-side compile checks of target code: C++03 (TI cl2000's
# level), no exceptions and no RTTI (as on target, toolchain/arm-none-eabi-gcc.cmake), every
# warning of afo_target_warnings an error.
add_library(afo_target_language INTERFACE)
target_compile_options(afo_target_language INTERFACE -std=c++03 -pedantic-errors -Werror -fno-exceptions -fno-rtti)
