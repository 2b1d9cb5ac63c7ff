# Whole-body control firmware for humanoid robots.
#
# One source tree, four builds (see CMakePresets.json):
#   host       x86-64 Linux: everything, tests and benchmarks
#   host-asan  the same under AddressSanitizer + UndefinedBehaviorSanitizer
#   aarch64    the central controller target; tests run under qemu-aarch64
#   cortex-m4  the joint controller target; self-test images run under qemu-system-arm
cmake_minimum_required(VERSION 3.25)
project(wbc VERSION 0.1.0 DESCRIPTION "Whole-body QP control firmware for humanoids"
        LANGUAGES C CXX ASM)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
enable_testing()
include(WbcPlatform)   # WBC_BAREMETAL, WBC_HOST_TOOLS, dependencies
include(WbcWarnings)   # wbc::warnings
include(WbcTesting)    # wbc_add_gtest, wbc_add_selftest_image, wbc_add_benchmark

# Executables users run land in <build>/bin (the README's build/host/bin/).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# Dependency direction (README, "Layout"): control and hal know nothing of each
# other; firmware wires them; host_sim and tests may use everything.
add_subdirectory(control)
add_subdirectory(hal)
add_subdirectory(boards)
add_subdirectory(codegen)
add_subdirectory(firmware)
add_subdirectory(host_sim)
if(WBC_HOST_TOOLS)
  add_subdirectory(tools)
endif()
add_subdirectory(tests)
