# Fault injection: one scenario per [[fault]] kind (scenarios/fault_*.toml), checked from its run:
# fault code, detection time (docs/reliability.md), PWM off and currents bounded after the trip,
# no non-finite value; and the reader's rejections of bad [[fault]] tables.
add_executable(test_faults test_faults.cpp)
target_link_libraries(test_faults PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_faults PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_faults DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "faults")

# Rs thermal drift: the ideal variant in every preset; the realistic 60 s switching run carries the
# label "slow", which the sanitizer test preset excludes (CMakePresets.json; several minutes
# there) and `make test` lists as not run by that preset.
add_executable(test_rs_thermal_drift test_rs_thermal_drift.cpp)
target_link_libraries(test_rs_thermal_drift PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_rs_thermal_drift PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_rs_thermal_drift TEST_FILTER "-RsThermalDrift.Realistic*" DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "faults" TIMEOUT 900)
gtest_discover_tests(test_rs_thermal_drift TEST_FILTER "RsThermalDrift.Realistic*" DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "slow" TIMEOUT 900)  # one label: a list does not survive discovery

# The ISR deadline of firmware/isr.h with a scripted tick counter (step and exit checks, wrap).
add_executable(test_isr_deadline test_isr_deadline.cpp)
target_link_libraries(test_isr_deadline PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_isr_deadline PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_isr_deadline DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "faults")

# One test per fault code at the level of drive_step (float and Q24): the smallest input that
# trips each code and the nearest that does not (tools/mutation/mutate.py removes each detection).
add_executable(test_fault_codes test_fault_codes.cpp)
target_link_libraries(test_fault_codes PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_fault_codes PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_fault_codes DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "faults")

# The ISR returns within its budget for any input (float and Q24, every state): the firmware on
# a scalar that counts its operations (counted_scalar.h), fed hostile inputs from a recorded run.
add_executable(test_isr_any_input test_isr_any_input.cpp)
target_link_libraries(test_isr_any_input PRIVATE afo_pil_recorder GTest::gtest_main afo_warnings)
target_compile_definitions(test_isr_any_input PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_isr_any_input DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "faults" TIMEOUT 900)
