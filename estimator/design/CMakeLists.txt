# afodrive-design: observer gains, G(s), Routh-Hurwitz regions, sensitivity, stability
# maps. Host only (Eigen, double). The library is shared by the program and tests/design.
add_library(afo_design STATIC src/analysis.cpp src/design_file.cpp src/gain_design.cpp)
target_include_directories(afo_design PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_design PUBLIC afo_config afo_estimator_research Eigen3::Eigen PRIVATE afo_warnings)

# The program: main.cpp is the command line and the order of the analyses, one function each
# (src/analyses.h).
add_executable(afodrive-design src/main.cpp src/design_output.cpp src/analysis_observer.cpp
               src/analysis_adaptation.cpp src/analysis_maps.cpp src/emit_config.cpp src/low_speed_map.cpp)
target_link_libraries(afodrive-design PRIVATE afo_design afo_hal_host CLI11::CLI11 afo_warnings)
target_compile_definitions(afodrive-design PRIVATE
  AFO_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_design.py"
  AFO_MAP_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/plot_stability_map.py")
# main.cpp parses the options (CLI11) and calls the analyses, which keep -O3: compiled at -O1 it
# takes about 60 % of the time (docs/performance.md section 8).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  set_source_files_properties(src/main.cpp PROPERTIES COMPILE_OPTIONS -O1)
endif()
