# The only layer that includes both the HAL interface and the math.
add_library(afo_firmware INTERFACE)
target_include_directories(afo_firmware INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_firmware INTERFACE afo_estimator afo_control afo_hal_interface)

# The C28x compiler supports only C++03: compile every target-side header at that level, without
# exceptions and RTTI, for the float and for the fixed-point instantiation (control Q24, estimator
# Q27), as part of every build (a violation breaks the build, not just a test).
add_library(afo_firmware_cxx03_check OBJECT check/cxx03_instantiation.cpp check/cxx03_fixed_instantiation.cpp)
set_target_properties(afo_firmware_cxx03_check PROPERTIES CXX_STANDARD 98 CXX_EXTENSIONS OFF)
target_link_libraries(afo_firmware_cxx03_check PRIVATE afo_firmware afo_target_warnings afo_target_language)
