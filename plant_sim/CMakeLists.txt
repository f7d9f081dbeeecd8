# plant_sim: the simulated power stage (machine, mechanics, inverter, DC link, sensors, sine
# supply) and its integrators (SUNDIALS CVODE, RK4).
add_library(afo_plant STATIC
  src/machine.cpp
  src/magnetising_branch.cpp
  src/mechanics.cpp
  src/inverter.cpp
  src/dc_link.cpp
  src/sensors.cpp
  src/plant_system.cpp
  src/cvode_integrator.cpp
  src/rk4_integrator.cpp
  src/exact_integrator.cpp
  src/linearised_step.cpp
  src/plant.cpp)
target_include_directories(afo_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(afo_plant
  PUBLIC afo_config
  PRIVATE Eigen3::Eigen SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunnonlinsolfixedpoint afo_warnings)

# Benchmark (not a test): simulated seconds per wall second.
add_executable(afo_bench_plant bench/bench_plant.cpp)
target_link_libraries(afo_bench_plant PRIVATE afo_plant afo_warnings)
