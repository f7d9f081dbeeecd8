# hal/host: the HAL implemented over plant_sim, the closed-loop runner, scenario files and traces.
# This is the only place where firmware and plant meet.
add_library(afo_hal_host STATIC src/host_hal.cpp src/host_drive.cpp src/hil_simulation.cpp src/scenario.cpp src/scenario_profiles.cpp src/scenario_plant.cpp src/scenario_faults.cpp src/scenario_firmware.cpp src/drive_config_io.cpp src/trace.cpp src/trace_stats.cpp src/trace_compare.cpp src/estimator_replay.cpp src/fixed_point_check.cpp)
target_include_directories(afo_hal_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_hal_host PUBLIC afo_firmware afo_estimator_research afo_plant afo_config PRIVATE afo_warnings)
