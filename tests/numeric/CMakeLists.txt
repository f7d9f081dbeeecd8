# Fixed-point scalar (numeric/fixed.h) against exact integer and long-double arithmetic.
add_executable(test_fixed test_fixed.cpp)
target_link_libraries(test_fixed PRIVATE afo_numeric GTest::gtest_main afo_warnings)
gtest_discover_tests(test_fixed DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")

# The fixed-point header, every function instantiated, must build at the C28x language level.
add_library(afo_fixed_cxx03_check OBJECT fixed_cxx03_check.cpp)
set_target_properties(afo_fixed_cxx03_check PROPERTIES CXX_STANDARD 98 CXX_EXTENSIONS OFF)
target_link_libraries(afo_fixed_cxx03_check PRIVATE afo_numeric afo_target_warnings afo_target_language)

# Float sin/cos of the firmware math (numeric/scalar.h) against long-double libm.
add_executable(test_sin_cos test_sin_cos.cpp)
target_link_libraries(test_sin_cos PRIVATE afo_numeric GTest::gtest_main afo_warnings)
gtest_discover_tests(test_sin_cos DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
