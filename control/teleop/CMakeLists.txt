# Teleoperation (Ivaldi 2019 slides, Penco et al. 2018): the authenticated
# human motion channel, retargeting onto the robot, the LIPM/ZMP correction
# of the commanded CoM, the teleoperation state machine and its task sets.
# Central-controller code (double precision), no heap after start-up; the
# motion file reader/writer is host-only.
if(WBC_BAREMETAL)
  return()
endif()
add_library(wbc_control_teleop STATIC sha256.cpp motion_message.cpp channel.cpp synthetic_motion.cpp retargeting.cpp
                                      step_retargeting.cpp zmp_correction.cpp teleop_state_machine.cpp
                                      teleop_session.cpp)
add_library(wbc::control_teleop ALIAS wbc_control_teleop)
target_include_directories(wbc_control_teleop PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_teleop PUBLIC wbc::eigen wbc::control_qp wbc::control_behaviour PRIVATE wbc::warnings)

wbc_add_gtest(teleop_channel_test SOURCES test/channel_test.cpp
              LIBS wbc::control_teleop wbc::allocation_counter)
wbc_add_gtest(teleop_retarget_test SOURCES test/retarget_test.cpp
              LIBS wbc::control_teleop wbc::allocation_counter)

if(WBC_HOST_TOOLS)
  find_package(yaml-cpp REQUIRED)
  add_library(wbc_teleop_files STATIC motion_file.cpp teleop_config_yaml.cpp)
  add_library(wbc::teleop_files ALIAS wbc_teleop_files)
  target_link_libraries(wbc_teleop_files PUBLIC wbc::control_teleop PRIVATE yaml-cpp wbc::warnings)
  wbc_add_gtest(teleop_motion_test SOURCES test/motion_test.cpp LIBS wbc::teleop_files)
  wbc_add_gtest(teleop_config_test SOURCES test/config_test.cpp LIBS wbc::teleop_files wbc::default_robot_model)
  if(TARGET teleop_config_test)
    target_compile_definitions(teleop_config_test PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()
