# Whole-body inverse-dynamics QP controller (header-only, Eigen + the
# generated model + control/qp): builds for every target that has a model.
add_library(wbc_control_wbc INTERFACE)
add_library(wbc::control_wbc ALIAS wbc_control_wbc)
target_include_directories(wbc_control_wbc INTERFACE "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_wbc INTERFACE wbc::control_qp wbc::control_math wbc::model_fixed)

# The default robot's controller, instantiated once (default_robot_controller.hpp
# says why). The joint boards (bare metal) never run it.
if(NOT WBC_BAREMETAL)
  add_library(wbc_control_wbc_default_robot STATIC default_robot_controller.cpp)
  add_library(wbc::control_wbc_default_robot ALIAS wbc_control_wbc_default_robot)
  target_link_libraries(wbc_control_wbc_default_robot PUBLIC wbc::control_wbc wbc::default_robot_model
                        PRIVATE wbc::warnings)
endif()

# Host-only YAML loader of ControllerConfig (yaml-cpp), like the CAN config.
if(WBC_HOST_TOOLS)
  find_package(yaml-cpp REQUIRED)
  add_library(wbc_control_wbc_yaml STATIC controller_config_yaml.cpp)
  add_library(wbc::control_wbc_yaml ALIAS wbc_control_wbc_yaml)
  target_link_libraries(wbc_control_wbc_yaml PUBLIC wbc::control_wbc PRIVATE yaml-cpp wbc::warnings)
endif()

add_subdirectory(test)
if(WBC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
