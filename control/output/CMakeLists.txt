# Joint setpoint output stage: IK positions, leaky-integrated ID accelerations
# (Hopkins et al. 2015 (22)), ID torques, per-joint gains, clamps, NaN guard.
# Header-only (Eigen + the HAL's plain-data hal::JointCommand, no driver);
# the YAML loader of the gain table is host-only.
add_library(wbc_control_output INTERFACE)
add_library(wbc::control_output ALIAS wbc_control_output)
target_include_directories(wbc_control_output INTERFACE "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_output INTERFACE wbc::eigen)

if(WBC_HOST_TOOLS)
  find_package(yaml-cpp REQUIRED)
  add_library(wbc_control_output_yaml STATIC joint_output_yaml.cpp)
  add_library(wbc::control_output_yaml ALIAS wbc_control_output_yaml)
  target_link_libraries(wbc_control_output_yaml PUBLIC wbc::control_output PRIVATE yaml-cpp wbc::warnings)
endif()

add_subdirectory(test)
