add_library(wbc_selftest STATIC selftest.cpp)
add_library(wbc::selftest ALIAS wbc_selftest)
target_include_directories(wbc_selftest PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_selftest PUBLIC wbc::board_interface PRIVATE wbc::warnings)

wbc_add_gtest(selftest_format_test SOURCES selftest_format_test.cpp LIBS wbc::selftest wbc::board_host)
wbc_add_gtest(test_environment_test SOURCES test_environment_test.cpp)
if(TARGET test_environment_test)
  # On this test alone: a build path in every test's flags would defeat ccache
  # across checkouts (WbcPlatform.cmake).
  target_compile_definitions(test_environment_test PRIVATE WBC_TEST_TMP_DIR="${WBC_TEST_TMP_DIR}")
endif()

# Proof that the Cortex-M4 harness can fail: three images that misbehave in
# three ways, each of which must come out of scripts/qemu-m4.sh as a failure
# with its own exit code: 1 for a failed check; 124 for a hang killed by the
# timeout; 131 for a fault (an undefined instruction is a UsageFault, which
# escalates to HardFault, exception 3, while UsageFault is not enabled, and
# the board exits with 128 + 3).
if(WBC_BAREMETAL AND WBC_BUILD_TESTS)
  foreach(proof IN ITEMS FAILED_CHECK:1 HANG:124 FAULT:131)
    string(REPLACE ":" ";" pair "${proof}")
    list(GET pair 0 kind)
    list(GET pair 1 expected_code)
    string(TOLOWER "${kind}" lower)
    set(image harness_proof_${lower})
    add_executable(${image} harness_proof_selftest.cpp)
    target_compile_definitions(${image} PRIVATE WBC_PROOF_${kind})
    target_link_libraries(${image} PRIVATE wbc::selftest wbc::board_qemu_mps2_an386 wbc::warnings)
    set_target_properties(${image} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${WBC_TEST_OUTPUT_DIR}" SUFFIX ".elf")
    add_test(NAME harness_reports_${lower}
             COMMAND "${PROJECT_SOURCE_DIR}/scripts/expect-exit.sh" ${expected_code}
                     "${PROJECT_SOURCE_DIR}/scripts/qemu-m4.sh" $<TARGET_FILE:${image}>)
    set_tests_properties(harness_reports_${lower} PROPERTIES LABELS "harness" TIMEOUT 30
                         ENVIRONMENT "WBC_QEMU_TIMEOUT=3")
  endforeach()
endif()

if(NOT WBC_BAREMETAL)
  add_library(wbc_allocation_counter STATIC allocation_counter.cpp)
  add_library(wbc::allocation_counter ALIAS wbc_allocation_counter)
  target_include_directories(wbc_allocation_counter PUBLIC "${PROJECT_SOURCE_DIR}")
  target_link_libraries(wbc_allocation_counter PRIVATE wbc::warnings)
  wbc_add_gtest(allocation_counter_test SOURCES allocation_counter_test.cpp
                LIBS wbc::allocation_counter wbc::eigen)
endif()
