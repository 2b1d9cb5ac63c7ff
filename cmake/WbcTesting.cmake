# Test registration, the same verbs on every target:
#   wbc_add_gtest(<name> SOURCES ... [LIBS ...])         host and aarch64 (under qemu-aarch64)
#   wbc_add_selftest_image(<name> SOURCES ... [LIBS ...]) Cortex-M4 image run under qemu-system-arm
#   wbc_add_benchmark(<name> SOURCES ... [LIBS ...])      host only, built, not run by ctest
#
# Test executables go to <build>/tests so <build>/bin holds only user tools.
# Cross-compiled tests run through CMAKE_CROSSCOMPILING_EMULATOR (set by the
# toolchain file), which ctest prepends to the command line.

set(WBC_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/tests")
# ::testing::TempDir() for every gtest ctest runs (TEST_TMPDIR): the build
# tree's own, so that two suites running at once (two checkouts, two presets)
# never write the same file under /tmp.
set(WBC_TEST_TMP_DIR "${CMAKE_BINARY_DIR}/test-tmp/")
file(MAKE_DIRECTORY "${WBC_TEST_TMP_DIR}")

function(wbc_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT WBC_BUILD_TESTS OR WBC_BAREMETAL)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock wbc::warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${WBC_TEST_OUTPUT_DIR}")
  # PRE_TEST discovery: listing the tests of an aarch64 binary needs qemu, so
  # do it when ctest runs, not at every build.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "unit" TIMEOUT 600
                                  ENVIRONMENT "TEST_TMPDIR=${WBC_TEST_TMP_DIR}")
endfunction()

function(wbc_add_selftest_image name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  if(NOT WBC_BUILD_TESTS OR NOT WBC_BAREMETAL)
    return()
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} wbc::selftest wbc::board_qemu_mps2_an386 wbc::warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${WBC_TEST_OUTPUT_DIR}" SUFFIX ".elf")
  # The emulator wrapper kills a hung image after WBC_QEMU_TIMEOUT seconds and
  # fails; ctest's own TIMEOUT is the second line of defence.
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "selftest" TIMEOUT ${ARG_TIMEOUT}
                       ENVIRONMENT "WBC_QEMU_TIMEOUT=${ARG_TIMEOUT}" ${ARG_PROPERTIES})
endfunction()

function(wbc_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT WBC_BUILD_BENCHMARKS)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark wbc::warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
endfunction()
