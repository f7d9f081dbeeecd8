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

# The scalar operations are traits (num::ScalarOps): the fixed-point firmware builds whatever the
# include order (the firmware headers before numeric/fixed.h here), at the C28x language level ...
add_library(afo_scalar_order_check OBJECT compile/firmware_before_fixed.cpp)
set_target_properties(afo_scalar_order_check PROPERTIES CXX_STANDARD 98 CXX_EXTENSIONS OFF)
target_compile_options(afo_scalar_order_check PRIVATE -std=c++03 -pedantic-errors -Werror)
target_link_libraries(afo_scalar_order_check PRIVATE afo_firmware afo_target_warnings)
# ... and a scalar type without ScalarOps (double) is a compile error, never a silent float.
add_test(NAME scalar_ops_reject_double
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++03 -fsyntax-only -I${CMAKE_SOURCE_DIR}/numeric/include
          ${CMAKE_CURRENT_SOURCE_DIR}/compile/scalar_double_rejected.cpp)
set_tests_properties(scalar_ops_reject_double PROPERTIES WILL_FAIL TRUE LABELS "unit")
add_test(NAME scalar_ops_reject_double_names_the_type
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DINC=${CMAKE_SOURCE_DIR}/numeric/include
          -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/compile/scalar_double_rejected.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/compile/expect_compile_error.cmake)
set_tests_properties(scalar_ops_reject_double_names_the_type PROPERTIES PASS_REGULAR_EXPRESSION "ScalarOps<double>" LABELS "unit")
