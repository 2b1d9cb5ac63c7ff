if(NOT WBC_BAREMETAL)
  wbc_add_gtest(ik_swing_foot_integrator_test SOURCES swing_foot_integrator_test.cpp
                LIBS wbc::control_ik wbc::allocation_counter)
  wbc_add_gtest(ik_velocity_ik_test SOURCES velocity_ik_test.cpp
                LIBS wbc::control_ik_default_robot wbc::allocation_counter)
endif()
if(NOT WBC_BAREMETAL)
  wbc_add_gtest(ik_anchoring_chain_test SOURCES anchoring_chain_test.cpp
                LIBS wbc::control_ik_default_robot wbc::control_estimation_default_robot
                     wbc::control_output)
endif()
