# hal/c2000: the firmware on a TMS320F28379D (LAUNCHXL-F28379D, CPU1) with C2000Ware driverlib.
# Built with toolchain/ti-cl2000.cmake (TI's cl2000), standalone:
#   cmake -S hal/c2000 -B build/c2000 -DCMAKE_TOOLCHAIN_FILE=$PWD/toolchain/ti-cl2000.cmake \
#         -DC2000WARE_ROOT=/path/to/C2000Ware -DAFO_BUILD_LEVEL=1
# or from the root with -DAFO_HOST_TOOLS=OFF (cmake/AfoTarget.cmake adds this directory; build
# only the target: --target afo_c2000_f28379d). NOT TESTED: cl2000 is not installed where this
# was written; the host check in tests/c2000 compiles the sources against a declaration-only
# driverlib header instead.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.22)
  project(afodrive_c2000 LANGUAGES C CXX ASM)
else()
  enable_language(ASM)  # the root project declares only C and CXX
endif()
get_filename_component(AFO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "TI")
  message(FATAL_ERROR "hal/c2000 is a target build: use -DCMAKE_TOOLCHAIN_FILE=toolchain/ti-cl2000.cmake "
                      "(the host compile check of these sources is tests/c2000)")
endif()

set(C2000WARE_ROOT "" CACHE PATH "C2000Ware installation (contains driverlib/ and device_support/)")
if(NOT EXISTS "${C2000WARE_ROOT}/driverlib/f2837xd/driverlib/driverlib.h" AND
   NOT EXISTS "${C2000WARE_ROOT}/driverlib/f2837xd/driverlib/epwm.h")
  message(FATAL_ERROR "C2000WARE_ROOT='${C2000WARE_ROOT}' has no driverlib/f2837xd")
endif()
set(AFO_BUILD_LEVEL 1 CACHE STRING "1 V/f, 2 current loop, 3 sensored speed, 4 sensorless")
set_property(CACHE AFO_BUILD_LEVEL PROPERTY STRINGS 1 2 3 4)

set(AFO_C2000_DEVICE ${C2000WARE_ROOT}/device_support/f2837xd/common)
set(AFO_C2000_DRIVERLIB ${C2000WARE_ROOT}/driverlib/f2837xd/driverlib)
if(AFO_C2000_ABI STREQUAL "coff")
  set(AFO_C2000_DRIVERLIB_LIB ${AFO_C2000_DRIVERLIB}/ccs/Release/driverlib_coff.lib)
else()
  set(AFO_C2000_DRIVERLIB_LIB ${AFO_C2000_DRIVERLIB}/ccs/Release/driverlib_eabi.lib)
endif()

add_executable(afo_c2000_f28379d
  src/main.cpp
  src/c2000_hal.cpp
  ${AFO_C2000_DEVICE}/source/device.c
  ${AFO_C2000_DEVICE}/source/F2837xD_CodeStartBranch.asm)
set_target_properties(afo_c2000_f28379d PROPERTIES SUFFIX ".out")
target_include_directories(afo_c2000_f28379d PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${AFO_ROOT}/numeric/include ${AFO_ROOT}/estimator/include ${AFO_ROOT}/control/include
  ${AFO_ROOT}/hal/include ${AFO_ROOT}/firmware/include
  ${AFO_C2000_DEVICE}/include ${AFO_C2000_DRIVERLIB})
# CPU1, boot from flash (device.c copies .TI.ramfunc to RAM under _FLASH).
target_compile_definitions(afo_c2000_f28379d PRIVATE CPU1 _FLASH AFO_BUILD_LEVEL=${AFO_BUILD_LEVEL})
target_link_options(afo_c2000_f28379d PRIVATE
  --stack_size=0x800 --heap_size=0 --reread_libs --warn_sections --rom_model
  --map_file=${CMAKE_CURRENT_BINARY_DIR}/afo_c2000_f28379d.map)
target_link_libraries(afo_c2000_f28379d PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/f28379d_flash_lnk_cpu1.cmd ${AFO_C2000_DRIVERLIB_LIB})
set_property(TARGET afo_c2000_f28379d APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/f28379d_flash_lnk_cpu1.cmd)
