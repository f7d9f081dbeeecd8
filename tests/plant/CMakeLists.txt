add_executable(test_plant test_plant.cpp)
target_link_libraries(test_plant PRIVATE afo_plant GTest::gtest_main afo_warnings)
gtest_discover_tests(test_plant DISCOVERY_TIMEOUT 60)
