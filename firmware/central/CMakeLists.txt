# Central firmware (Linux: host and aarch64): the real-time loop, the cycle
# (read states, controller, send commands), and the virtual robot it runs
# against without hardware.
add_library(wbc_central STATIC central_cycle.cpp fault_monitor.cpp rt_loop.cpp virtual_robot.cpp)
add_library(wbc::central ALIAS wbc_central)
target_link_libraries(wbc_central PUBLIC wbc::can_config wbc::joint_firmware wbc::virtual_can wbc::sim_plant
                      PRIVATE wbc::warnings)
find_package(Threads REQUIRED)
target_link_libraries(wbc_central PUBLIC Threads::Threads)

# The interim posture-hold controller for the default robot (its own library:
# the generated model's templates are instantiated in this one file).
add_library(wbc_central_posture_hold STATIC posture_hold_controller.cpp)
add_library(wbc::central_posture_hold ALIAS wbc_central_posture_hold)
target_link_libraries(wbc_central_posture_hold PUBLIC wbc::central wbc::default_robot_model wbc::model_fixed
                      PRIVATE wbc::warnings)

add_executable(wbc-central central_main.cpp)
target_link_libraries(wbc-central PRIVATE wbc::central wbc::socketcan wbc::warnings)
if(WBC_HOST_TOOLS)
  target_link_libraries(wbc-central PRIVATE wbc::can_config_yaml)
  target_compile_definitions(wbc-central PRIVATE WBC_CENTRAL_HAS_YAML)
  # --controller whole_body: the whole-body pipeline (whole_body/) from controller.yaml.
  target_sources(wbc-central PRIVATE central_main_whole_body.cpp)
  target_link_libraries(wbc-central PRIVATE wbc::central_whole_body_yaml yaml-cpp)
  target_compile_definitions(wbc-central PRIVATE WBC_CENTRAL_HAS_WHOLE_BODY)
endif()

wbc_add_gtest(central_cycle_test SOURCES test/central_cycle_test.cpp LIBS wbc::central wbc::allocation_counter)
wbc_add_gtest(central_fault_monitor_test SOURCES test/fault_monitor_test.cpp LIBS wbc::central)
wbc_add_gtest(central_posture_hold_test SOURCES test/posture_hold_controller_test.cpp
              LIBS wbc::central_posture_hold wbc::allocation_counter)
wbc_add_gtest(central_rt_loop_test SOURCES test/rt_loop_test.cpp LIBS wbc::central)
if(WBC_BUILD_TESTS)
  # The executable itself, briefly, on the virtual robot (any target with an emulator).
  add_test(NAME central_runs_on_virtual_robot COMMAND wbc-central --cycles 200 --no-mlock)
  set_tests_properties(central_runs_on_virtual_robot PROPERTIES LABELS "unit" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "joints fresh 6 of 6")
  if(WBC_HOST_TOOLS AND NOT WBC_SANITIZED_BUILD)  # end-to-end CLI runs: host preset only (WbcPlatform.cmake)
    # The whole-body pipeline from the default robot's files on the virtual
    # robot (its joints are independent plants, not a standing humanoid: this
    # checks the start-up/config path and the cycle with the sensor boards).
    add_test(NAME central_whole_body_on_virtual_robot
             COMMAND wbc-central --cycles 100 --no-mlock --controller whole_body
                     --config ${PROJECT_SOURCE_DIR}/boards/default_robot/robot.yaml
                     --controller-config ${PROJECT_SOURCE_DIR}/boards/default_robot/controller.yaml)
    set_tests_properties(central_whole_body_on_virtual_robot PROPERTIES LABELS "unit" TIMEOUT 120
                         PASS_REGULAR_EXPRESSION "IMU over CAN.*joints fresh 30 of 30.*sensor frames accepted [1-9][0-9]+, rejected 0; IMU valid")
  endif()
  if(WBC_HOST_TOOLS)
    # Without CAN sockets (this machine, CI) the SocketCAN path refuses with the bus's name.
    add_test(NAME central_socketcan_refuses_missing_interface
             COMMAND wbc-central --cycles 1 --no-mlock --bus socketcan --config ${PROJECT_SOURCE_DIR}/boards/default_robot/robot.yaml)
    set_tests_properties(central_socketcan_refuses_missing_interface PROPERTIES LABELS "unit" TIMEOUT 60
                         PASS_REGULAR_EXPRESSION "wbc-central: bus can0: ")
  endif()
endif()
add_subdirectory(whole_body)
