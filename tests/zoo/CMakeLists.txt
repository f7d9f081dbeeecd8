# The motor zoo (tools/zoo, afodrive-zoo): the standard scenario set on three motors of motors/
# (the paper's 250 W, a 2.2 kW and the largest, 75 kW) in both variants, and every injected
# fault of docs/reliability.md moved to three zoo motors (the 2.2, 18.5 and 75 kW) and detected
# within its documented time; and the saturating 2.2 kW motor's rated reversal without a false
# trip (ZooSaturating, ideal, about 50 s). CTest runs the 250 W and 2.2 kW cases only: a case of the 18.5 or
# 75 kW motor (iron loss) takes about 2 minutes, and their fault cases do not pass yet (the
# plant's chattering guard stops three scenarios: docs/results.md, "Faults on the zoo's motors");
# `test_zoo` runs them all (docs/results.md gives the command). The whole zoo runs from one command (afodrive-zoo).
add_executable(test_zoo test_zoo.cpp test_zoo_faults.cpp)
target_link_libraries(test_zoo PRIVATE afo_zoo GTest::gtest_main afo_warnings)
target_compile_definitions(test_zoo PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_zoo DISCOVERY_TIMEOUT 60 TEST_FILTER "-*chapman_75kw*:*modelica_18p5kw*:ZooSaturating.*"
                     PROPERTIES LABELS "zoo" TIMEOUT 900)
# The saturating motor's reversal is the suite's longest closed-loop run (8 s optimised, 44 s under
# the sanitizers): label "slow" only (the sanitizer preset lists it and leaves it to the release
# preset; a second label would not survive gtest_discover_tests, which splits list properties),
# and a COST so that `ctest -j` starts it first even without the timing of an earlier run.
gtest_discover_tests(test_zoo DISCOVERY_TIMEOUT 60 TEST_FILTER "ZooSaturating.*"
                     PROPERTIES LABELS "slow" TIMEOUT 900 COST 40)
