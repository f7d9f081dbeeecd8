# Control blocks see the numeric core and nothing else.
add_library(afo_control INTERFACE)
target_include_directories(afo_control INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_control INTERFACE afo_numeric)
