# What the firmware may ask of the hardware. Implementations live in hal/host, hal/cortex_m, hal/c2000.
add_library(afo_hal_interface INTERFACE)
target_include_directories(afo_hal_interface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
