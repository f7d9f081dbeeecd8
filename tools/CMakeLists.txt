# Host programs.
add_executable(afodrive-hil hil/afodrive_hil.cpp)
target_link_libraries(afodrive-hil PRIVATE afo_hal_host CLI11::CLI11 afo_warnings)
target_compile_definitions(afodrive-hil PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(afodrive-bench bench/afodrive_bench.cpp)
target_link_libraries(afodrive-bench PRIVATE afo_hal_host CLI11::CLI11 afo_warnings)
target_compile_definitions(afodrive-bench PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(afodrive-trace trace/afodrive_trace.cpp)
target_link_libraries(afodrive-trace PRIVATE afo_hal_host CLI11::CLI11 afo_warnings)
target_compile_definitions(afodrive-trace PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(afodrive-replay replay/afodrive_replay.cpp)
target_link_libraries(afodrive-replay PRIVATE afo_hal_host CLI11::CLI11 afo_warnings)
