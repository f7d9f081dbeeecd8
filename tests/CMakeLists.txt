# Test tiers (docs/architecture.md): unit tests of the math, estimator against a synthetic plant,
# closed loop firmware + host HAL + SUNDIALS plant, trace regression.
set(AFO_TEST_DATA_DIR ${CMAKE_SOURCE_DIR})

# The test sources are compiled at AFO_TEST_OPTIMISATION in the optimised build, not at -O3: they
# drive the libraries (the plant, the HAL and the tools' libraries keep -O3) and the firmware through
# short synthetic runs, and -O1 takes about 40 % less compile time than -O3 for the same test
# (docs/performance.md section 8). Floating point is IEEE at every level (no -ffast-math), so the
# results are the same bits.
set(AFO_TEST_OPTIMISATION "-O1" CACHE STRING "optimisation flag of the test sources in the Release build")
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(${AFO_TEST_OPTIMISATION})
endif()

# A unit test of one target-side library (afo_control, afo_estimator, or afo_estimator_research
# for the estimator's research options): linked against that library, afo_numeric and GoogleTest
# only, never firmware, HAL or plant, so it tests the law alone.
function(afo_unit_test name library)
  if(NOT library MATCHES "^afo_(control|estimator|estimator_research|numeric)$")
    message(FATAL_ERROR "afo_unit_test(${name}): ${library} is not a target-side library")
  endif()
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library} afo_numeric GTest::gtest_main afo_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
endfunction()

foreach(d config plant design numeric estimator control firmware trace hil regression pil replay sweep sensitivity faults zoo commission c2000 docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()

# Fuzz targets for the input parsers, built with clang.
if(AFO_FUZZ)
  include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.cmake)
else()
  message(STATUS "fuzz targets: not built (AFO_FUZZ=OFF)")
endif()

# GoogleTest and the standard headers that every test includes, parsed once into a precompiled
# header that every test executable (test_*) reuses: parsing gtest.h alone is about 0.9 s of each
# test source's compile time (docs/performance.md section 8). The header target defines no macros
# beyond GoogleTest's own, so each test's own definitions (AFO_SOURCE_DIR and the like) only add
# to it, which both compilers accept. AFO_TEST_PCH=OFF compiles every test source in full.
option(AFO_TEST_PCH "reuse one precompiled GoogleTest header in every test executable" ON)
if(AFO_TEST_PCH)
  add_library(afo_test_pch OBJECT common/pch.cpp)
  target_link_libraries(afo_test_pch PRIVATE GTest::gtest)
  target_precompile_headers(afo_test_pch PRIVATE <gtest/gtest.h> <cmath> <cstdint> <string> <vector>)
  function(afo_reuse_test_pch dir)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t IN LISTS targets)
      get_target_property(type ${t} TYPE)
      if(type STREQUAL "EXECUTABLE" AND t MATCHES "^test_")
        target_precompile_headers(${t} REUSE_FROM afo_test_pch)
      endif()
    endforeach()
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    foreach(d IN LISTS subdirs)
      afo_reuse_test_pch(${d})
    endforeach()
  endfunction()
  afo_reuse_test_pch(${CMAKE_CURRENT_SOURCE_DIR})
endif()
