add_executable(test_plant test_plant.cpp)
target_link_libraries(test_plant PRIVATE afo_plant GTest::gtest_main afo_warnings)
gtest_discover_tests(test_plant DISCOVERY_TIMEOUT 60)

# The exact method against tight CVODE on the afodrive-bench cases (closed loop recorded, then replayed).
add_executable(test_exact_accuracy test_exact_accuracy.cpp)
target_include_directories(test_exact_accuracy PRIVATE ${CMAKE_SOURCE_DIR}/tools/bench)
target_link_libraries(test_exact_accuracy PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_exact_accuracy PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_exact_accuracy DISCOVERY_TIMEOUT 60)

add_executable(test_plant_exact test_plant_exact.cpp)
target_link_libraries(test_plant_exact PRIVATE afo_plant GTest::gtest_main afo_warnings)
gtest_discover_tests(test_plant_exact DISCOVERY_TIMEOUT 60)

# Saturation, iron loss, friction and windage, temperature, DOL of a zoo motor (closed forms).
add_executable(test_plant_physics test_plant_physics.cpp)
target_link_libraries(test_plant_physics PRIVATE afo_plant GTest::gtest_main afo_warnings)
target_compile_definitions(test_plant_physics PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_plant_physics DISCOVERY_TIMEOUT 60)

# The plant's scenario tables ([supply], [winding_temperature]) through the reader and the runner.
add_executable(test_scenario_supply test_scenario_supply.cpp)
target_link_libraries(test_scenario_supply PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_scenario_supply PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_scenario_supply DISCOVERY_TIMEOUT 60)

# The exact method on the saturated and iron-loss forms against tight CVODE (the zoo's motors).
# Label "slow" (the sanitizer preset excludes it): the CVODE rtol 1e-9 replays of the stiff
# iron-loss form take 10-30 s each in release.
add_executable(test_exact_forms test_exact_forms.cpp)
target_link_libraries(test_exact_forms PRIVATE afo_zoo GTest::gtest_main afo_warnings)
target_compile_definitions(test_exact_forms PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_exact_forms DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "slow" TIMEOUT 600)
