# Host-side input files (TOML) -> typed, validated structs. Errors name file, line and key.
add_library(afo_config STATIC src/toml_reader.cpp src/motor_file.cpp src/motor_params.cpp
            src/magnetising_curve.cpp src/motor_tables.cpp)
target_include_directories(afo_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_config PUBLIC tomlplusplus::tomlplusplus PRIVATE afo_warnings)
