# Warning sets. Target code gets the strict set, including float-to-double promotion, because the
# C28x has a 32-bit double under COFF and a silent promotion means a different result on target.
add_library(afo_warnings INTERFACE)
target_compile_options(afo_warnings INTERFACE -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion)

add_library(afo_target_warnings INTERFACE)
target_compile_options(afo_target_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wdouble-promotion -Wfloat-conversion -Wcast-align -Wundef)
