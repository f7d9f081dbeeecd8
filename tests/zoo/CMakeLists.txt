# The motor zoo (tools/zoo, afodrive-zoo): the standard scenario set on the paper's 250 W and a
# 2.2 kW motor in both variants, and every injected fault of docs/reliability.md moved to the
# 2.2 kW motor and detected within its documented time. The other zoo motors are not in CTest
# yet: the 18.5 and 75 kW machines have iron loss, whose plant runs on CVODE at about 1x real
# time (9-15 min per test), and the 7.5 kW and the krause 2.2 kW miss limits (docs/results.md,
# "Motor zoo"). The whole zoo runs from one command (docs/results.md).
add_executable(test_zoo test_zoo.cpp test_zoo_faults.cpp)
target_link_libraries(test_zoo PRIVATE afo_zoo GTest::gtest_main afo_warnings)
target_compile_definitions(test_zoo PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_zoo DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "zoo" TIMEOUT 900)
