# Joint-board firmware: the joint loop (joint_board.cpp), one source for the
# host (virtual boards, tests) and the Cortex-M4 image.
add_library(wbc_joint_firmware STATIC joint_board.cpp)
add_library(wbc::joint_firmware ALIAS wbc_joint_firmware)
target_include_directories(wbc_joint_firmware PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_joint_firmware PUBLIC wbc::protocol wbc::control_joint wbc::hal
                      PRIVATE wbc::warnings wbc::firmware_flags)
# Bit-exact host vs Cortex-M4: GCC contracts a*b+c into a fused multiply-add
# by default in C++ where the target has one (the M4's VFMA; x86-64 without
# -mfma has none), which rounds once instead of twice.
target_compile_options(wbc_joint_firmware PUBLIC -ffp-contract=off)

wbc_add_gtest(joint_board_safety_test SOURCES test/joint_board_safety_test.cpp
              LIBS wbc::joint_firmware wbc::sim_plant)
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
