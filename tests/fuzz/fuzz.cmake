# Included from tests/CMakeLists.txt: builds the fuzz targets with clang (ExternalProject) and runs
# each for AFO_FUZZ_SECONDS on a copy of its committed seed corpus (tests/fuzz/corpus/KIND).
# `make fuzz` runs the same targets for AFO_FUZZ_RUNS executions each, outside the test suite.
find_program(AFO_CLANGXX clang++)
set(AFO_FUZZ_SECONDS 5 CACHE STRING "seconds per fuzz target in the test suite")
if(NOT AFO_CLANGXX)
  message(STATUS "fuzz targets: clang++ not found, not built (apt-get install clang libclang-rt-14-dev)")
  return()
endif()
include(ExternalProject)
set(fuzz_dir ${CMAKE_BINARY_DIR}/fuzz)
ExternalProject_Add(afo_fuzz_targets
  SOURCE_DIR ${CMAKE_SOURCE_DIR}/tests/fuzz
  BINARY_DIR ${fuzz_dir}
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${AFO_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${fuzz_dir}/fuzz_motor ${fuzz_dir}/fuzz_scenario ${fuzz_dir}/fuzz_trace ${fuzz_dir}/fuzz_design
                   ${fuzz_dir}/fuzz_replay)
add_custom_target(afo_fuzz ALL DEPENDS afo_fuzz_targets)
foreach(kind motor scenario trace design replay)
  add_test(NAME fuzz_${kind}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            ${CMAKE_COMMAND} -DFUZZER=${fuzz_dir}/fuzz_${kind} -DSEEDS=${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/${kind}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz_work_${kind} -DSECONDS=${AFO_FUZZ_SECONDS} -DROOT=${CMAKE_SOURCE_DIR}
            -P ${CMAKE_SOURCE_DIR}/tests/fuzz/run_fuzzer.cmake)
  set_tests_properties(fuzz_${kind} PROPERTIES LABELS "fuzz" TIMEOUT 300 COST ${AFO_FUZZ_SECONDS})
endforeach()
