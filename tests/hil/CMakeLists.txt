add_executable(test_hil test_sensored_ifoc.cpp test_dead_time.cpp test_bad_files.cpp test_config_agreement.cpp test_protection.cpp)
target_link_libraries(test_hil PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
# The C2000 configuration and the PIL format are target headers, compared here with the host.
target_include_directories(test_hil PRIVATE ${CMAKE_SOURCE_DIR}/hal/c2000/include ${CMAKE_SOURCE_DIR}/hal/cortex_m/include)
target_compile_definitions(test_hil PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}" AFO_HIL_BIN="$<TARGET_FILE:afodrive-hil>" AFO_DESIGN_BIN="$<TARGET_FILE:afodrive-design>")
add_dependencies(test_hil afodrive-hil afodrive-design)
gtest_discover_tests(test_hil DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "closed_loop")
