# Firmware rules: the target-side directories contain no double, 8-bit type, heap, exception.
add_test(NAME firmware_rules_target_code
  COMMAND ${CMAKE_COMMAND} "-DROOTS=${CMAKE_SOURCE_DIR}/numeric;${CMAKE_SOURCE_DIR}/estimator/include;${CMAKE_SOURCE_DIR}/control;${CMAKE_SOURCE_DIR}/firmware;${CMAKE_SOURCE_DIR}/hal/include"
          -P ${CMAKE_SOURCE_DIR}/cmake/check_target_code.cmake)
# ... and the checker has teeth: it fails on a fixture full of violations.
add_test(NAME firmware_rules_checker_catches_violations
  COMMAND ${CMAKE_COMMAND} "-DROOTS=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/bad" -P ${CMAKE_SOURCE_DIR}/cmake/check_target_code.cmake)
set_tests_properties(firmware_rules_checker_catches_violations PROPERTIES PASS_REGULAR_EXPRESSION "5 firmware-rule violation")
