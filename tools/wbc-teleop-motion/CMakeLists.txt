# wbc-teleop-motion: writes a synthetic human motion file (control/teleop
# SyntheticMotion: wave, squat, arms_up, steps, reach_forward).
add_executable(wbc-teleop-motion main.cpp)
target_link_libraries(wbc-teleop-motion PRIVATE wbc::teleop_files wbc::warnings)

# The simulator checks of docs/teleoperation.md, short: a forward reach whose
# retargeted CoM goes past the toes. With the ZMP correction the robot stands
# (and every bad message of --teleop-bad-input is dropped and counted, the
# stream stop is counted, no non-finite command); without it, it falls.
if(WBC_BUILD_TESTS AND NOT WBC_SANITIZED_BUILD AND TARGET wbc-sim AND TARGET wbc::central_whole_body_yaml)  # WbcPlatform.cmake
  set(teleop_reach_motion ${CMAKE_BINARY_DIR}/teleop_reach.motion)
  add_test(NAME teleop_cli_reach_motion
           COMMAND wbc-teleop-motion -o ${teleop_reach_motion} --sequence still:0.5,reach_forward:3.5:1:0.18)
  set_tests_properties(teleop_cli_reach_motion PROPERTIES LABELS "unit" FIXTURES_SETUP teleop_reach_motion)
  add_test(NAME teleop_cli_reach_zmp_on
           COMMAND wbc-sim --scenario teleop_reach --motion ${teleop_reach_motion} --duration 5.5 --teleop-start 0.5
                   --teleop-bad-input --teleop-stop 3.3:0.4 --no-capture --out ${CMAKE_BINARY_DIR}/teleop_cli_reach_on)
  set_tests_properties(teleop_cli_reach_zmp_on PROPERTIES LABELS "unit" TIMEOUT 300 FIXTURES_REQUIRED teleop_reach_motion
    PASS_REGULAR_EXPRESSION "dropped_wrong_size: 1\n.*dropped_bad_tag: 1\n.*dropped_replayed: 1\n.*\n.*dropped_non_finite: 1\n.*dropped_out_of_range: 1\n.*\n.*stream_timeouts: 2\n.*bad_injected: 5\n.*non_finite_commands: 0\n(.|\n)*stood: did not fall")
  add_test(NAME teleop_cli_reach_zmp_off
           COMMAND wbc-sim --scenario teleop_reach --motion ${teleop_reach_motion} --duration 5.5 --teleop-start 0.5
                   --zmp-correction off --no-capture --out ${CMAKE_BINARY_DIR}/teleop_cli_reach_off)
  set_tests_properties(teleop_cli_reach_zmp_off PROPERTIES LABELS "unit" TIMEOUT 300 FIXTURES_REQUIRED teleop_reach_motion
                       PASS_REGULAR_EXPRESSION "FELL at")
  # The operator's four steps in place shift the retargeted CoM 7 cm over one
  # foot and back, in plain double support. The weight split must follow that
  # offset (control/behaviour/support_share.hpp): held at 50 % it asked both
  # soles for CoPs past their edges, the feet slid and turned 32 deg here, and
  # the full slides run fell at 21 s (docs/teleoperation.md).
  set(teleop_steps_motion ${CMAKE_BINARY_DIR}/teleop_steps.motion)
  add_test(NAME teleop_cli_steps_motion
           COMMAND wbc-teleop-motion -o ${teleop_steps_motion} --sequence still:0.5,steps:4.8:4,still:1.5)
  set_tests_properties(teleop_cli_steps_motion PROPERTIES LABELS "unit" FIXTURES_SETUP teleop_steps_motion)
  add_test(NAME teleop_cli_steps_weight_shift
           COMMAND wbc-sim --scenario teleop --motion ${teleop_steps_motion} --duration 9 --teleop-start 0.5
                   --no-capture --out ${CMAKE_BINARY_DIR}/teleop_cli_steps)
  set_tests_properties(teleop_cli_steps_weight_shift PROPERTIES LABELS "unit" TIMEOUT 300 FIXTURES_REQUIRED teleop_steps_motion
                       PASS_REGULAR_EXPRESSION "stood: did not fall.*\n.*\n.*heading [+-][0-4][.][0-9] deg")
endif()
