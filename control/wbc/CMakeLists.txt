# Whole-body inverse-dynamics QP controller (header-only, Eigen + the
# generated model + control/qp): builds for every target that has a model.
add_library(wbc_control_wbc INTERFACE)
add_library(wbc::control_wbc ALIAS wbc_control_wbc)
target_include_directories(wbc_control_wbc INTERFACE "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_wbc INTERFACE wbc::control_qp wbc::control_math wbc::model_fixed)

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
