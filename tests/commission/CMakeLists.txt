# The identification run (firmware/identify/, tools/commission, docs/commissioning.md): the state
# machine, protection during the run, and the identified values against the plant's truth on
# three zoo motors, with teeth (a plant value moved by 10 % moves the identified one as much).
add_executable(test_commission test_commission.cpp)
target_link_libraries(test_commission PRIVATE afo_commission GTest::gtest_main afo_warnings)
target_compile_definitions(test_commission PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set(afo_commission_slow "Commission.SaturationCurveOfTheSaturatedMotor:Commission.NoRotationSkipsTheNoLoadTest")
gtest_discover_tests(test_commission DISCOVERY_TIMEOUT 60 TEST_FILTER "-${afo_commission_slow}"
                     PROPERTIES LABELS "commission" TIMEOUT 900)
# The saturated motor's whole rotating run (45 s optimised, 235 s under the sanitizers) and the
# no-rotation comparison (10 s, 52 s): label "slow" (the sanitizer preset lists them and leaves them
# to the release preset), and a COST so that `ctest -j` starts them first.
gtest_discover_tests(test_commission DISCOVERY_TIMEOUT 60 TEST_FILTER "${afo_commission_slow}"
                     PROPERTIES LABELS "slow" TIMEOUT 900 COST 60)
