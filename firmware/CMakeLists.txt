# The only layer that includes both the HAL interface and the math.
add_library(afo_firmware INTERFACE)
target_include_directories(afo_firmware INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_firmware INTERFACE afo_estimator afo_control afo_hal_interface)
