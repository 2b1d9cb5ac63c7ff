# The whole-body pipeline behind the central's RobotController seam
# (estimator -> whole-body QP -> joint setpoints), for the default robot: its
# own library, since the generated model's templates are instantiated in
# two files (the stand pipeline and the walk mode).
add_library(wbc_central_whole_body STATIC whole_body_robot_controller.cpp whole_body_walk.cpp)
add_library(wbc::central_whole_body ALIAS wbc_central_whole_body)
target_link_libraries(wbc_central_whole_body
  PUBLIC wbc::central wbc::control_wbc wbc::control_estimation wbc::control_output wbc::control_behaviour
         wbc::default_robot_model
  PRIVATE wbc::warnings)

if(WBC_HOST_TOOLS)
  find_package(yaml-cpp REQUIRED)
  add_library(wbc_central_whole_body_yaml STATIC whole_body_setup_yaml.cpp)
  add_library(wbc::central_whole_body_yaml ALIAS wbc_central_whole_body_yaml)
  target_link_libraries(wbc_central_whole_body_yaml
    PUBLIC wbc::central_whole_body PRIVATE wbc::control_wbc_yaml wbc::control_output_yaml yaml-cpp wbc::warnings)
endif()

wbc_add_gtest(central_whole_body_test SOURCES test/whole_body_robot_controller_test.cpp test/whole_body_walk_test.cpp
              LIBS wbc::central_whole_body wbc::allocation_counter)
