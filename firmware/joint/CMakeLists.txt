# Joint-board firmware: the joint loop (joint_board.cpp), one source for the
# host (virtual boards, tests) and the Cortex-M4 image.
add_library(wbc_joint_firmware STATIC joint_board.cpp joint_app.cpp)
add_library(wbc::joint_firmware ALIAS wbc_joint_firmware)
target_include_directories(wbc_joint_firmware PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_joint_firmware PUBLIC wbc::protocol wbc::control_joint wbc::hal
                      PRIVATE wbc::warnings wbc::firmware_flags)
# Bit-exact host vs Cortex-M4: GCC contracts a*b+c into a fused multiply-add
# by default in C++ where the target has one (the M4's VFMA; x86-64 without
# -mfma has none), which rounds once instead of twice.
target_compile_options(wbc_joint_firmware PUBLIC -ffp-contract=off)

wbc_add_gtest(joint_board_safety_test SOURCES test/joint_board_safety_test.cpp
              LIBS wbc::joint_firmware wbc::sim_plant wbc::allocation_counter)
wbc_add_gtest(joint_board_tracking_test SOURCES test/joint_board_tracking_test.cpp
              LIBS wbc::joint_firmware wbc::sim_plant)

# Replay: the host records (and checks the committed trace), the image replays.
if(NOT WBC_BAREMETAL)
  wbc_add_gtest(joint_replay_test SOURCES test/joint_replay_test.cpp
                LIBS wbc::joint_firmware wbc::virtual_can wbc::sim_plant)
  if(TARGET joint_replay_test)
    target_compile_definitions(joint_replay_test PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()
wbc_add_selftest_image(joint_replay_selftest SOURCES test/joint_replay_selftest.cpp LIBS wbc::joint_firmware)

# The application image and its budgets (Cortex-M4 only): 128 KiB flash and
# 32 KiB RAM including the stack, read from the linked image's sections; the
# tick's instruction count and stack depth measured under QEMU -icount.
if(WBC_BAREMETAL)
  add_executable(joint_firmware m4/main.cpp)
  target_link_libraries(joint_firmware PRIVATE wbc::joint_firmware wbc::board_qemu_mps2_an386 wbc::warnings)
  set_target_properties(joint_firmware PROPERTIES SUFFIX ".elf")
  if(WBC_BUILD_TESTS)
    add_test(NAME joint_firmware_runs COMMAND "${PROJECT_SOURCE_DIR}/scripts/qemu-m4.sh" $<TARGET_FILE:joint_firmware>)
    set_tests_properties(joint_firmware_runs PROPERTIES LABELS "selftest" TIMEOUT 60 ENVIRONMENT "WBC_QEMU_TIMEOUT=60")
    add_test(NAME joint_firmware_image_budget
             COMMAND ${CMAKE_COMMAND} -DSIZE=${CMAKE_SIZE} -DIMAGE=$<TARGET_FILE:joint_firmware>
                     -DFLASH_LIMIT=131072 -DRAM_LIMIT=32768 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_image_budget.cmake")
    set_tests_properties(joint_firmware_image_budget PROPERTIES LABELS "budget" TIMEOUT 30)

    add_executable(joint_tick_budget_selftest test/joint_tick_budget_selftest.cpp)
    target_link_libraries(joint_tick_budget_selftest PRIVATE wbc::joint_firmware wbc::selftest
                          wbc::board_qemu_mps2_an386 wbc::warnings)
    set_target_properties(joint_tick_budget_selftest PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${WBC_TEST_OUTPUT_DIR}"
                          SUFFIX ".elf")
    # -icount shift=0: one instruction per nanosecond of virtual time, so
    # SysTick counts instructions, identically on every run.
    add_test(NAME joint_tick_budget
             COMMAND "${PROJECT_SOURCE_DIR}/scripts/qemu-m4.sh" $<TARGET_FILE:joint_tick_budget_selftest>
                     -icount shift=0)
    set_tests_properties(joint_tick_budget PROPERTIES LABELS "budget" TIMEOUT 60 ENVIRONMENT "WBC_QEMU_TIMEOUT=60")
  endif()
endif()
