add_executable(test_estimator test_discretisation.cpp)
target_link_libraries(test_estimator PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_estimator PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_estimator DISCOVERY_TIMEOUT 60)

# The product's observer gain against its closed form (docs/equations.md 7.2, 7.3).
add_executable(test_observer_gain test_observer_gain.cpp)
target_link_libraries(test_observer_gain PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_observer_gain PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_observer_gain DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
