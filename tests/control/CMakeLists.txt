# Control blocks (control/) against their closed forms, linked against afo_control alone.
afo_unit_test(test_control afo_control
  test_pi_controller.cpp test_transforms.cpp test_modulator.cpp test_rotor_flux_model.cpp
  test_speed_controller.cpp test_current_controller.cpp test_flux_reference.cpp test_voltage_limit.cpp
  test_encoder_speed.cpp test_current_balance.cpp test_zero_frequency_guard.cpp)

# The speed loop's low-speed schedule, including what make_drive_params derives (needs the
# firmware and the scenario reader).
add_executable(test_speed_schedule test_speed_schedule.cpp)
target_link_libraries(test_speed_schedule PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
gtest_discover_tests(test_speed_schedule DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
target_compile_definitions(test_speed_schedule PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Closed-form checks of the current controller's decoupling and the dead-time compensation.
add_executable(test_control_closed_form test_closed_form.cpp)
target_link_libraries(test_control_closed_form PRIVATE afo_hal_host GTest::gtest_main afo_warnings)
target_compile_definitions(test_control_closed_form PRIVATE AFO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(test_control_closed_form DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
