# Trace files: plain and compressed CSV, the regression columns, afodrive-trace pack and compare.
add_executable(test_trace test_trace_format.cpp)
target_link_libraries(test_trace PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_trace PRIVATE AFO_TRACE_BIN="$<TARGET_FILE:afodrive-trace>")
add_dependencies(test_trace afodrive-trace)
gtest_discover_tests(test_trace DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
