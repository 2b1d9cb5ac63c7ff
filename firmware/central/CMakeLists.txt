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

# The default robot's configuration (CAN layout + whole-body setup): built in
# from the checked-in configuration image (boards/default_robot/generated/,
# written by wbc-config-gen), so every build, the cross builds included,
# runs the whole-body pipeline without a YAML reader (docs/configuration.md).
add_library(wbc_central_default_robot STATIC default_robot_config.cpp)
add_library(wbc::central_default_robot ALIAS wbc_central_default_robot)
target_link_libraries(wbc_central_default_robot PUBLIC wbc::central_whole_body
                      PRIVATE wbc::default_robot_config_image wbc::warnings)

add_executable(wbc-central central_main.cpp)
target_link_libraries(wbc-central PRIVATE wbc::central wbc::central_default_robot wbc::socketcan wbc::warnings)
if(WBC_HOST_TOOLS)
  # The same configuration from the YAML files (--config, --controller-config).
  add_library(wbc_central_default_robot_yaml STATIC default_robot_config_yaml.cpp)
  add_library(wbc::central_default_robot_yaml ALIAS wbc_central_default_robot_yaml)
  target_link_libraries(wbc_central_default_robot_yaml
    PUBLIC wbc::central_whole_body PRIVATE wbc::central_whole_body_yaml wbc::can_config_yaml yaml-cpp wbc::warnings)
  target_link_libraries(wbc-central PRIVATE wbc::central_default_robot_yaml)
  target_compile_definitions(wbc-central PRIVATE WBC_CENTRAL_HAS_YAML)

  # The generator of the built-in image and its regeneration target:
  #   cmake --build <host build dir> --target default_robot_config_image
  add_executable(wbc-config-gen tools/wbc_config_gen.cpp)
  target_link_libraries(wbc-config-gen PRIVATE wbc::central_default_robot_yaml wbc::warnings)
  set(WBC_DEFAULT_ROBOT_CONFIG_ARGS
      --robot ${PROJECT_SOURCE_DIR}/boards/default_robot/robot.yaml
      --controller ${PROJECT_SOURCE_DIR}/boards/default_robot/controller.yaml)
  set(WBC_DEFAULT_ROBOT_CONFIG_IMAGE ${PROJECT_SOURCE_DIR}/boards/default_robot/generated/default_robot_config_image.cpp)
  add_custom_target(default_robot_config_image
    COMMAND wbc-config-gen ${WBC_DEFAULT_ROBOT_CONFIG_ARGS} --out ${WBC_DEFAULT_ROBOT_CONFIG_IMAGE}
    COMMENT "Regenerating the default robot's configuration image from robot.yaml and controller.yaml"
    VERBATIM)
endif()

wbc_add_gtest(central_cycle_test SOURCES test/central_cycle_test.cpp LIBS wbc::central wbc::allocation_counter)
wbc_add_gtest(central_fault_monitor_test SOURCES test/fault_monitor_test.cpp LIBS wbc::central)
wbc_add_gtest(central_posture_hold_test SOURCES test/posture_hold_controller_test.cpp
              LIBS wbc::central_posture_hold wbc::allocation_counter)
