# Balance and walking behaviours (Hopkins et al. 2015 IV, Feng et al. 2014
# V-A): minimum-jerk trajectories, footstep plans, the step state machine,
# the stand and step behaviours. Central-controller code (double precision),
# no heap after start-up; the YAML plan reader is host-only.
if(WBC_BAREMETAL)
  return()
endif()
add_library(wbc_control_behaviour STATIC footstep_plan.cpp swing_trajectory.cpp step_state_machine.cpp
                                         walking_controller.cpp stand_behaviour.cpp terrain_footholds.cpp
                                         recovery_step.cpp)
add_library(wbc::control_behaviour ALIAS wbc_control_behaviour)
target_include_directories(wbc_control_behaviour PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_control_behaviour PUBLIC wbc::eigen wbc::control_math wbc::control_dcm PRIVATE wbc::warnings)

wbc_add_gtest(behaviour_trajectories_test SOURCES test/trajectories_test.cpp LIBS wbc::control_behaviour)
wbc_add_gtest(behaviour_step_machine_test SOURCES test/step_machine_test.cpp test/terrain_footholds_test.cpp
              test/partial_foothold_test.cpp test/recovery_step_test.cpp test/toe_off_test.cpp test/edge_contact_test.cpp test/transfer_split_test.cpp
              LIBS wbc::control_behaviour)
wbc_add_gtest(behaviour_stand_test SOURCES test/stand_test.cpp test/support_share_test.cpp test/measured_cop_test.cpp LIBS wbc::control_behaviour wbc::allocation_counter)
wbc_add_gtest(behaviour_walk_lipm_test SOURCES test/walk_lipm_test.cpp
              LIBS wbc::control_behaviour wbc::allocation_counter)

if(WBC_HOST_TOOLS)
  find_package(yaml-cpp REQUIRED)
  add_library(wbc_footstep_plan_yaml STATIC footstep_plan_yaml.cpp)
  add_library(wbc::footstep_plan_yaml ALIAS wbc_footstep_plan_yaml)
  target_link_libraries(wbc_footstep_plan_yaml PUBLIC wbc::control_behaviour PRIVATE yaml-cpp wbc::warnings)
  wbc_add_gtest(behaviour_footstep_plan_test SOURCES test/footstep_plan_test.cpp LIBS wbc::footstep_plan_yaml)
  if(TARGET behaviour_footstep_plan_test)
    target_compile_definitions(behaviour_footstep_plan_test PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()

wbc_add_benchmark(behaviour_walking_bench SOURCES bench/walking_bench.cpp LIBS wbc::control_behaviour)
