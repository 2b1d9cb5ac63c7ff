# Floating-base state estimator (Hopkins et al. 2015, V): IMU orientation and
# rate, leg kinematics of the feet in contact, complementary filter with the
# accelerometer. Header-only template over a generated model; the default
# robot's instantiation is compiled once (central controller only).
add_library(wbc_control_estimation INTERFACE)
add_library(wbc::control_estimation ALIAS wbc_control_estimation)
target_include_directories(wbc_control_estimation INTERFACE "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_estimation INTERFACE wbc::eigen wbc::model_fixed)

if(NOT WBC_BAREMETAL)
  add_library(wbc_control_estimation_default_robot STATIC default_robot_estimator.cpp)
  add_library(wbc::control_estimation_default_robot ALIAS wbc_control_estimation_default_robot)
  target_link_libraries(wbc_control_estimation_default_robot
                        PUBLIC wbc::control_estimation wbc::default_robot_model PRIVATE wbc::warnings)
  add_subdirectory(test)
endif()
