# TI C28x (TMS320F2837xD: FPU32, TMU type 0, CLA type 1) with TI's C2000 code generation tools
# (cl2000), for hal/c2000:
#
#   cmake -S hal/c2000 -B build/c2000 -DCMAKE_TOOLCHAIN_FILE=$PWD/toolchain/ti-cl2000.cmake \
#         -DC2000_CGT_ROOT=/opt/ti/ti-cgt-c2000_22.6.1.LTS -DC2000WARE_ROOT=/opt/ti/C2000Ware_5_xx
#   cmake -S . -B build/c2000 -DCMAKE_TOOLCHAIN_FILE=... -DAFO_HOST_TOOLS=OFF ...   # from the root
#
# NOT TESTED: neither cl2000 nor C2000Ware is installed on the machine this was written on, so
# this file has never configured a build. The flags are those of TI's compiler manual (SPRU514)
# and of C2000Ware's F2837xD example projects; check them against your compiler version.
#
#   --silicon_version=28 (-v28)  C28x
#   --float_support=fpu32        single-precision FPU (float in hardware; double is software)
#   --tmu_support=tmu0           trigonometric math unit; with --fp_mode=relaxed the compiler
#                                maps sinf/cosf/atan2f/sqrtf and float division to TMU/FPU
#                                instructions (results then differ from the host's libm)
#   --cla_support=cla1           CLA type 1 present (the firmware does not use it)
#   --abi=eabi                   TI EABI: double and long double are 64-bit (software). Under the
#                                legacy COFF ABI double is 32-bit; the firmware has no double
#                                either way (docs/firmware.md). C2000Ware ships driverlib_eabi.lib
#                                and driverlib_coff.lib; hal/c2000 links the one matching AFO_C2000_ABI.
#   --c++03                      the language level the firmware is written for. Compilers from
#                                18.1 default to C++14 and accept --c++03; older ones are C++03
#                                only and do not know the option (remove it there).
#   --diag_warning=225 ...       as in TI's examples; --display_error_number for grep-able output
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR c28x)

set(C2000_CGT_ROOT "$ENV{C2000_CGT_ROOT}" CACHE PATH "TI C2000 code generation tools (contains bin/cl2000)")
find_program(AFO_CL2000 cl2000 HINTS ${C2000_CGT_ROOT}/bin REQUIRED)
set(CMAKE_C_COMPILER ${AFO_CL2000})
set(CMAKE_CXX_COMPILER ${AFO_CL2000})
set(CMAKE_ASM_COMPILER ${AFO_CL2000})
# No executable can be linked before the linker command file and the RTS are chosen.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(AFO_C2000_ABI "eabi" CACHE STRING "eabi or coff")
set(AFO_C2000_RELAXED_FP ON CACHE BOOL "--fp_mode=relaxed: TMU/FPU instructions for sinf, cosf, sqrtf, division")
set(AFO_C2000_CPU_FLAGS "--silicon_version=28 --float_support=fpu32 --tmu_support=tmu0 --cla_support=cla1 --abi=${AFO_C2000_ABI}")
if(AFO_C2000_RELAXED_FP)
  string(APPEND AFO_C2000_CPU_FLAGS " --fp_mode=relaxed")
endif()
set(AFO_C2000_COMMON_FLAGS "${AFO_C2000_CPU_FLAGS} --opt_level=2 --opt_for_speed=3 --define=_TI_C2000 --diag_warning=225 --diag_suppress=10063 --display_error_number --gen_func_subsections=on")
set(CMAKE_C_FLAGS_INIT "${AFO_C2000_COMMON_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${AFO_C2000_COMMON_FLAGS} --c++03")
set(CMAKE_ASM_FLAGS_INIT "${AFO_C2000_CPU_FLAGS}")
# The C28x run-time library matching the ABI and FPU; libc.a selects it automatically.
set(CMAKE_EXE_LINKER_FLAGS_INIT "--search_path=${C2000_CGT_ROOT}/lib --library=libc.a")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
