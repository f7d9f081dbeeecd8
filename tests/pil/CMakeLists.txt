# Processor-in-the-loop (hal/cortex_m): the PIL replay built natively, the recorder, the test that
# compares host closed loop, host replay and the Cortex-M4F image under QEMU, and afo-pil-bench.
set(AFO_PIL_INCLUDE ${CMAKE_SOURCE_DIR}/hal/cortex_m/include)

# The recorder is compiled here (it is a source of hal/host; afo_hal_host may list it too).
add_library(afo_pil_recorder STATIC ${CMAKE_SOURCE_DIR}/hal/host/src/isr_recorder.cpp)
target_include_directories(afo_pil_recorder PUBLIC ${AFO_PIL_INCLUDE})
target_link_libraries(afo_pil_recorder PUBLIC afo_hal_host PRIVATE afo_warnings)

# Without AFO_PIL (the sanitizer preset) only the recorder is built: other tests record with it.
if(NOT AFO_PIL)
  message(STATUS "PIL tests and afo-pil-bench: not built (AFO_PIL=OFF)")
  return()
endif()

add_executable(afo-pil-replay-host ${CMAKE_CURRENT_LIST_DIR}/host_replay_main.cpp)
target_include_directories(afo-pil-replay-host PRIVATE ${AFO_PIL_INCLUDE})
target_link_libraries(afo-pil-replay-host PRIVATE afo_firmware afo_warnings)
# The same replay with the firmware in Q24 fixed point (AFO_SCALAR=fixed on target).
add_executable(afo-pil-replay-host-fixed ${CMAKE_CURRENT_LIST_DIR}/host_replay_main.cpp)
target_include_directories(afo-pil-replay-host-fixed PRIVATE ${AFO_PIL_INCLUDE})
target_compile_definitions(afo-pil-replay-host-fixed PRIVATE AFO_SCALAR_FIXED=1)
target_link_libraries(afo-pil-replay-host-fixed PRIVATE afo_firmware afo_warnings)

# The Cortex-M4F image, cross-built as an external project when the toolchain is installed.
find_program(AFO_ARM_GXX_HOST_SIDE arm-none-eabi-g++)
find_program(AFO_QEMU_ARM_HOST_SIDE qemu-system-arm)
set(AFO_PIL_M4_ELF "")
if(AFO_ARM_GXX_HOST_SIDE)
  include(ExternalProject)
  set(m4_dir ${CMAKE_BINARY_DIR}/m4)
  ExternalProject_Add(afo_pil_m4_image
    SOURCE_DIR ${CMAKE_SOURCE_DIR}/hal/cortex_m
    BINARY_DIR ${m4_dir}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/toolchain/arm-none-eabi-gcc.cmake
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${m4_dir}/afo_pil_m4.elf)
  set(AFO_PIL_M4_ELF ${m4_dir}/afo_pil_m4.elf)
  set(m4_fixed_dir ${CMAKE_BINARY_DIR}/m4_fixed)
  ExternalProject_Add(afo_pil_m4_fixed_image
    SOURCE_DIR ${CMAKE_SOURCE_DIR}/hal/cortex_m
    BINARY_DIR ${m4_fixed_dir}
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_SOURCE_DIR}/toolchain/arm-none-eabi-gcc.cmake -DAFO_SCALAR=fixed
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${m4_fixed_dir}/afo_pil_m4.elf)
  set(AFO_PIL_M4_FIXED_ELF ${m4_fixed_dir}/afo_pil_m4.elf)
endif()

add_executable(test_pil ${CMAKE_CURRENT_LIST_DIR}/test_pil.cpp)
target_link_libraries(test_pil PRIVATE afo_pil_recorder GTest::gtest_main afo_warnings)
target_compile_definitions(test_pil PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AFO_PIL_HOST_REPLAY="$<TARGET_FILE:afo-pil-replay-host>"
  AFO_PIL_HOST_REPLAY_FIXED="$<TARGET_FILE:afo-pil-replay-host-fixed>" AFO_PIL_M4_FIXED_ELF="${AFO_PIL_M4_FIXED_ELF}"
  AFO_PIL_M4_ELF="${AFO_PIL_M4_ELF}" AFO_QEMU_ARM="${AFO_QEMU_ARM_HOST_SIDE}")
