# The identification run (firmware/identify/, tools/commission, docs/commissioning.md): the state
# machine, protection during the run, and the identified values against the plant's truth on
# three zoo motors, with teeth (a plant value moved by 10 % moves the identified one as much).
add_executable(test_commission test_commission.cpp)
target_link_libraries(test_commission PRIVATE afo_commission GTest::gtest_main afo_warnings)
target_compile_definitions(test_commission PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_commission DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "commission" TIMEOUT 900)
