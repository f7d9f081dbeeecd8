# Test tiers (docs/architecture.md): unit tests of the math, estimator against a synthetic plant,
# closed loop firmware + host HAL + SUNDIALS plant, trace regression.
set(AFO_TEST_DATA_DIR ${CMAKE_SOURCE_DIR})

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
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz.cmake)
