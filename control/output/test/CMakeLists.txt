if(NOT WBC_BAREMETAL)
  wbc_add_gtest(output_joint_setpoints_test SOURCES joint_setpoints_test.cpp
                LIBS wbc::control_output wbc::default_robot_model wbc::allocation_counter)
endif()
if(WBC_HOST_TOOLS)
  wbc_add_gtest(output_joint_output_yaml_test SOURCES joint_output_yaml_test.cpp
                LIBS wbc::control_output_yaml wbc::default_robot_model)
  target_compile_definitions(output_joint_output_yaml_test PRIVATE
                             WBC_OUTPUT_TEST_YAML="${CMAKE_CURRENT_SOURCE_DIR}/joint_output_test.yaml"
                             WBC_OUTPUT_DEFAULT_ROBOT_YAML="${PROJECT_SOURCE_DIR}/boards/default_robot/controller.yaml")
endif()
if(NOT WBC_BAREMETAL)
  wbc_add_gtest(output_torque_lead_test SOURCES torque_lead_test.cpp LIBS wbc::control_output)
endif()