wbc_add_gtest(central_rt_loop_test SOURCES test/rt_loop_test.cpp LIBS wbc::central)
# The image format and field walk on small structs, and the built-in image
# decoded on this target (its schema as this compiler lays the structs out).
wbc_add_gtest(central_config_image_test SOURCES test/config_image_test.cpp LIBS wbc::central_default_robot)
if(WBC_HOST_TOOLS)
  # The built-in configuration equals the one the YAML loaders read, member by member.
  wbc_add_gtest(central_default_robot_config_test SOURCES test/default_robot_config_test.cpp
                LIBS wbc::central_default_robot wbc::central_default_robot_yaml)
  if(TARGET central_default_robot_config_test)
    target_compile_definitions(central_default_robot_config_test PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()
if(WBC_BUILD_TESTS)
  # The executable itself, briefly, on the virtual robot (any target with an
  # emulator): the bench layout with the placeholder controller, then the
  # default: the whole-body pipeline from the built-in configuration (the
  # only configuration a cross build has; 50 cycles keep it short under qemu).
  add_test(NAME central_runs_on_virtual_robot COMMAND wbc-central --cycles 200 --no-mlock --bench)
  set_tests_properties(central_runs_on_virtual_robot PROPERTIES LABELS "unit" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "joints fresh 6 of 6")
  add_test(NAME central_whole_body_built_in_config COMMAND wbc-central --cycles 50 --no-mlock)
  set_tests_properties(central_whole_body_built_in_config PROPERTIES LABELS "unit" TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "built-in configuration.*IMU over CAN.*joints fresh 30 of 30.*sensor frames accepted [1-9][0-9]+, rejected 0. IMU valid.*whole-body ticks 50, ")
  if(WBC_HOST_TOOLS AND NOT WBC_SANITIZED_BUILD)  # end-to-end CLI runs: host preset only (WbcPlatform.cmake)
    # The whole-body pipeline from the default robot's files on the virtual
    # robot (its joints are independent plants, not a standing humanoid: this
    # checks the start-up/config path and the cycle with the sensor boards).
    add_test(NAME central_whole_body_on_virtual_robot
             COMMAND wbc-central --cycles 100 --no-mlock --controller whole_body
                     --config ${PROJECT_SOURCE_DIR}/boards/default_robot/robot.yaml
                     --controller-config ${PROJECT_SOURCE_DIR}/boards/default_robot/controller.yaml)
    set_tests_properties(central_whole_body_on_virtual_robot PROPERTIES LABELS "unit" TIMEOUT 120
                         PASS_REGULAR_EXPRESSION "IMU over CAN.*joints fresh 30 of 30.*sensor frames accepted [1-9][0-9]+, rejected 0. IMU valid")
  endif()
  if(WBC_HOST_TOOLS)
    # The checked-in image is what the generator writes from the files now.
    add_test(NAME central_default_robot_config_image_is_fresh
             COMMAND wbc-config-gen ${WBC_DEFAULT_ROBOT_CONFIG_ARGS} --check ${WBC_DEFAULT_ROBOT_CONFIG_IMAGE})
    set_tests_properties(central_default_robot_config_image_is_fresh PROPERTIES LABELS "unit" TIMEOUT 60)
    # ... and that check fails when a file changed: a copy of controller.yaml
    # with another force_loop_kp (1 put before its value) against the checked-in image.
    set(_wbc_controller_yaml ${PROJECT_SOURCE_DIR}/boards/default_robot/controller.yaml)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_wbc_controller_yaml})
    file(READ ${_wbc_controller_yaml} _wbc_controller_text)
    string(REPLACE "force_loop_kp: " "force_loop_kp: 1" _wbc_controller_text "${_wbc_controller_text}")
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/controller_changed_gain.yaml "${_wbc_controller_text}")
    add_test(NAME central_default_robot_config_image_stale_is_refused
             COMMAND wbc-config-gen --robot ${PROJECT_SOURCE_DIR}/boards/default_robot/robot.yaml
                     --controller ${CMAKE_CURRENT_BINARY_DIR}/controller_changed_gain.yaml
                     --check ${WBC_DEFAULT_ROBOT_CONFIG_IMAGE})
    set_tests_properties(central_default_robot_config_image_stale_is_refused PROPERTIES LABELS "unit" TIMEOUT 60
                         PASS_REGULAR_EXPRESSION "differs from what .* give now: regenerate it")
    # An image file on the board (--config-image): written by the generator,
    # run by wbc-central; a file that is not an image is refused by name.
    add_test(NAME central_config_image_file_written
             COMMAND wbc-config-gen ${WBC_DEFAULT_ROBOT_CONFIG_ARGS} --binary ${CMAKE_CURRENT_BINARY_DIR}/default_robot.wbci)
    set_tests_properties(central_config_image_file_written PROPERTIES LABELS "unit" TIMEOUT 60
                         FIXTURES_SETUP central_config_image_file)
    add_test(NAME central_whole_body_from_image_file
             COMMAND wbc-central --cycles 20 --no-mlock --config-image ${CMAKE_CURRENT_BINARY_DIR}/default_robot.wbci)
    set_tests_properties(central_whole_body_from_image_file PROPERTIES LABELS "unit" TIMEOUT 60
                         FIXTURES_REQUIRED central_config_image_file
                         PASS_REGULAR_EXPRESSION "configuration image .*default_robot.wbci.*joints fresh 30 of 30.*whole-body ticks 20, ")
    add_test(NAME central_refuses_a_file_that_is_no_image
             COMMAND wbc-central --cycles 1 --no-mlock --config-image ${PROJECT_SOURCE_DIR}/boards/default_robot/robot.yaml)
    set_tests_properties(central_refuses_a_file_that_is_no_image PROPERTIES LABELS "unit" TIMEOUT 60
                         PASS_REGULAR_EXPRESSION "wbc-central: .*robot.yaml: config image: bad magic")
  endif()
  if(WBC_HOST_TOOLS)
    # Without CAN sockets (this machine, CI) the SocketCAN path refuses with the bus's name.
    add_test(NAME central_socketcan_refuses_missing_interface
             COMMAND wbc-central --cycles 1 --no-mlock --bus socketcan --config ${PROJECT_SOURCE_DIR}/boards/default_robot/robot.yaml
                     --controller-config ${PROJECT_SOURCE_DIR}/boards/default_robot/controller.yaml)
    set_tests_properties(central_socketcan_refuses_missing_interface PROPERTIES LABELS "unit" TIMEOUT 60
                         PASS_REGULAR_EXPRESSION "wbc-central: bus can0: ")
  endif()
endif()
add_subdirectory(whole_body)
