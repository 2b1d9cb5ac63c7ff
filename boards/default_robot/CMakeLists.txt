# The wbc default robot: URDF (default_robot.urdf), robot configuration
# (robot.yaml) and the model generated from both (generated/, checked in so
# the cross targets build it without running the generator; a host test in
# codegen/ proves it equals fresh output).
add_library(wbc_default_robot_model INTERFACE)
add_library(wbc::default_robot_model ALIAS wbc_default_robot_model)
target_link_libraries(wbc_default_robot_model INTERFACE wbc::model_fixed)

# The generated model on the target: float and double against values the
# generic model computed on the host (test/expected_leg_values.hpp; the host
# test codegen_default_robot_expected_test proves they are current).
wbc_add_gtest(default_robot_model_test SOURCES test/default_robot_model_test.cpp
              LIBS wbc::default_robot_model)
wbc_add_selftest_image(default_robot_model_selftest SOURCES test/default_robot_model_selftest.cpp
                       LIBS wbc::default_robot_model)

# The default robot's configuration image (robot.yaml + controller.yaml as
# bytes, generated/default_robot_config_image.cpp, written by wbc-config-gen
# and checked in: the cross builds have no YAML reader). Decoded by
# firmware/central/default_robot_config.cpp; the host test
# central_default_robot_config_image_is_fresh proves it is current. Linux
# targets only (the central controller's).
if(NOT WBC_BAREMETAL)
  add_library(wbc_default_robot_config_image STATIC generated/default_robot_config_image.cpp)
  add_library(wbc::default_robot_config_image ALIAS wbc_default_robot_config_image)
endif()
