# Target-only subdirectories, for the root CMakeLists.txt to include after the target-side layers:
#   include(AfoTarget)
# With the Cortex-M4F toolchain (toolchain/arm-none-eabi-gcc.cmake, -DAFO_HOST_TOOLS=OFF) this
# adds hal/cortex_m, the PIL replay image for QEMU's mps2-an386.
if(NOT AFO_HOST_TOOLS AND CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR STREQUAL "cortex-m4")
  add_subdirectory(${CMAKE_SOURCE_DIR}/hal/cortex_m ${CMAKE_BINARY_DIR}/hal/cortex_m)
endif()
if(NOT AFO_HOST_TOOLS AND CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR STREQUAL "c28x")  # toolchain/ti-cl2000.cmake
  add_subdirectory(${CMAKE_SOURCE_DIR}/hal/c2000 ${CMAKE_BINARY_DIR}/hal/c2000)
endif()
