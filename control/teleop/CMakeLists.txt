# Teleoperation (Ivaldi 2019 slides, Penco et al. 2018): the authenticated
# human motion channel, retargeting onto the robot, the LIPM/ZMP correction
# of the commanded CoM, the teleoperation state machine and its task sets.
# Central-controller code (double precision), no heap after start-up; the
# motion file reader/writer is host-only.
if(WBC_BAREMETAL)
  return()
endif()
add_library(wbc_control_teleop STATIC sha256.cpp motion_message.cpp channel.cpp)
add_library(wbc::control_teleop ALIAS wbc_control_teleop)
target_include_directories(wbc_control_teleop PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_teleop PUBLIC wbc::eigen wbc::control_qp PRIVATE wbc::warnings)

wbc_add_gtest(teleop_channel_test SOURCES test/channel_test.cpp
              LIBS wbc::control_teleop wbc::allocation_counter)
