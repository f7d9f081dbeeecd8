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

# afodrive-sweep (speed x load grid of closed-loop steady states); afo_sweep is the
# reusable part (tests/sweep).
add_library(afo_sweep STATIC sweep/sweep.cpp)
target_include_directories(afo_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sweep)
target_link_libraries(afo_sweep PUBLIC afo_hal_host PRIVATE afo_warnings)
find_package(Threads REQUIRED)
target_link_libraries(afo_sweep PUBLIC Threads::Threads)
add_executable(afodrive-sweep sweep/afodrive_sweep.cpp)
target_link_libraries(afodrive-sweep PRIVATE afo_sweep CLI11::CLI11 afo_warnings)
target_compile_definitions(afodrive-sweep PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# afodrive-zoo (the standard scenario set on every motor of a folder); afo_zoo is the reusable
# part (tests/zoo).
add_library(afo_zoo STATIC zoo/zoo.cpp zoo/transplant.cpp)
target_include_directories(afo_zoo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/zoo)
target_link_libraries(afo_zoo PUBLIC afo_hal_host PRIVATE afo_warnings)
add_executable(afodrive-zoo zoo/afodrive_zoo.cpp)
target_link_libraries(afodrive-zoo PRIVATE afo_zoo CLI11::CLI11 Threads::Threads afo_warnings)

# afodrive-commission (the identification run against the plant's truth); afo_commission is the
# reusable part (tests/commission).
add_library(afo_commission STATIC commission/commission.cpp)
target_include_directories(afo_commission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/commission)
target_link_libraries(afo_commission PUBLIC afo_zoo PRIVATE afo_warnings)
add_executable(afodrive-commission commission/afodrive_commission.cpp)
target_link_libraries(afodrive-commission PRIVATE afo_commission CLI11::CLI11 afo_warnings)
target_compile_definitions(afodrive-commission PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The programs' entry points parse their options (CLI11's templates are most of their compile time)
# and call the libraries above, which keep the build type's -O3 and do the work: compiled at -O1,
# each entry point takes about 60 % of the time (docs/performance.md section 8).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set_source_files_properties(hil/afodrive_hil.cpp bench/afodrive_bench.cpp trace/afodrive_trace.cpp
                              replay/afodrive_replay.cpp sweep/afodrive_sweep.cpp zoo/afodrive_zoo.cpp
                              commission/afodrive_commission.cpp
                              PROPERTIES COMPILE_OPTIONS -O1)
endif()
