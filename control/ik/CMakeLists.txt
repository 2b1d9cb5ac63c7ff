# Velocity-level IK QP (Feng et al. 2014, IV) and the swing-foot integrator
# (Feng (4)): header-only templates over a generated model; the default
# robot's instantiation is compiled once into wbc::control_ik_default_robot.
add_library(wbc_control_ik INTERFACE)
add_library(wbc::control_ik ALIAS wbc_control_ik)
target_include_directories(wbc_control_ik INTERFACE "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_ik INTERFACE wbc::eigen wbc::model_fixed wbc::control_qp
                      wbc::control_math)

# Central-controller code (double, tens of kilobytes of QP storage): not
# built for the Cortex-M4 joint boards.
if(NOT WBC_BAREMETAL)
  add_library(wbc_control_ik_default_robot STATIC default_robot_ik.cpp)
  add_library(wbc::control_ik_default_robot ALIAS wbc_control_ik_default_robot)
  target_link_libraries(wbc_control_ik_default_robot PUBLIC wbc::control_ik wbc::default_robot_model
                        PRIVATE wbc::warnings)
endif()

add_subdirectory(test)
if(WBC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
