# Warning sets, both with -Werror: a warning stops the build, in the release and asan presets and
# in the Cortex-M4F image, so none accumulates. Target code gets the strict set, including
# float-to-double promotion, because the C28x has a 32-bit double under COFF and a silent
# promotion means a different result on target.
add_library(afo_warnings INTERFACE)
target_compile_options(afo_warnings INTERFACE -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion -Werror)

add_library(afo_target_warnings INTERFACE)
target_compile_options(afo_target_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wdouble-promotion -Wfloat-conversion -Wcast-align -Wundef -Werror)
