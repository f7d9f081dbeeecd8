add_executable(test_config test_motor_file.cpp test_motor_tables.cpp test_magnetising_curve.cpp
               test_motor_zoo.cpp)
target_link_libraries(test_config PRIVATE afo_config GTest::gtest_main afo_warnings)
target_compile_definitions(test_config PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_config DISCOVERY_TIMEOUT 60)
