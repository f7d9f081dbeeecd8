# hal/cortex_m: the PIL replay image for QEMU's mps2-an386 (Cortex-M4F). Built with
# toolchain/arm-none-eabi-gcc.cmake, either from the root (-DAFO_HOST_TOOLS=OFF; the root adds
# this directory) or standalone (cmake -S hal/cortex_m), which pulls in the target-side layers.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.22)
  project(afodrive_cortex_m LANGUAGES C CXX)
  get_filename_component(AFO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
  list(APPEND CMAKE_MODULE_PATH ${AFO_ROOT}/cmake)
  include(AfoWarnings)
  foreach(d numeric estimator control hal firmware)
    add_subdirectory(${AFO_ROOT}/${d} ${CMAKE_BINARY_DIR}/${d})
  endforeach()
endif()

if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "hal/cortex_m is a target build: use -DCMAKE_TOOLCHAIN_FILE=toolchain/arm-none-eabi-gcc.cmake")
endif()

set(AFO_SCALAR "float" CACHE STRING "Scalar type of the firmware in the replay image: float or fixed (Q24)")
set_property(CACHE AFO_SCALAR PROPERTY STRINGS float fixed)
add_executable(afo_pil_m4 src/startup.cpp src/semihosting.cpp src/main.cpp)
if(AFO_SCALAR STREQUAL "fixed")
  target_compile_definitions(afo_pil_m4 PRIVATE AFO_SCALAR_FIXED=1)
elseif(NOT AFO_SCALAR STREQUAL "float")
  message(FATAL_ERROR "AFO_SCALAR must be float or fixed")
endif()
set_target_properties(afo_pil_m4 PROPERTIES SUFFIX ".elf" LINKER_LANGUAGE C CXX_STANDARD 98 CXX_EXTENSIONS OFF)
target_include_directories(afo_pil_m4 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_pil_m4 PRIVATE afo_firmware afo_target_warnings m)
# -fstack-usage writes one .su file per object (bytes per function frame) for the stack report.
# -fno-math-errno: sqrtf becomes the VSQRT instruction (correctly rounded, like SSE's sqrtss on the
# host, so results do not change). With errno semantics GCC calls newlib's sqrtf instead, about 25
# instructions per call and several calls per ISR. The firmware never reads errno.
target_compile_options(afo_pil_m4 PRIVATE -std=c++03 -O3 -g -fstack-usage -fno-math-errno)
target_link_options(afo_pil_m4 PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld
                    -Wl,-Map=$<TARGET_FILE_DIR:afo_pil_m4>/afo_pil_m4.map)
set_property(TARGET afo_pil_m4 APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
if(AFO_ARM_SIZE)
  add_custom_command(TARGET afo_pil_m4 POST_BUILD COMMAND ${AFO_ARM_SIZE} $<TARGET_FILE:afo_pil_m4>)
endif()
