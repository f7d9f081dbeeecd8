cmake_minimum_required(VERSION 3.22)
project(afodrive VERSION 0.1.0 LANGUAGES C CXX)

# afodrive: sensorless IFOC induction-motor drive firmware (Zaky 2009 adaptive flux observer)
# and the host tools that prove it. See docs/architecture.md for the layering enforced here.

option(AFO_HOST_TOOLS "Build host plant, tools and tests (off for target builds)" ON)
option(AFO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The fuzz targets are built with clang's sanitizers whatever the preset, and the Cortex-M4F images
# are not instrumented: the sanitizer preset turns both off rather than build and run them twice.
option(AFO_FUZZ "Build the libFuzzer targets (clang) and run them in the test suite" ON)
option(AFO_PIL "Build the Cortex-M4F images and run the processor-in-the-loop tests (QEMU)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AfoWarnings)

if(AFO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(AFO_HOST_TOOLS)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunnonlinsolfixedpoint)
  find_package(tomlplusplus REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(GTest REQUIRED)
  find_package(Threads REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()

# --- target-side layers (C++03-compatible, no double, no heap) -------------------------------
add_subdirectory(numeric)     # scalar types, complex, trig, saturation
add_subdirectory(estimator)   # adaptive flux observer, speed and Rs adaptation (links numeric only)
add_subdirectory(control)     # transforms, PI, IFOC, SVPWM (links numeric only)
add_subdirectory(hal)         # HAL interface headers (+ hal/host when host tools are on)
add_subdirectory(firmware)    # ISR glue, state machine, protection, scaling
include(AfoTarget)            # target-only parts (hal/cortex_m with the arm-none-eabi toolchain)

if(AFO_HOST_TOOLS)
  add_subdirectory(config)      # TOML motor/scenario/design files -> typed structs, with file:line:key errors
  add_subdirectory(plant_sim)   # SUNDIALS plant: machine, inverter, sensors, load (never sees firmware)
  add_subdirectory(estimator/research)  # research options of the observer, for the host tools' studies
  add_subdirectory(hal/host)    # binds firmware to plant_sim
  add_subdirectory(estimator/design)  # afodrive-design: observer gains, G(s), Routh-Hurwitz (Eigen, double)
  add_subdirectory(tools)       # afodrive-hil, trace tools
  add_subdirectory(tests)
endif()
