# Fuzz targets (libFuzzer), built with clang as a separate project (see tests/fuzz/fuzz.cmake) and
# run for a bounded time by CTest on a committed seed corpus.
cmake_minimum_required(VERSION 3.22)
project(afodrive_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(AFO_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
find_package(tomlplusplus REQUIRED)
find_package(ZLIB REQUIRED)  # trace.cpp reads compressed traces
find_package(Eigen3 REQUIRED NO_MODULE)  # the design file's header declares the analysis types
set(AFO_PARSER_SOURCES
  ${AFO_ROOT}/config/src/toml_reader.cpp ${AFO_ROOT}/config/src/motor_file.cpp
  ${AFO_ROOT}/config/src/motor_tables.cpp ${AFO_ROOT}/config/src/motor_params.cpp
  ${AFO_ROOT}/config/src/magnetising_curve.cpp
  ${AFO_ROOT}/hal/host/src/scenario.cpp ${AFO_ROOT}/hal/host/src/scenario_profiles.cpp
  ${AFO_ROOT}/hal/host/src/scenario_plant.cpp ${AFO_ROOT}/hal/host/src/scenario_faults.cpp
  ${AFO_ROOT}/hal/host/src/scenario_firmware.cpp ${AFO_ROOT}/hal/host/src/drive_config_io.cpp ${AFO_ROOT}/hal/host/src/trace.cpp
  ${AFO_ROOT}/hal/host/src/fixed_point_check.cpp)
# Sources beyond the parsers that the design and replay entry points need.
set(AFO_FUZZ_DESIGN_SOURCES ${AFO_ROOT}/estimator/design/src/design_file.cpp ${AFO_ROOT}/estimator/design/src/gain_design.cpp)
set(AFO_FUZZ_REPLAY_SOURCES ${AFO_ROOT}/hal/host/src/estimator_replay.cpp ${AFO_ROOT}/hal/host/src/trace_stats.cpp)
# The parsers are compiled once, with the fuzzer's coverage instrumentation and the sanitizers, into
# a static library that every target links (each target differs only in its entry point, src/fuzz_inputs.cpp).
set(AFO_FUZZ_FLAGS -g -O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined)
set(AFO_FUZZ_INCLUDES ${AFO_ROOT}/config/include ${AFO_ROOT}/hal/host/include
  ${AFO_ROOT}/plant_sim/include ${AFO_ROOT}/firmware/include ${AFO_ROOT}/estimator/include ${AFO_ROOT}/estimator/research/include
  ${AFO_ROOT}/estimator/design/include ${AFO_ROOT}/control/include ${AFO_ROOT}/numeric/include ${AFO_ROOT}/hal/include)
add_library(afo_fuzz_parsers STATIC ${AFO_PARSER_SOURCES} ${AFO_FUZZ_DESIGN_SOURCES} ${AFO_FUZZ_REPLAY_SOURCES})
target_include_directories(afo_fuzz_parsers PRIVATE ${AFO_FUZZ_INCLUDES})
target_compile_options(afo_fuzz_parsers PRIVATE ${AFO_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_libraries(afo_fuzz_parsers PUBLIC tomlplusplus::tomlplusplus ZLIB::ZLIB Eigen3::Eigen)
foreach(kind MOTOR SCENARIO TRACE DESIGN REPLAY)
  string(TOLOWER ${kind} name)
  add_executable(fuzz_${name} src/fuzz_inputs.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE AFO_FUZZ_${kind}=1)
  target_include_directories(fuzz_${name} PRIVATE ${AFO_FUZZ_INCLUDES})
  target_compile_options(fuzz_${name} PRIVATE ${AFO_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE afo_fuzz_parsers)
endforeach()
