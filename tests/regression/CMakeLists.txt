# Paper scenarios: must-show checks and regression against committed traces (tests/traces/).
add_executable(test_regression test_paper_scenarios.cpp test_regression_traces.cpp test_other_motor.cpp test_fixed_point.cpp
                               test_torque_noise.cpp)
target_link_libraries(test_regression PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_regression PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_regression DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "scenario" TIMEOUT 900)

# 60 s at zero stator frequency (rated flux), both variants: full-rate traces of 62.4 s, label
# "slow" (the sanitizer preset excludes it).
add_executable(test_zero_frequency_dwell test_zero_frequency_dwell.cpp)
target_link_libraries(test_zero_frequency_dwell PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_zero_frequency_dwell PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_zero_frequency_dwell DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "slow" TIMEOUT 900)
