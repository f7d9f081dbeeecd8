# Firmware rules (docs/firmware.md): cmake/check_target_code.cmake over every target-side
# directory, and the checker's teeth: one fixture per rejected construct, each of which must be
# reported by file and rule, and one file of allowed constructs that must be clean.
set(AFO_TARGET_CODE_ROOTS
  ${CMAKE_SOURCE_DIR}/numeric ${CMAKE_SOURCE_DIR}/estimator ${CMAKE_SOURCE_DIR}/control ${CMAKE_SOURCE_DIR}/firmware
  ${CMAKE_SOURCE_DIR}/hal/include ${CMAKE_SOURCE_DIR}/hal/cortex_m ${CMAKE_SOURCE_DIR}/hal/c2000)
set(AFO_HOST_ONLY_UNDER_TARGET ${CMAKE_SOURCE_DIR}/estimator/design)  # afodrive-design: Eigen, double
add_test(NAME firmware_rules_target_code
  COMMAND ${CMAKE_COMMAND} "-DROOTS=${AFO_TARGET_CODE_ROOTS}" "-DEXCLUDE=${AFO_HOST_ONLY_UNDER_TARGET}"
          -P ${CMAKE_SOURCE_DIR}/cmake/check_target_code.cmake)
set_tests_properties(firmware_rules_target_code PROPERTIES PASS_REGULAR_EXPRESSION "target code clean")

# One test per fixture: its first line names the rule it breaks.
file(GLOB bad_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/bad/*.h)
set(n_bad 0)
foreach(fixture IN LISTS bad_fixtures)
  file(STRINGS ${fixture} head LIMIT_COUNT 1)
  if(NOT head MATCHES "with rule \"([^\"]+)\"")
    message(FATAL_ERROR "${fixture}:1: the first line must say: with rule \"RULE\"")
  endif()
  set(rule "${CMAKE_MATCH_1}")
  get_filename_component(name ${fixture} NAME_WE)
  add_test(NAME firmware_rules_rejects_${name}
    COMMAND ${CMAKE_COMMAND} "-DROOTS=${fixture}" -P ${CMAKE_SOURCE_DIR}/cmake/check_target_code.cmake)
  string(REGEX REPLACE "([.+*?()^$])" "\\\\\\1" fixture_re "${fixture}")
  set_tests_properties(firmware_rules_rejects_${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${fixture_re}:[0-9]+: ${rule}:")
  math(EXPR n_bad "${n_bad} + 1")
endforeach()
# All fixtures at once: every one of them reported.
add_test(NAME firmware_rules_checker_catches_violations
  COMMAND ${CMAKE_COMMAND} "-DROOTS=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/bad" -P ${CMAKE_SOURCE_DIR}/cmake/check_target_code.cmake)
set_tests_properties(firmware_rules_checker_catches_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "firmware-rule violation\\(s\\) in ${n_bad} of ${n_bad} file\\(s\\)")
add_test(NAME firmware_rules_accepts_allowed_constructs
  COMMAND ${CMAKE_COMMAND} "-DROOTS=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/good" -P ${CMAKE_SOURCE_DIR}/cmake/check_target_code.cmake)
set_tests_properties(firmware_rules_accepts_allowed_constructs PROPERTIES PASS_REGULAR_EXPRESSION "target code clean")

# The compiler's share: the flags of the target-code compile checks (afo_target_language,
# afo_target_warnings) reject each fixture of fixtures/compile_fail with the message its first line
# names (g++ for the release preset, clang for the sanitizer preset: a line may name one message per
# compiler, `"A" (g++) or "B" (clang)`; the compiler's error must carry one of them).
file(GLOB compile_fail_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/compile_fail/*.cpp)
foreach(fixture IN LISTS compile_fail_fixtures)
  file(STRINGS ${fixture} head LIMIT_COUNT 1)
  if(NOT head MATCHES "must not compile: (\"[^\"]+\".*)$")
    message(FATAL_ERROR "${fixture}:1: the first line must say: must not compile: \"MESSAGE\"")
  endif()
  string(REGEX MATCHALL "\"[^\"]+\"" quoted "${CMAKE_MATCH_1}")
  set(alternatives "")
  foreach(q IN LISTS quoted)
    string(REGEX REPLACE "^\"(.*)\"$" "\\1" message "${q}")
    string(REGEX REPLACE "([.+*?()^$-])" "\\\\\\1" message_re "${message}")
    list(APPEND alternatives "${message_re}")
  endforeach()
  list(JOIN alternatives "|" message_re)
  get_filename_component(name ${fixture} NAME_WE)
  add_test(NAME firmware_rules_compiler_rejects_${name}
    COMMAND ${CMAKE_CXX_COMPILER} -fsyntax-only
            "$<TARGET_PROPERTY:afo_target_language,INTERFACE_COMPILE_OPTIONS>"
            "$<TARGET_PROPERTY:afo_target_warnings,INTERFACE_COMPILE_OPTIONS>" ${fixture}
    COMMAND_EXPAND_LISTS)
  set_tests_properties(firmware_rules_compiler_rejects_${name} PROPERTIES PASS_REGULAR_EXPRESSION "error:.*(${message_re})")
endforeach()
