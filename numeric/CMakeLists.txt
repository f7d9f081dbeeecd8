add_library(afo_numeric INTERFACE)
target_include_directories(afo_numeric INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
