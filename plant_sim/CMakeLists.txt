# plant_sim: the simulated power stage (machine, inverter, DC link, sensors, load) on SUNDIALS CVODE.
add_library(afo_plant STATIC src/plant.cpp)
target_include_directories(afo_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_plant
  PUBLIC afo_config
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
          SUNDIALS::sunnonlinsolfixedpoint afo_warnings)

# Benchmark (not a test): simulated seconds per wall second.
add_executable(afo_bench_plant bench/bench_plant.cpp)
target_link_libraries(afo_bench_plant PRIVATE afo_plant afo_warnings)
