wbc_add_gtest(control_qp_dual_active_set_test SOURCES dual_active_set_test.cpp LIBS wbc::control_qp_instances)
wbc_add_gtest(control_qp_brute_force_test SOURCES brute_force_test.cpp LIBS wbc::control_qp_instances)
if(NOT WBC_SANITIZED_BUILD)  # WbcPlatform.cmake says why
  wbc_add_gtest(control_qp_solver_properties_test SOURCES solver_properties_test.cpp LIBS wbc::control_qp_instances)
endif()
wbc_add_selftest_image(control_qp_dual_active_set_selftest SOURCES dual_active_set_selftest.cpp
                       LIBS wbc::control_qp)
if(NOT WBC_BAREMETAL)
  wbc_add_gtest(control_qp_allocation_test SOURCES allocation_test.cpp
                LIBS wbc::control_qp_instances wbc::allocation_counter)
endif()
if(NOT WBC_BAREMETAL)
  wbc_add_gtest(control_qp_multiplier_attribution_test SOURCES multiplier_attribution_test.cpp
                LIBS wbc::control_qp_instances)
endif()
