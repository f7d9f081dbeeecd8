# The docs against the code: the file formats' keys and defaults, the programs, the trace columns.
add_executable(test_docs test_file_formats.cpp test_doc_lists.cpp doc_tables.cpp fingerprint.cpp)
target_link_libraries(test_docs PRIVATE afo_hal_host afo_design GTest::gtest_main afo_warnings)
target_compile_definitions(test_docs PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_docs DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