add_dependencies(test_pil afo-pil-replay-host afo-pil-replay-host-fixed)
if(TARGET afo_pil_m4_image)
  add_dependencies(test_pil afo_pil_m4_image afo_pil_m4_fixed_image)
endif()
gtest_discover_tests(test_pil DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "pil" TIMEOUT 900)

# Hostile inputs on the Cortex-M4F: the ISR within its instruction budget for any input (float, Q24).
add_executable(test_pil_hostile ${CMAKE_CURRENT_LIST_DIR}/test_pil_hostile.cpp)
target_link_libraries(test_pil_hostile PRIVATE afo_pil_recorder GTest::gtest_main afo_warnings)
target_compile_definitions(test_pil_hostile PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AFO_PIL_HOST_REPLAY="$<TARGET_FILE:afo-pil-replay-host>"
  AFO_PIL_HOST_REPLAY_FIXED="$<TARGET_FILE:afo-pil-replay-host-fixed>" AFO_PIL_M4_FIXED_ELF="${AFO_PIL_M4_FIXED_ELF}"
  AFO_PIL_M4_ELF="${AFO_PIL_M4_ELF}" AFO_QEMU_ARM="${AFO_QEMU_ARM_HOST_SIDE}")
add_dependencies(test_pil_hostile afo-pil-replay-host afo-pil-replay-host-fixed)
if(TARGET afo_pil_m4_image)
  add_dependencies(test_pil_hostile afo_pil_m4_image afo_pil_m4_fixed_image)
endif()
gtest_discover_tests(test_pil_hostile DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "pil" TIMEOUT 900)

# afo-pil-bench: instruction counts, size and stack of the M4 image (for make bench).
find_program(AFO_ARM_SIZE_HOST_SIDE arm-none-eabi-size)
add_executable(afo-pil-bench ${CMAKE_CURRENT_LIST_DIR}/pil_bench.cpp)
target_link_libraries(afo-pil-bench PRIVATE afo_pil_recorder afo_warnings)
target_compile_definitions(afo-pil-bench PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  AFO_PIL_M4_ELF="${AFO_PIL_M4_ELF}" AFO_PIL_M4_FIXED_ELF="${AFO_PIL_M4_FIXED_ELF}" AFO_QEMU_ARM="${AFO_QEMU_ARM_HOST_SIDE}"
  AFO_ARM_SIZE_TOOL="$<$<BOOL:${AFO_ARM_SIZE_HOST_SIDE}>:${AFO_ARM_SIZE_HOST_SIDE}>")
if(TARGET afo_pil_m4_image)
  add_dependencies(afo-pil-bench afo_pil_m4_image afo_pil_m4_fixed_image)
endif()

# The target image has no research option of the estimator (tests/pil/check_product_image.cmake).
find_program(AFO_ARM_NM arm-none-eabi-nm)
if(AFO_ARM_NM AND AFO_PIL_M4_ELF)
  foreach(elf ${AFO_PIL_M4_ELF} ${AFO_PIL_M4_FIXED_ELF})
    get_filename_component(kind ${elf} DIRECTORY)
    get_filename_component(kind ${kind} NAME)
    add_test(NAME ${kind}_image_has_product_laws_only
      COMMAND ${CMAKE_COMMAND} -DNM=${AFO_ARM_NM} -DELF=${elf} -P ${CMAKE_CURRENT_LIST_DIR}/check_product_image.cmake)
    set_tests_properties(${kind}_image_has_product_laws_only PROPERTIES PASS_REGULAR_EXPRESSION "product laws only" LABELS "pil")
  endforeach()
endif()
