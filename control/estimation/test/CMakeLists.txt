wbc_add_gtest(estimation_floating_base_estimator_test SOURCES floating_base_estimator_test.cpp
              LIBS wbc::control_estimation_default_robot wbc::control_math wbc::allocation_counter)
