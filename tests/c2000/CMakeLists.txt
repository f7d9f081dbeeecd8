# hal/c2000 on the host: TI's cl2000 and C2000Ware are not available here, so the C2000 HAL, the
# target main (all four build levels) and the ISR instantiation Drive<float>::on_pwm_interrupt
# <C2000Hal> are compiled - never linked - as C++03 with -pedantic-errors and the target warning
# set (with -Werror) against hal_c2000/driverlib_decl.h, a declaration-only header of the
# driverlib API the HAL uses.
set(AFO_C2000_DIR ${CMAKE_SOURCE_DIR}/hal/c2000)
foreach(level 1 2 3 4)
  set(t afo_c2000_host_check_level${level})
  if(level EQUAL 1)
    add_library(${t} OBJECT ${AFO_C2000_DIR}/src/c2000_hal.cpp ${AFO_C2000_DIR}/src/main.cpp
                cxx03_c2000_check.cpp)
  else()
    add_library(${t} OBJECT ${AFO_C2000_DIR}/src/main.cpp)
  endif()
  set_target_properties(${t} PROPERTIES CXX_STANDARD 98 CXX_EXTENSIONS OFF)
  target_compile_definitions(${t} PRIVATE AFO_C2000_DECL_ONLY=1 AFO_BUILD_LEVEL=${level})
  target_include_directories(${t} PRIVATE ${AFO_C2000_DIR}/include)
  target_link_libraries(${t} PRIVATE afo_firmware afo_target_warnings afo_target_language)
endforeach()

# The objects above are part of `all`; this test fails if they no longer compile.
add_test(NAME c2000_host_compile_check
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target afo_c2000_host_check_level1
          afo_c2000_host_check_level2 afo_c2000_host_check_level3 afo_c2000_host_check_level4)
set_tests_properties(c2000_host_compile_check PROPERTIES RUN_SERIAL TRUE)

# Firmware rules (cmake/check_target_code.cmake) over hal/c2000 alone (tests/firmware checks every
# target directory, this one included).
add_test(NAME firmware_rules_hal_c2000
  COMMAND ${CMAKE_COMMAND} "-DROOTS=${AFO_C2000_DIR}" -P ${CMAKE_SOURCE_DIR}/cmake/check_target_code.cmake)
set_tests_properties(firmware_rules_hal_c2000 PROPERTIES PASS_REGULAR_EXPRESSION "target code clean")
