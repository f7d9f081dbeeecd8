# The estimator's laws against their closed forms and the machine model, linked against
# afo_estimator alone (the product: stabilised gain, decoupled Rs law); the research options
# (estimator/research: the other gain designs, the Popov law) in a target of their own.
afo_unit_test(test_estimator_laws afo_estimator
  test_observer_model.cpp test_speed_adaptation.cpp test_rs_adaptation.cpp test_observer_gain.cpp
  test_adaptive_flux_observer.cpp)
afo_unit_test(test_estimator_research afo_estimator_research test_research_laws.cpp)

# The discretisation in the host closed loop (firmware + plant).
add_executable(test_estimator test_discretisation.cpp)
target_link_libraries(test_estimator PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_estimator PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_estimator DISCOVERY_TIMEOUT 60)

# The product's observer gain against its closed form in SI from the scenario's motor
# (docs/equations.md 7.2, 7.3), through make_drive_params.
add_executable(test_observer_gain test_observer_gain_si.cpp test_saturation_schedule.cpp)
target_link_libraries(test_observer_gain PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_observer_gain PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_observer_gain DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
