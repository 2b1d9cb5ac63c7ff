wbc_add_gtest(wbc_controller_test SOURCES controller_test.cpp
              LIBS wbc::control_wbc wbc::default_robot_model)
